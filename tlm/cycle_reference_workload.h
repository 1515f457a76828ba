// The workload of the cycle-stepped reference (tlm/cycle_reference.h): what each block,
// fragment and texel read of a frame is, computed once by the functional core with no timing
// in it. Texel cache hits and misses depend only on the order of the lookups, which is the
// fragments' order in both timing models.
#pragma once

#include "model/render/raster.h"
#include "model/render/scene_data.h"
#include "tlm/pipeline_config.h"

#include <cstdint>
#include <vector>

namespace bumpsim::cycle_reference_detail {

constexpr int memory_count = 4;
constexpr int mem_bvf = 0, mem_texture = 1, mem_framebuffer = 2, mem_depth = 3;

// One memory request, from its issue to its data.
struct request {
    int memory = 0;
    uint32_t remaining = 0;  // bytes still to transfer
    cycle_count arrival = 0;
    cycle_count complete = 0;  // the cycle its data are there; valid once `transferred`
    bool started = false, transferred = false;
};

struct texel_read {
    uint32_t request;
    bool sends;  // false: a cache hit, waiting for the fill `request` of its line
};

struct fragment_work {
    bool fetching = false;  // an item of the BVF (the object has a bump map or a color texture)
    uint32_t rotations = 0;
    uint32_t first_read = 0, reads = 0;
};

struct block_work {
    raster_block region;
    uint32_t depth_tests = 0;
    bool writes_depth = false;
    uint32_t first_fragment = 0, fragments = 0, fetching = 0, rotations = 0;
    uint32_t first_run = 0, runs = 0;  // framebuffer write runs (bytes in workload::run_bytes)
};

struct workload {
    std::vector<block_work> blocks;
    std::vector<fragment_work> fragments;
    std::vector<texel_read> reads;
    std::vector<request> requests;  // the texel requests; depth and pixel requests are added as issued
    std::vector<uint32_t> run_bytes;
};

// The frame's blocks in the raster core's order, their fragments and texel reads.
workload extract_workload(const scene_data& scene, const pipeline_config& config);

}  // namespace bumpsim::cycle_reference_detail
