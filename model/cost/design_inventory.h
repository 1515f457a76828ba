// What a configured pipeline instantiates, in the cost model's terms: the vector rotation unit
// and the illumination unit as unit_inventory (model/cost/hardware_cost.h), built from the
// algorithms themselves (their per-call operation tables and ROMs, model/rotation.h,
// model/illumination.h) and the hardware facts the operation tables do not hold: which table
// reads share one ROM, the words a pipeline rank holds, and the longest paths.
#pragma once

#include "model/cost/hardware_cost.h"
#include "model/datapath.h"
#include "tables/table_set.h"

#include <string>

namespace bumpsim {

struct design_choice {
    std::string rotation = "paper", illumination = "paper";
    numeric_config numeric;
    uint32_t vru_lanes = 2;   // rotation datapaths (L and H side by side)
    uint32_t iu_lanes = 1;    // illumination datapaths (each: both dot products, both light tables)
    uint32_t vru_stages = 12, iu_stages = 8;  // pipeline ranks: the units' latencies in cycles
};

struct design_inventory {
    unit_inventory vru, iu;
};

// Throws model_bug for an unknown algorithm name (from make_rotation,
// make_illumination). The `reference` algorithms are not hardware: they instantiate nothing.
design_inventory inventory_of(const design_choice& d);

// Whether the shared ROMs, register words and paths of `algorithm` in `unit` ("vru", "iu") are
// stated; without them a design is costed with one ROM per read and no critical path.
bool has_hardware_facts(const std::string& unit, const std::string& algorithm);

// The ROMs that a unit reading `reads` per call instantiates, per call: one per read, except that
// reads sharing an address in `algorithm` share a ROM (the paper's sin & cos and 1/sin & 1/cos
// tables). `unit` is "vru" or "iu".
std::vector<rom_instance> roms_of(const std::string& unit, const std::string& algorithm, const op_counts& reads,
                                  const table_set& tables);

// What the datapath of a frame did (operations and table reads, with each table's widths; the
// reads of the vector-indexed maps of `illumination`, if it has any, at the maps' address
// width), plus its memory bytes.
frame_activity activity_of(const op_counts& ops, const table_set& tables, uint64_t memory_bytes,
                           const std::string& illumination);

}  // namespace bumpsim
