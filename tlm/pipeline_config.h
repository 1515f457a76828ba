// Everything the pipeline's structure and timing depend on, as plain values. Filled from the
// configuration parameters (pipeline::config_from; each module declares its fields' keys with
// their default, unit and description, tlm/pipeline_parameters.cpp); the defaults here are the
// paper's architecture.
#pragma once

#include "model/render/reference_loop.h"
#include "model/render/tile_sample.h"
#include "tlm/memory.h"
#include "tlm/texel_cache.h"
#include "tlm/timing.h"

namespace bumpsim {

struct pipeline_config {
    double clock_mhz = 200.0;
    cycle_count hop_latency = 1;       // cycles per fragment-batch socket hop (every hop's default)
    // The three hops, each with its latency and the depth of the FIFO at its end (the next
    // unit's input), in fragments; 0 = unbounded. The default depth covers a sender's refill at
    // one fragment per cycle (docs/pipeline.md, "Defaults of the finite resources").
    struct hop {
        int64_t latency = -1;  // cycles; -1 = hop_latency
        uint32_t depth = 32;
    };
    hop raster_bvf, bvf_vru, vru_iu;
    cycle_count latency_of(const hop& h) const { return h.latency < 0 ? hop_latency : static_cast<cycle_count>(h.latency); }
    cycle_count quantum_cycles = 10000;
    // Host threads for the functional work: 1 = the units compute as the batches pass; more =
    // that many threads rasterize and shade ahead of the timing simulation (model/render/
    // block_shading.h). Changes no result, only the host time.
    int threads = 1;
    // sim.timing = "cycle": the timing figures come from the cycle-stepped reference
    // (tlm/cycle_reference.h) instead of the LT model; the image and every count are the same.
    bool cycle_timing = false;
    // sim.sample < 1: a sampled frame, only the tiles drawn simulated (tlm/frame_sampler.h).
    tile_sample_options sample;

    frame_options frame;  // rasterizer, texture formats and sampling, algorithms and numerics
    cache_config cache;   // one per texel stream (bump vectors, color)

    unit_timing raster{8, 1, 1};  // interval per depth test
    unit_timing bvf{2, 1, 1};     // interval per fetching fragment
    unit_timing vru{12, 1, 2};    // interval per rotation; two lanes: L and H side by side
    unit_timing iu{8, 1, 1};      // interval per fragment

    // Latency, bytes per cycle, requests in flight at most (at least latency + 1 for one
    // request per cycle: docs/pipeline.md, "Defaults of the finite resources"), request queue
    // (0 = unbounded).
    memory_config bvf_memory{20, 8, 32};
    memory_config texture_memory{20, 8, 32};
    memory_config framebuffer{10, 16, 32};
    memory_config depth_buffer{10, 16, 32};
    memory_config light_maps{20, 8, 32};  // only with a light-map illumination (iu.algorithm = imem, visa)
};

}  // namespace bumpsim
