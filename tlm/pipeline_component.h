// What the pipeline needs of each module it is built of. The pipeline finds its components by
// walking its SystemC hierarchy (tlm/pipeline.cpp), so that a module's one name, its SystemC
// name, names everything of it: its statistics and its trace tracks are units.<name> for a
// unit and memory.<name> for a memory (traces/trace_tap.h unit_group, memory_group), its
// configuration keys <name>.* and memory.<name>.* (docs/pipeline.md). A new unit or memory is
// found as soon as it is instantiated.
#pragma once

#include "tlm/statistics.h"
#include "tlm/timing.h"
#include "traces/trace_tap.h"

#include <functional>

namespace bumpsim {

enum class component_kind : uint8_t { unit, memory };

class pipeline_component {
public:
    virtual component_kind role() const = 0;
    // Register the module's statistics in `g` (its own group).
    virtual void register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const = 0;
    // Report every event to `tap` (nullptr: none) as source `source` of its kind (an index of
    // trace_sources::units or ::memories); before sc_start() (docs/traces.md).
    virtual void trace_to(trace_tap* tap, uint8_t source) = 0;
    // After the frame (at cycle `frame_end`): report what is still open (a unit: the idle
    // time after its last batch, traces/trace_tap.h stall_record).
    virtual void trace_frame_end(cycle_count /*frame_end*/) {}

protected:
    ~pipeline_component() = default;
};

}  // namespace bumpsim
