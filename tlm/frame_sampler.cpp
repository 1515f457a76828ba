#include "tlm/frame_sampler.h"

#include "model/errors.h"
#include "tlm/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace bumpsim {

void frame_sampler::declare_parameters(parameter_set& p, const tile_sample_options& d) {
    p.declare_real("sim.sample", d.fraction, "fraction",
                   "sampled frame: the fraction of screen tiles drawn (stratified over the tiles between the first and "
                   "the last tile with work, which are always simulated; seeded by sim.sample_seed; "
                   "sim.sample_warm_up tiles simulated before each); frame cycles, counts and bytes are extrapolated with a 95 % interval "
                   "(report.json `sample`); only the simulated tiles are drawn; 1 = off, the whole frame",
                   0.0, 1.0);
    p.declare_int("sim.sample_seed", static_cast<int64_t>(d.seed), "",
                  "seed of the tiles drawn for a sampled frame (sim.sample < 1)", 0, int64_t(1) << 62);
    p.declare_int("sim.sample_rows", d.rows, "pixels",
                  "pixel rows of a tile of a sampled frame (sim.sample < 1): a band the screen's width; a batch "
                  "belongs to the band of its top row; 0 = the batch's height (one row of batches)", 0, 4096);
    p.declare_int("sim.sample_warm_up", d.warm_up, "tiles",
                  "tiles simulated before each drawn tile of a sampled frame (sim.sample < 1) and booked nowhere, so "
                  "that the drawn tile inherits about the units' backlog of the whole frame; 0 = none (about half the "
                  "tiles simulated; with the difference estimator of frame cycles no more biased)", 0, 16);
}

tile_sample_options frame_sampler::read_parameters(const parameter_set& p) {
    tile_sample_options o;
    o.fraction = p.get_real("sim.sample");
    if (!(o.fraction > 0.0)) {
        std::ostringstream m;
        m << "sim.sample = " << o.fraction << ": must be in (0, 1] (the fraction of screen tiles simulated; 1 = all)";
        throw user_error(m.str());
    }
    o.seed = static_cast<uint64_t>(p.get_int("sim.sample_seed"));
    o.rows = static_cast<int>(p.get_int("sim.sample_rows"));
    o.warm_up = static_cast<int>(p.get_int("sim.sample_warm_up"));
    return o;
}

namespace {

tile_grid grid_of(const tile_sample_options& o, int height, const raster_options& blocks) {
    return tile_grid(height, o.rows > 0 ? o.rows : blocks.block_height);
}

// Each tile's depth tests and visible fragments in the whole frame: the raster core's depth pass
// over every block (no fragment formed, nothing shaded or timed), each block from a cleared
// depth buffer; the figures of raster_core::coverage, or with the hierarchical depth test (which
// coverage cannot tell) of raster_core::depth_pass block by block.
using known_tiles = frame_sampler::known_tiles;

known_tiles depth_pass_tiles(const raster_core& core, const tile_grid& grid) {
    const std::vector<double> zero(static_cast<size_t>(grid.count()), 0.0);
    known_tiles k{zero, zero, zero};
    if (!core.options().hierarchical_depth) {
        const raster_core::frame_coverage c = core.coverage();
        const int rows = core.options().block_height;
        for (int y = 0; y < core.height(); ++y) {  // a block's rows go to the tile of its top row
            const size_t tile = static_cast<size_t>(grid.tile_at(y / rows * rows));
            k.depth_tests[tile] += c.depth_tests[static_cast<size_t>(y)];
            k.visible[tile] += c.visible[static_cast<size_t>(y)];
        }
        for (int b = 0; b < core.block_count(); ++b) {
            if (!core.block_has_triangles(b)) continue;
            const raster_block blk = core.block(b);
            k.depth_bytes[static_cast<size_t>(grid.tile_at(blk.y0))] +=
                static_cast<double>(rasterizer::depth_transfer_bytes(blk)) * (c.block_visible[static_cast<size_t>(b)] ? 2 : 1);
        }
        return k;
    }
    std::vector<uint32_t> depth;
    std::vector<int32_t> winner;
    raster_counts counts;
    for (int b = 0; b < core.block_count(); ++b) {
        if (!core.block_has_triangles(b)) continue;
        const raster_block blk = core.block(b);
        const size_t tile = static_cast<size_t>(grid.tile_at(blk.y0));
        depth.assign(static_cast<size_t>(blk.width) * blk.height, depth_clear);
        const block_result r = core.depth_pass(b, depth.data(), winner, counts);
        k.depth_tests[tile] += r.depth_tests;
        k.visible[tile] += static_cast<double>(std::count_if(winner.begin(), winner.end(), [](int32_t w) { return w >= 0; }));
        k.depth_bytes[tile] += static_cast<double>(rasterizer::depth_transfer_bytes(blk)) * (r.depth_updates ? 2 : 1);
    }
    return k;
}

// The draw, with the certainty strata: the tiles down to the first with a depth test and
// certain_work_tiles with it, and the last tile with a depth test and every tile after it.
tile_sample draw_tiles(const tile_sample_options& o, const tile_grid& grid, const std::vector<double>& depth_tests) {
    const auto has_work = [](double t) { return t > 0; };
    const auto first = std::find_if(depth_tests.begin(), depth_tests.end(), has_work);
    if (first == depth_tests.end()) return tile_sample(grid.count(), o.fraction, o.seed);
    const auto last = std::find_if(depth_tests.rbegin(), depth_tests.rend(), has_work);
    const int head = static_cast<int>(first - depth_tests.begin()) + frame_sampler::certain_work_tiles;
    const int tail = static_cast<int>(last - depth_tests.rbegin()) + 1;
    return tile_sample(grid.count(), o.fraction, o.seed, head, tail, frame_sampler::load_edges(depth_tests));
}

}  // namespace

