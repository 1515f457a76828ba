// The cycle-stepped reference of the pipeline's timing (`sim.timing = "cycle"`): the same four
// units, input FIFOs and memories as clocked state machines advancing one cycle at a time,
// with explicit FIFOs (fragments in them), request queues and requests in flight. It shares
// the numeric core with the TLM pipeline (the raster core, the texel addressing and taps, the
// texel cache's tags and LRU, the rotation counts of model/render/shading.h) and none of the LT
// timing code (tlm/timing.h's stages and channels, tlm/fifo.h, the stall accounts), so that the
// two check each other (docs/pipeline.md, "The cycle-stepped reference"). Plain C++, no
// SystemC; about 100x slower than the LT model.
#pragma once

#include "model/render/scene_data.h"
#include "tlm/cycle_reference_workload.h"
#include "tlm/pipeline_config.h"

#include <array>
#include <cstdint>

namespace bumpsim {

struct cycle_reference_result {
    cycle_count frame_cycles = 0;  // as frame.cycles: the last batch, pixel and depth write done
    uint64_t cycles_stepped = 0;
    // Per unit (rasterizer, bvf, vru, iu): where each cycle went; the four add up to frame_cycles.
    struct unit {
        double busy = 0, blocked = 0, waiting_for_memory = 0, starved = 0;  // cycles
        uint64_t items = 0;
        uint64_t max_fifo_occupancy = 0;  // fragments in its input FIFO at the end of a cycle
        double mean_fifo_occupancy = 0;   // time-averaged over frame_cycles
    };
    std::array<unit, 4> units;
    // Per memory (bvf, texture, framebuffer, depth).
    struct memory {
        uint64_t requests = 0, bytes = 0;
        uint64_t max_in_flight = 0;  // requests between transfer start and data complete
    };
    std::array<memory, 4> memories;
};

enum class reference_unit { rasterizer, bvf, vru, iu };
enum class reference_memory { bvf, texture, framebuffer, depth };

// Render the frame's workload through the cycle-stepped model; `scene` and `config` as for the
// TLM pipeline (fragments from the raster core).
cycle_reference_result run_cycle_reference(const scene_data& scene, const pipeline_config& config);
// The same from a workload extracted before (cycle_reference_detail::extract_workload with the
// same scene and configuration): the clocked stepping alone, which `bumpsim bench timing` times.
cycle_reference_result run_cycle_reference(cycle_reference_detail::workload w, const pipeline_config& config);

}  // namespace bumpsim
