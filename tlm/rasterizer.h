// Rasterizer: the initiator of the pipeline. Walks the screen block by block (the batch shape),
// reads the block's depth words from the depth buffer memory, runs the rasterizer core (depth
// test of every binned triangle, then the visible fragments, model/render/raster.h), writes the depth
// words back and sends the visible fragments down `out` as one batch. The fragments come from a
// fragment_source (model/render/fragment_source.h): the raster core by default, or a recorded stream
// (`bumpsim replay`), with the same timing either way.
//
// Loosely timed with temporal decoupling: local time advances with the stage's own next-free
// time (depth tests x interval / lanes per block) and is synchronised only when the quantum is
// used up (tlm_utils::tlm_quantumkeeper). The depth read is issued as the block starts and
// overlaps the tests (prefetch); the batch leaves when both are done, plus the latency.
#pragma once

#include "model/render/fragment_source.h"
#include "model/render/raster.h"
#include "tlm/fifo.h"
#include "tlm/fragment_batch.h"
#include "tlm/memory.h"
#include "tlm/parameter_set.h"
#include "tlm/pipeline_component.h"

#include <atomic>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <vector>

namespace bumpsim {

constexpr uint32_t depth_word_bytes = 4;

class rasterizer : public sc_core::sc_module, public pipeline_component {
public:
    batch_out_socket<rasterizer> out;                      // fragment batches, to the BVF
    tlm_utils::simple_initiator_socket<rasterizer> depth;  // depth buffer memory

    SC_HAS_PROCESS(rasterizer);
    // `source` null: rasterize `scene` with `options` (raster_core_source). Otherwise the
    // fragments come from `source`, which must have been made for the same frame size and
    // block shape (options.block_width x block_height).
    rasterizer(sc_core::sc_module_name name, const clock_domain& clock, const unit_timing& timing,
               cycle_count hop_latency, const scene_data& scene, const raster_options& options,
               std::unique_ptr<fragment_source> source = nullptr);

    // Its configuration keys <name>.* (tlm/parameter_set.h): the batch shape, interpolation,
    // vertex snapping, culling and the unit timing.
    static void declare_parameters(parameter_set& p, const std::string& name, const raster_options& options,
                                   const unit_timing& timing);
    static void read_parameters(const parameter_set& p, const std::string& name, raster_options& options,
                                unit_timing& timing);

    // The bytes of a block's depth read, and of its write-back (every depth word of the block).
    static uint64_t depth_transfer_bytes(const raster_block& b) {
        return uint64_t(b.width) * uint64_t(b.height) * depth_word_bytes;
    }

    bool finished() const { return finished_; }
    // The cycle the last batch, pixel and depth write of the frame completed.
    cycle_count frame_end() const { return frame_end_; }
    // Blocks handed out so far and in the whole frame; readable from another thread while the
    // simulation runs (a progress display).
    uint64_t blocks_done() const { return blocks_done_.load(std::memory_order_relaxed); }
    uint64_t block_total() const { return block_total_; }
    // The frame's raster counts (final after the simulation).
    const raster_counts& counts() const { return source_->counts(); }
    bool source_shades_ahead() const { return source_->shades_ahead(); }
    // Where the source's host threads waited (final after the simulation; zero without threads).
    thread_waits source_waits() const { return source_->waits(); }
    const pipeline_stage& stage() const { return stage_; }
    size_t payloads_allocated() const { return pool_.allocated(); }
    component_kind role() const override { return component_kind::unit; }
    void register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const override;
    // Call `f` with each block's index once the block has gone down the pipeline (null: none);
    // before sc_start() (a sampled frame's per-tile figures, tlm/frame_sampler.h).
    void on_block_done(std::function<void(int block)> f) { block_done_ = std::move(f); }
    // The cycle by which all the work handed out so far completes (frame_end() at the end).
    cycle_count progress() const { return std::max(frame_end_, stage_.next_free()); }
    // Report every block to `tap` (nullptr: none) as unit `source`; before sc_start() (docs/traces.md).
    void trace_to(trace_tap* tap, uint8_t source) override {
        tap_ = tap;
        tap_id_ = source;
    }
    void trace_frame_end(cycle_count frame_end) override;

private:
    void run();
    cycle_count transfer_depth(const raster_block& b, bool write, cycle_count at, std::vector<uint32_t>& words);
    void issue_depth_write();

    const clock_domain& clock_;
    cycle_count hop_latency_;
    int frame_width_;
    bool hierarchical_depth_;  // raster.hierarchical_depth: its statistics are reported
    std::unique_ptr<fragment_source> source_;
    pipeline_stage stage_;
    stall_account stalls_;
    output_blocking blocking_;
    batch_pool pool_;
    memory_port depth_port_;
    std::vector<uint32_t> block_depth_;
    // A block's depth write-back, issued at the cycle its tests end, is sent to the memory after
    // the next block's depth read when that read is issued earlier: the memory serves requests
    // in the order they come, which must be the order of their cycles (a write first on a tie).
    struct depth_write {
        bool due = false;
        raster_block block;
        cycle_count at = 0;
        std::vector<uint32_t> words;
    } depth_write_;
    tlm_utils::tlm_quantumkeeper quantum_keeper_;
    bool finished_ = false;
    cycle_count frame_end_ = 0;
    uint64_t batches_ = 0, syncs_ = 0;
    uint64_t block_total_ = 0;
    std::atomic<uint64_t> blocks_done_{0};
    trace_tap* tap_ = nullptr;
    uint8_t tap_id_ = 0;
    std::function<void(int)> block_done_;
};

}  // namespace bumpsim