std::vector<uint8_t> frame_sampler::load_edges(const std::vector<double>& depth_tests) {
    const size_t n = depth_tests.size();
    std::vector<uint8_t> edge(n, 0);
    if (n == 0) return edge;
    const double busiest = *std::max_element(depth_tests.begin(), depth_tests.end());
    for (size_t t = 0; t < n; ++t) {
        const double above = depth_tests[t > 0 ? t - 1 : t], below = depth_tests[t + 1 < n ? t + 1 : t];
        edge[t] = std::abs(depth_tests[t] - above) + std::abs(below - depth_tests[t]) > load_edge_share * busiest;
    }
    return edge;
}

namespace {

// A tile simulated as a warm-up: not drawn, but one of the `warm_up` tiles before a drawn tile.
// Its growths are booked nowhere (frame_sampler::add_growth).
bool warms_up(const tile_sample& s, int warm_up, int tile) {
    if (s.chosen(tile)) return false;
    for (int t = tile + 1; t <= std::min(s.tile_count() - 1, tile + warm_up); ++t)
        if (s.chosen(t)) return true;
    return false;
}

// A tile simulated: drawn, or a warm-up before a drawn one.
bool simulated_in(const tile_sample& s, int warm_up, int tile) { return s.chosen(tile) || warms_up(s, warm_up, tile); }

}  // namespace

bool frame_sampler::simulated(int tile) const { return simulated_in(sample_, options_.warm_up, tile); }

frame_sampler::sample_plan frame_sampler::plan(const tile_sample_options& o, const scene_data& scene,
                                               const raster_options& raster) {
    const tile_grid grid = grid_of(o, scene.height, raster);
    raster_options whole = raster;
    whole.kept_blocks.reset();
    raster_core core(scene, whole);
    known_tiles known = depth_pass_tiles(core, grid);
    tile_sample sample = draw_tiles(o, grid, known.depth_tests);
    return {grid, std::move(known), std::move(sample), o.warm_up, std::move(core)};
}

std::shared_ptr<const std::vector<bool>> frame_sampler::kept_blocks(const sample_plan& p, int width, int height,
                                                                    const raster_options& blocks) {
    const int bx = (width + blocks.block_width - 1) / blocks.block_width;
    const int by = (height + blocks.block_height - 1) / blocks.block_height;
    auto kept = std::make_shared<std::vector<bool>>(static_cast<size_t>(bx) * by);
    for (int b = 0; b < bx * by; ++b)
        (*kept)[static_cast<size_t>(b)] = simulated_in(p.sample, p.warm_up, p.grid.tile_at((b / bx) * blocks.block_height));
    return kept;
}

frame_sampler::frame_sampler(const tile_sample_options& o, sample_plan plan, int width, const raster_options& raster,
                             std::vector<quantity> quantities)
    : options_(o),
      grid_(plan.grid),
      blocks_x_((width + raster.block_width - 1) / raster.block_width),
      block_height_(raster.block_height),
      known_(std::move(plan.known)),
      sample_(std::move(plan.sample)),
      quantities_(std::move(quantities)),
      last_(quantities_.size(), 0.0),
      per_tile_(quantities_.size(), std::vector<double>(static_cast<size_t>(grid_.count()), 0.0)),
      whole_(quantities_.size(), 0.0) {}

void frame_sampler::add_growth(int tile) {
    for (size_t q = 0; q < quantities_.size(); ++q) {
        const double now = quantities_[q].total();
        const double growth = now - last_[q];
        last_[q] = now;
        if (tile >= 0 && !sample_.chosen(tile)) continue;  // a warm-up tile: booked nowhere
        // A paid-once quantity's first growth is the fill (the blocks before it did no work: no
        // fragment, no time); tile < 0: the drain.
        if (quantities_[q].paid_once && (now == growth || tile < 0))
            whole_[q] += growth;
        else
            per_tile_[q][static_cast<size_t>(tile < 0 ? last_tile_ : tile)] += growth;
    }
}

