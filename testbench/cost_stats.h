// The hardware cost of a run (model/cost/hardware_cost.h): the parameters `cost.*` (unit costs,
// each with its unit, default and source in docs/cost_model.md), the design a pipeline
// configuration instantiates, and the `cost` section of report.json.
#pragma once

#include "model/cost/design_inventory.h"
#include "testbench/config/parameters.h"
#include "tlm/pipeline.h"

namespace bumpsim {

void declare_cost_parameters(parameters& p);
unit_costs unit_costs_from(const parameters& p);

// The VRU and IU a pipeline configuration instantiates.
design_choice design_choice_from(const pipeline_config& c);

// cost.* in the statistics tree of a simulated frame: area and critical path per unit, energy of
// the frame (arithmetic, table reads, memory bytes) and per shaded fragment.
void add_cost_stats(pipeline& p, const pipeline_config& c, const unit_costs& costs);

}  // namespace bumpsim
