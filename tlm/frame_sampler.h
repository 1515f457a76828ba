// A sampled frame (sim.sample < 1): the pipeline simulates only the screen tiles drawn by
// model/render/tile_sample.h and sim.sample_warm_up tiles before each (the rasterizer skips every other
// block, raster_options::kept_blocks), and this object extrapolates frame totals from the drawn
// ones. After each block it reads
// the totals of the quantities below and adds what they grew by to the block's tile, so that
// each simulated tile has its own contribution and those of all the tiles sum to the run's
// totals. Frame cycles are not a sum over tiles (the units overlap), but their growth is: the
// cycles by which the work handed out so far completes (rasterizer::progress()) grow, block by
// block, from 0 to frame.cycles. Their first growth (the pipeline's fill, at the first block
// with work) and what is left after the last block (its drain) are paid once per frame whatever is sampled: they are
// kept whole, not extrapolated. The frame-cycle interval also carries a bound on what is not
// sampling error (the backlog the units' input FIFOs hold, quantity::non_sampling), and the
// depth memory's bytes of every tile are known from the depth pass (known_tiles::depth_bytes).
// docs/pipeline.md, "Sampled frames", states the estimator.
//
// The report's other figures are the simulated tiles' own; the `sample` section holds the
// drawing (fraction, seed, tile rows, tiles) and, per quantity, the estimate of the whole frame
// with its 95 % confidence interval (estimate, low, high).
#pragma once

#include "model/render/raster.h"
#include "model/render/tile_sample.h"
#include "tlm/parameter_set.h"
#include "tlm/statistics.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bumpsim {

class frame_sampler {
public:
    // sim.sample, sim.sample_seed, sim.sample_rows, sim.sample_warm_up.
    static void declare_parameters(parameter_set& p, const tile_sample_options& defaults);
    // Throws user_error naming sim.sample when it is not in (0, 1].
    static tile_sample_options read_parameters(const parameter_set& p);


    // The certainty strata (model/render/tile_sample.h), all simulated and booked whole: the
    // tiles above the first tile with a depth test, it and the next certain_work_tiles - 1 (the
    // start-up reaches past the first tile: with 1, fig12a and fig15 were still 19-26 cycles
    // short with an interval 0 wide; with 3, exact on every seed measured); and
    // the last tile with a depth test and the tiles below it. The pipeline's start-up after the
    // fill (the first blocks' growths are larger than the steady state's) falls on the first
    // tile with work in the whole frame and, with that tile always drawn, on the same tile in
    // every sampled frame; so does the end before the drain. Extrapolated from a random tile
    // instead, the start-up was a bias of +0.06 to +0.09 % (docs/pipeline.md, "Sampled frames").
    static constexpr int certain_work_tiles = 3;
    // The load-edge tiles (tile_sample's `edge`, drawn at tile_sample::edge_rate times the rate of
    // the others): where a tile's depth tests differ from the tiles' above and below by more than
    // load_edge_share of the busiest tile's (the two differences added). There, at an object's
    // top and bottom rows, the cycles beyond the rasterizer's own (the units' queueing, the depth
    // memory) concentrate in a few tiles; in the steady tiles between they are 0 to 3 cycles.
    // Drawn at one rate, a seed that drew none of those few tiles was short with a narrow
    // interval (fig13: 91 of 100 held; docs/pipeline.md, "Sampled frames").
    static constexpr double load_edge_share = 0.01;
    static std::vector<uint8_t> load_edges(const std::vector<double>& depth_tests);
    // sim.sample_warm_up (tile_sample_options::warm_up, default 0): the tiles simulated before
    // each drawn tile (if not drawn themselves) as an uncounted warm-up. A tile's cycles depend
    // on the backlog the tile before it leaves in the units: where the load grows from band to
    // band, a drawn tile that follows a lighter, distant tile pays 15-110 cycles more than in the
    // whole frame (fig13, fig14, fig15); the tile just above it leaves about the backlog the
    // whole frame has there. One doubles the simulated tiles; with the difference estimator of
    // frame cycles it did not pay (bench sample, 100 seeds: fig14's bias -0.46 % with one,
    // -0.14 % without; fig11a/b 0.02 % either way), so the default is none.

