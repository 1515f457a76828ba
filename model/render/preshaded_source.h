// A frame rasterized and shaded before the simulation starts, played back as a fragment source
// that shades ahead (model/render/fragment_source.h): the pipeline's units then only time and
// count, so a run of it costs the timing model's own work and none of the functional work.
// `bumpsim bench timing` measures the LT timing model's host time with it (docs/pipeline.md,
// "Speed"). The blocks, fragments, depth words and counts are those shading_ahead yields
// (model/render/block_shading.h), so a pipeline fed by it has the frame of a normal run.
#pragma once

#include "model/render/block_shading.h"
#include "model/render/fragment_source.h"

#include <cstdint>
#include <vector>

namespace bumpsim {

class preshaded_source final : public fragment_source {
public:
    // Rasterizes and shades the whole frame now, on `threads` worker threads.
    preshaded_source(const scene_data& scene, const frame_options& options, int threads);

    bool next_block(int& index, raster_block& region) override;
    block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out) override;
    block_result process_block_timing(int index, uint32_t* depth, std::vector<fragment_timing>& out) override;
    const raster_counts& counts() const override { return counts_; }
    bool shades_ahead() const override { return true; }
    bool timing_only() const override { return timing_only_; }  // as shading_ahead's

    uint64_t fragment_count() const { return fragment_count_; }

private:
    struct block {
        int index;
        raster_block region;
        block_result result;
        std::vector<fragment> fragments;  // moved out when the block is played (else timing_only_)
        std::vector<fragment_timing> timing;  // timing_only_: the same, as timing records
        size_t first_depth;
    };
    // The block played next, checked (order, a clear depth buffer) and its depth words in `depth`.
    block& play(int index, uint32_t* depth);
    std::vector<block> blocks_;
    uint64_t fragment_count_ = 0;
    bool timing_only_ = false;
    std::vector<uint32_t> depth_;  // each block's depth words after its test, row-major
    raster_counts counts_;
    size_t next_ = 0;  // the block next_block returns next
};

}  // namespace bumpsim
