// Where the rasterizer module's fragments come from: one interface, two implementations. The
// raster core (model/render/raster.h) computes them from the scene; a recorded fragment stream
// (traces/fragment_record.h, `bumpsim replay`) plays back what a core computed before, so
// that a what-if on the later stages need not rasterize again. The rasterizer module does the
// same timing for both (depth words per block, stage occupancy by depth tests), so that a
// replay reports what a full run reports.
#pragma once

#include "model/errors.h"
#include "model/render/raster.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace bumpsim {

// Host time the threads that shade ahead spent blocked, not running (model/render/block_shading.h):
// how fast, never what, so it goes to report.json's `host` section only. All zero for a source
// without threads.
struct thread_waits {
    uint64_t consumer_waits = 0;     // times the consumer (the SystemC thread) found its next range not ready and waited
    double consumer_seconds = 0;     // its time blocked on them
    uint64_t worker_waits = 0;       // times a worker found no free slot, all workers
    double worker_seconds = 0;       // their time blocked on a slot, summed over the workers
    double worker_seconds_max = 0;   // the same, of the most-blocked worker
    double tail_seconds = 0;         // the consumer alone at the end: from the last worker's exit to the frame's end
    uint64_t consumer_ranges = 0;    // ranges the consumer shaded itself instead of waiting
    uint64_t worker_ranges = 0;      // ranges the workers shaded (with consumer_ranges: every range once)
    // CPU time (CLOCK_THREAD_CPUTIME_ID), which a loaded machine inflates less than wall time: the
    // consumer's from its first block to its last, the workers' whole lives summed
    double consumer_cpu_seconds = 0, worker_cpu_seconds = 0;
};

class fragment_source {
public:
    virtual ~fragment_source() = default;

    // The next block that has triangles binned to it, in increasing block order; false after
    // the frame's last one.
    virtual bool next_block(int& index, raster_block& region) = 0;
    // The block next_block returned last: depth-test against `depth` (its words, row-major,
    // region.width per row; read and updated), append the visible fragments to `out` in
    // row-major order.
    virtual block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out) = 0;
    // The frame's raster counts; final once next_block has returned false. The reference
    // stays valid for the source's lifetime (the statistics tree points at it).
    virtual const raster_counts& counts() const = 0;
    // Whether the fragments come with N', the base color, L', H' and the pixel already computed
    // (model/render/block_shading.h): the later units then only time and count them.
    virtual bool shades_ahead() const { return false; }
    // Whether those fragments come as what the timing model reads only (fragment_timing,
    // model/render/fragment.h): then process_block_timing hands them over, not process_block,
    // and no fragment tap may read them.
    virtual bool timing_only() const { return false; }
    // process_block for a timing_only() source: the block's fragments as timing records.
    virtual block_result process_block_timing(int index, uint32_t* depth, std::vector<fragment_timing>& out);
    // Where its threads waited (final once next_block has returned false).
    virtual thread_waits waits() const { return {}; }
};

inline block_result fragment_source::process_block_timing(int, uint32_t*, std::vector<fragment_timing>&) {
    throw model_bug("fragment source: timing records asked of a source that hands over whole fragments");
}

// The raster core as a fragment source: blocks without triangles are skipped.
class raster_core_source : public fragment_source {
public:
    raster_core_source(const scene_data& scene, const raster_options& options) : core_(scene, options) {}
    explicit raster_core_source(raster_core core) : core_(std::move(core)) {}  // set up already

    bool next_block(int& index, raster_block& region) override {
        while (++next_ < core_.block_count())
            if (core_.block_has_triangles(next_)) {
                index = next_;
                region = core_.block(next_);
                return true;
            }
        return false;
    }
    block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out) override {
        return core_.process_block(index, depth, out);
    }
    const raster_counts& counts() const override { return core_.counts(); }

private:
    raster_core core_;
    int next_ = -1;
};

}  // namespace bumpsim