void frame_sampler::block_done(int block) {
    const int tile = grid_.tile_at((block / blocks_x_) * block_height_);
    add_growth(tile);
    last_tile_ = tile;
}

const std::vector<interval_estimate>& frame_sampler::estimates() {
    if (!estimates_.empty() || quantities_.empty()) return estimates_;
    if (last_tile_ >= 0) add_growth(-1);  // what came after the last block (the drain, the last depth write)
    const auto known_total = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); };
    const tile_auxiliary tests{[this](int t) { return known_.depth_tests[static_cast<size_t>(t)]; },
                               known_total(known_.depth_tests)};
    const tile_auxiliary visible{[this](int t) { return known_.visible[static_cast<size_t>(t)]; },
                                 known_total(known_.visible)};
    bool leaves_out_work = false;
    for (int t = 0; t < sample_.tile_count(); ++t)
        leaves_out_work = leaves_out_work || (!sample_.chosen(t) && known_.depth_tests[static_cast<size_t>(t)] > 0);
    for (size_t q = 0; q < quantities_.size(); ++q) {
        const known k = quantities_[q].follows;
        std::optional<tile_auxiliary> aux;
        if (k != known::nothing) {
            aux = k == known::depth_tests ? tests : visible;
            aux->slope = quantities_[q].per_known;
        }
        const bool less_known = quantities_[q].less_depth_bytes;
        // No tile with work left out: the sampled stream is the whole frame's, no backlog differs.
        const double bound = quantities_[q].non_sampling && leaves_out_work ? quantities_[q].non_sampling() : 0.0;
        const auto y = [&](int t) {
            return per_tile_[q][static_cast<size_t>(t)] - (less_known ? known_.depth_bytes[static_cast<size_t>(t)] : 0.0);
        };
        estimates_.push_back(estimate_total(sample_, y, whole_[q] + (less_known ? known_total(known_.depth_bytes) : 0.0),
                                            aux ? &*aux : nullptr, bound));
    }
    return estimates_;
}

void frame_sampler::register_stats(stat_group& g, std::function<bool()> done) {
    g.add("fraction", stat_unit::fraction, "sim.sample: the fraction of screen tiles asked for",
          [f = options_.fraction] { return f; });
    g.add("seed", stat_unit::seed, "sim.sample_seed: the seed the tiles were drawn with",
          [s = options_.seed] { return s; });
    g.add("tile_rows", stat_unit::pixels, "sim.sample_rows: the pixel rows of a tile (a band the screen's width)",
          [r = grid_.rows] { return r; });
    g.add("tiles", stat_unit::tiles, "tiles drawn (every other figure of the report is theirs and the warm-ups')",
          [this] { return sample_.chosen_count(); });
    g.add("tiles_certain", stat_unit::tiles,
          "of them, the certainty strata: the tiles down to the first with work and from the last with work, "
          "booked whole", [this] { return sample_.certain_count(); });
    g.add("tiles_simulated", stat_unit::tiles,
          "tiles simulated: those drawn and sim.sample_warm_up warm-up tiles before each (not booked)",
          [this] {
              int n = 0;
              for (int t = 0; t < sample_.tile_count(); ++t) n += simulated(t) ? 1 : 0;
              return n;
          });
    g.add("tiles_total", stat_unit::tiles, "tiles of the whole frame", [this] { return sample_.tile_count(); });
    g.add("strata", stat_unit::tiles, "strata: runs of consecutive tiles (top down), 2 or 3 tiles drawn from each",
          [this] { return static_cast<uint64_t>(sample_.strata().size()); });
    const char* parts[] = {"estimate", "low", "high"};
    const char* what[] = {"estimate for the whole frame", "low end of the 95 % confidence interval",
                          "high end of the 95 % confidence interval"};
    for (size_t q = 0; q < quantities_.size(); ++q) {
        stat_group& qg = g.group(quantities_[q].name);
        for (int k = 0; k < 3; ++k)
            qg.add(parts[k], quantities_[q].unit, quantities_[q].description + ": " + what[k],
                   [this, q, k, done] {
                       if (!done()) return uint64_t(0);
                       const interval_estimate& e = estimates()[q];
                       const double v = k == 0 ? std::round(e.estimate) : k == 1 ? std::floor(e.low) : std::ceil(e.high);
                       return static_cast<uint64_t>(std::max(0.0, v));
                   });
    }
}

}  // namespace bumpsim
