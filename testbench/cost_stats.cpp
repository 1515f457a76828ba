#include "testbench/cost_stats.h"

#include <limits>
#include <string>

namespace bumpsim {

namespace {

// Every unit cost: key, member, unit, description (the defaults are unit_costs' own).
struct cost_key {
    const char* key;
    double unit_costs::*member;
    const char* unit;
    const char* description;
};

const cost_key cost_keys[] = {
    {"cost.multiplier_area", &unit_costs::multiplier_area, "mul32 areas", "area of a 32 x 32-bit multiplier (the unit of area); quadratic in width"},
    {"cost.adder_area", &unit_costs::adder_area, "mul32 areas", "area of a 32-bit adder; linear in width"},
    {"cost.divider_area", &unit_costs::divider_area, "mul32 areas", "area of a 32-bit divider; quadratic in width"},
    {"cost.square_root_area", &unit_costs::square_root_area, "mul32 areas", "area of a 32-bit square root; quadratic in width"},
    {"cost.rom_area", &unit_costs::rom_area, "mul32 areas", "area of a ROM of 2^10 16-bit entries (paper's ref. [23]: 1/4); linear in bits"},
    {"cost.register_bit_area", &unit_costs::register_bit_area, "mul32 areas", "area of one pipeline register bit"},
    {"cost.multiplier_delay", &unit_costs::multiplier_delay, "mul32 delays", "delay of a multiplier (the unit of delay)"},
    {"cost.adder_delay", &unit_costs::adder_delay, "mul32 delays", "delay of an adder"},
    {"cost.divider_delay", &unit_costs::divider_delay, "mul32 delays", "delay of a divider"},
    {"cost.square_root_delay", &unit_costs::square_root_delay, "mul32 delays", "delay of a square root"},
    {"cost.rom_delay", &unit_costs::rom_delay, "mul32 delays", "delay of a ROM read (paper's ref. [23]: 1/2)"},
    {"cost.add_energy", &unit_costs::add_energy_pj, "pJ", "energy of a 32-bit addition (Horowitz 2014, 45 nm); linear in width"},
    {"cost.multiply_energy", &unit_costs::multiply_energy_pj, "pJ", "energy of a 32-bit multiplication (Horowitz 2014, 45 nm); quadratic in width"},
    {"cost.divide_energy", &unit_costs::divide_energy_pj, "pJ", "energy of a 32-bit division; quadratic in width"},
    {"cost.square_root_energy", &unit_costs::square_root_energy_pj, "pJ", "energy of a 32-bit square root; quadratic in width"},
    {"cost.sram_read_energy", &unit_costs::sram_read_energy_pj, "pJ", "energy of a 64-bit read of an 8 KB SRAM (Horowitz 2014); table reads scale with sqrt(size) and width"},
    {"cost.dram_energy", &unit_costs::dram_energy_pj_per_byte, "pJ/byte", "energy per byte read or written in the memories (DRAM, Horowitz 2014: 1.3-2.6 nJ per 64 bits)"},
};

}  // namespace

void declare_cost_parameters(parameters& p) {
    const unit_costs d;
    for (const cost_key& k : cost_keys)
        p.declare_real(k.key, d.*k.member, k.unit, k.description, 0.0, 1e9);
}

unit_costs unit_costs_from(const parameters& p) {
    unit_costs c;
    for (const cost_key& k : cost_keys) c.*k.member = p.get_real(k.key);
    return c;
}

design_choice design_choice_from(const pipeline_config& c) {
    design_choice d;
    d.rotation = c.frame.shading.rotation;
    d.illumination = c.frame.shading.illumination;
    d.numeric = c.frame.shading.numeric;
    d.vru_lanes = c.vru.lanes;
    d.iu_lanes = c.iu.lanes;
    d.vru_stages = static_cast<uint32_t>(c.vru.latency);
    d.iu_stages = static_cast<uint32_t>(c.iu.latency);
    return d;
}

void add_cost_stats(pipeline& p, const pipeline_config& c, const unit_costs& costs) {
    const design_inventory inv = inventory_of(design_choice_from(c));
    stat_group& g = p.stats().group("cost");
    for (const unit_inventory* u : {&inv.vru, &inv.iu}) {
        stat_group& ug = g.group(u->name);
        const unit_area a = area_of(*u, costs);
        const double delay = critical_path_delay(*u, costs);
        ug.add("area", stat_unit::mul32_areas, "area of the unit's multipliers, adders, dividers, square roots, ROMs and pipeline registers",
           [a] { return a.total(); });
        ug.add("critical_path", stat_unit::mul32_delays, "delay of the unit's longest input-to-output path of operations",
           [delay] { return delay; });
    }
    const double area = area_of(inv.vru, costs).total() + area_of(inv.iu, costs).total();
    g.add("area", stat_unit::mul32_areas, "cost.vru.area + cost.iu.area",
           [area] { return area; });

    const memory* memories[] = {&p.memory.bvf, &p.memory.texture, &p.memory.framebuffer, &p.memory.depth};
    uint64_t bytes = 0;
    for (const memory* m : memories) bytes += m->bytes_read() + m->bytes_written();
    // The light maps' reads (memory.light_maps) are costed as map reads at the maps' size, not as memory bytes.
    const frame_energy e =
        energy_of(activity_of(p.ops(), p.vru.algorithm().tables(), bytes, c.frame.shading.illumination), costs);
    const uint64_t shaded = p.stats().value("fragments.shaded").count;
    stat_group& eg = g.group("energy");
    eg.add("arithmetic", stat_unit::nanojoules, "energy of the frame's multiplications, additions, divisions and square roots (VRU and IU)",
           [e] { return e.arithmetic_pj * 1e-3; });
    eg.add("tables", stat_unit::nanojoules, "energy of the frame's ROM table reads",
           [e] { return e.tables_pj * 1e-3; });
    eg.add("memory", stat_unit::nanojoules, "energy of the bytes read and written in the four memories",
           [e] { return e.memory_pj * 1e-3; });
    eg.add("frame", stat_unit::nanojoules, "arithmetic + tables + memory",
           [e] { return e.total_pj() * 1e-3; });
    eg.add("per_fragment", stat_unit::picojoules_per_fragment, "cost.energy.frame / fragments.shaded",
           [e, shaded] { return shaded ? e.total_pj() / shaded : 0.0; });
}

}  // namespace bumpsim