    // Each tile's depth tests and visible fragments in the whole frame (the depth pass).
    // depth_bytes: the bytes the rasterizer moves to and from the depth memory for the tile: each
    // block with a triangle read whole, each block with a depth update written back whole.
    struct known_tiles {
        std::vector<double> depth_tests, visible, depth_bytes;
    };
    // A sampled frame's draw, made once before elaboration: its tiles, what the depth pass knows
    // of each, and the tiles drawn (with the certainty strata).
    struct sample_plan {
        tile_grid grid;
        known_tiles known;
        tile_sample sample;
        int warm_up = 0;  // tile_sample_options::warm_up
        // The whole frame's raster core the depth pass ran on, set up and binned once: the
        // fragment source takes it (make_fragment_source, tlm/pipeline.h); empty once taken.
        std::optional<raster_core> core;
    };
    // `raster`: the frame's raster options (the block shape; kept_blocks not set).
    static sample_plan plan(const tile_sample_options& o, const scene_data& scene, const raster_options& raster);
    // The blocks a sampled frame rasterizes (one flag per block of a `width` x `height` frame
    // cut into `blocks`' batch shape): those whose top row is in a drawn or a warm-up tile.
    static std::shared_ptr<const std::vector<bool>> kept_blocks(const sample_plan& p, int width, int height,
                                                                const raster_options& blocks);

    // What is known of every tile before sampling, from the raster core's depth pass over the
    // whole frame (raster_core::depth_pass: no fragment formed, nothing shaded or timed).
    enum class known { nothing, depth_tests, visible_fragments };

    // A frame total to extrapolate: its name in the `sample` section, unit, description and
    // the current total. `paid_once`: its first growth and the rest after the last block are
    // kept whole (frame cycles: the fill and the drain). `follows`: the known figure it is
    // extrapolated by (model/render/tile_sample.h estimate_total); `per_known`: what it costs per
    // unit of that figure when the model knows it (frame cycles: the rasterizer's cycles per
    // depth test), for the difference estimator; unset, the ratio to it is fitted.
    struct quantity {
        std::string name;
        stat_unit unit;
        std::string description;
        std::function<double()> total;
        known follows = known::nothing;
        bool paid_once = false;
        std::optional<double> per_known{};
        // A bound on its error that is not sampling error, read once the frame is done and added
        // to both ends of the interval (frame cycles: the backlog the units' input FIFOs can hold,
        // pipeline::start_sampling); null: none.
        std::function<double()> non_sampling{};
        // A part known for every tile from the depth pass (total bytes: the depth memory's
        // bytes, known_tiles::depth_bytes): taken off each tile's figure before the estimate and
        // added back whole, so that only the rest is extrapolated.
        bool less_depth_bytes = false;
    };
    // `plan`: the frame's draw (plan() above) for a `width`-pixel-wide frame in `raster`'s block shape.
    frame_sampler(const tile_sample_options& o, sample_plan plan, int width, const raster_options& raster,
                  std::vector<quantity> quantities);

    // After block `block` has gone down the pipeline (rasterizer::on_block_done).
    void block_done(int block);
    // The `sample` section; read once the frame is done (`done`).
    void register_stats(stat_group& g, std::function<bool()> done);

    // Each quantity's estimate over the whole frame (computed once, when the frame is done).
    const std::vector<interval_estimate>& estimates();
    const tile_sample& sample() const { return sample_; }
    // Whether a tile is simulated: drawn, or a warm-up before a drawn tile (kept_blocks).
    bool simulated(int tile) const;
    // What the depth pass knows of every tile of the whole frame.
    const known_tiles& known_figures() const { return known_; }
    // A quantity's part booked whole (paid once; read once the frame is done).
    double booked_whole(size_t quantity) { return estimates(), whole_[quantity]; }
    // A quantity's contribution of `tile` (0 for a tile not simulated).
    double tile_value(size_t quantity, int tile) const { return per_tile_[quantity][static_cast<size_t>(tile)]; }

private:
    void add_growth(int tile);

    tile_sample_options options_;
    tile_grid grid_;
    int blocks_x_, block_height_;
    known_tiles known_;  // per tile, of the whole frame
    tile_sample sample_;
    std::vector<quantity> quantities_;
    std::vector<double> last_;                   // totals after the previous block
    std::vector<std::vector<double>> per_tile_;  // [quantity][tile]
    std::vector<double> whole_;                  // paid-once parts, [quantity]
    int last_tile_ = -1;
    std::vector<interval_estimate> estimates_;
};

}  // namespace bumpsim
