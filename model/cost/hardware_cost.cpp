#include "model/cost/hardware_cost.h"

#include <algorithm>
#include <cmath>

namespace bumpsim {

namespace {

double linear(int bits) { return bits / 32.0; }
double quadratic(int bits) { return linear(bits) * linear(bits); }

// The reference ROM of the paper's ratio: 2^10 entries of 16 bits.
constexpr double reference_rom_bits = 1024.0 * 16.0;
// The SRAM of the published read energy: 8 KB read 64 bits at a time.
constexpr double reference_sram_bits = 8192.0 * 8.0;
constexpr double reference_sram_width = 64.0;

}  // namespace

double rom_instance::bits() const {
    return static_cast<double>(count) * std::ldexp(1.0, address_bits) * entry_bits * functions;
}

uint32_t unit_inventory::rom_count() const {
    uint32_t n = 0;
    for (const rom_instance& r : roms) n += r.count;
    return n;
}

uint32_t unit_inventory::map_count() const {
    uint32_t n = 0;
    for (const rom_instance& r : roms)
        if (r.map) n += r.count;
    return n;
}

double rom_area(const rom_instance& r, const unit_costs& c) { return c.rom_area * r.bits() / reference_rom_bits; }

unit_area area_of(const unit_inventory& u, const unit_costs& c) {
    unit_area a;
    const int w = u.datapath_bits;
    a.multipliers = u.multipliers * c.multiplier_area * quadratic(w);
    a.adders = u.adders * c.adder_area * linear(w);
    a.dividers = u.dividers * c.divider_area * quadratic(w);
    a.square_roots = u.square_roots * c.square_root_area * quadratic(w);
    for (const rom_instance& r : u.roms) a.roms += rom_area(r, c);
    a.registers = static_cast<double>(u.pipeline_stages) * u.register_words * w * c.register_bit_area;
    return a;
}

double critical_path_delay(const unit_inventory& u, const unit_costs& c) {
    double longest = 0.0;
    for (const path_ops& p : u.paths)
        longest = std::max(longest, p.multiplies * c.multiplier_delay + p.adds * c.adder_delay +
                                        p.divides * c.divider_delay + p.square_roots * c.square_root_delay +
                                        p.rom_reads * c.rom_delay);
    return longest;
}

double table_read_energy_pj(int address_bits, int entry_bits, const unit_costs& c) {
    const double bits = std::ldexp(1.0, address_bits) * entry_bits;
    return c.sram_read_energy_pj * std::sqrt(bits / reference_sram_bits) * (entry_bits / reference_sram_width);
}

frame_energy energy_of(const frame_activity& a, const unit_costs& c) {
    frame_energy e;
    const int w = a.datapath_bits;
    e.arithmetic_pj = a.multiplies * c.multiply_energy_pj * quadratic(w) + a.adds * c.add_energy_pj * linear(w) +
                      a.divides * c.divide_energy_pj * quadratic(w) +
                      a.square_roots * c.square_root_energy_pj * quadratic(w);
    for (const table_reads_of& t : a.tables)
        e.tables_pj += t.reads * table_read_energy_pj(t.address_bits, t.entry_bits, c);
    e.memory_pj = a.memory_bytes * c.dram_energy_pj_per_byte;
    return e;
}

}  // namespace bumpsim
