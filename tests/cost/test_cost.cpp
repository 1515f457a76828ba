// The cost model's arithmetic: the unit costs scale as docs/cost_model.md states, and the
// inventory of a configured design follows the algorithms' own operation tables.
#include "model/cost/design_inventory.h"
#include "model/illumination.h"
#include "model/rotation.h"

#include <catch2/catch.hpp>

using namespace bumpsim;


namespace {

unit_inventory unit_with(uint32_t mul, uint32_t add, int bits) {
    unit_inventory u;
    u.multipliers = mul;
    u.adders = add;
    u.datapath_bits = bits;
    return u;
}

uint64_t reads_in(const std::vector<rom_instance>& roms) {
    uint64_t n = 0;
    for (const rom_instance& r : roms) n += static_cast<uint64_t>(r.count) * r.functions;
    return n;
}

}  // namespace

TEST_CASE("cost: areas scale with width as stated") {
    const unit_costs c;
    CHECK(area_of(unit_with(1, 0, 32), c).total() == Approx(1.0));
    CHECK(area_of(unit_with(1, 0, 16), c).total() == Approx(0.25));  // quadratic
    CHECK(area_of(unit_with(0, 32, 32), c).total() == Approx(1.0));  // 32 adders = 1 multiplier
    CHECK(area_of(unit_with(0, 1, 16), c).total() == Approx(c.adder_area / 2));  // linear
    // The paper's ratio: a ROM of 2^10 x 16 bits is 1/4 of the multiplier; ROMs scale with bits.
    CHECK(rom_area({"t", 10, 16, 1, 1, false}, c) == Approx(0.25));
    CHECK(rom_area({"t", 8, 16, 1, 1, false}, c) == Approx(0.25 / 4));
    CHECK(rom_area({"sin & cos", 10, 16, 2, 3, false}, c) == Approx(0.25 * 6));
    unit_inventory u;
    u.pipeline_stages = 4;
    u.register_words = 2;
    u.datapath_bits = 32;
    CHECK(area_of(u, c).registers == Approx(4 * 2 * 32 * c.register_bit_area));
}

TEST_CASE("cost: the critical path is the longest of a unit's paths") {
    unit_costs c;
    unit_inventory u;
    u.paths = {{2, 5, 0, 0, 4}, {1, 4, 0, 0, 4}};
    CHECK(critical_path_delay(u, c) == Approx(2 * 1.0 + 5 * 0.25 + 4 * 0.5));
    c.multiplier_delay = 0.1;  // now the adders decide; still the first path
    CHECK(critical_path_delay(u, c) == Approx(0.2 + 1.25 + 2.0));
    u.paths.push_back({0, 0, 1, 0, 0});  // one divider beats both
    CHECK(critical_path_delay(u, c) == Approx(c.divider_delay));
    CHECK(critical_path_delay(unit_inventory{}, c) == 0.0);
}

TEST_CASE("cost: energy of a known activity") {
    const unit_costs c;
    frame_activity a;
    a.multiplies = 10;
    a.adds = 100;
    a.memory_bytes = 8;
    a.tables.push_back({"sram", 3, 10, 64});  // 2^10 x 64 bits = 8 KB, the published SRAM
    const frame_energy e = energy_of(a, c);
    CHECK(e.arithmetic_pj == Approx(10 * 3.1 + 100 * 0.1));
    CHECK(e.tables_pj == Approx(3 * 10.0));
    CHECK(e.memory_pj == Approx(1950.0));  // one 64-bit DRAM access, the middle of 1.3-2.6 nJ
    CHECK(table_read_energy_pj(12, 64, c) == Approx(20.0));  // 4x the size: 2x the energy
    a.datapath_bits = 16;
    CHECK(energy_of(a, c).arithmetic_pj == Approx(10 * 3.1 / 4 + 100 * 0.1 / 2));
}

TEST_CASE("cost: a design instantiates its algorithms' operations, per lane") {
    for (const std::string& rotation : rotation_algorithm_names())
        for (const std::string& illumination : illumination_algorithm_names()) {
            design_choice d;
            d.rotation = rotation;
            d.illumination = illumination;
            d.vru_lanes = 3;
            d.iu_lanes = 2;
            const design_inventory inv = inventory_of(d);
            const auto r = make_rotation(rotation, d.numeric);
            const auto i = make_illumination(illumination, d.numeric, phong_params{});
            const op_counts& rc = r->path_counts();
            const op_counts& ic = i->shade_path_counts(true);
            INFO(rotation << " / " << illumination);
            CHECK(has_hardware_facts("vru", rotation));  // shared ROMs, registers, paths stated
            CHECK(has_hardware_facts("iu", illumination));
            CHECK(inv.vru.multipliers == 3 * rc.multiplies);
            CHECK(inv.vru.adders == 3 * rc.adds);
            CHECK(inv.vru.dividers == 3 * rc.divides);
            CHECK(inv.vru.square_roots == 3 * rc.square_roots);
            CHECK(reads_in(inv.vru.roms) == 3 * rc.table_accesses());  // every read has its ROM port
            CHECK(inv.iu.multipliers == 2 * ic.multiplies);
            CHECK(inv.iu.adders == 2 * ic.adds);
            CHECK(reads_in(inv.iu.roms) == 2 * ic.table_accesses());
        }
}

TEST_CASE("cost: ROMs take the tables' widths, and the paper's shared ROMs") {
    numeric_config n;
    n.index_bits = 8;
    n.entry_bits = 12;
    n.light_index_bits = 9;
    design_choice d;
    d.numeric = n;
    d.vru_lanes = 1;
    const design_inventory inv = inventory_of(d);
    // Section 5.1: two sin & cos ROMs, one 1/sin & 1/cos ROM, asin, atan, T_prop.
    CHECK(inv.vru.rom_count() == 6);
    for (const rom_instance& r : inv.vru.roms) {
        CHECK(r.address_bits == 8);
        CHECK(r.entry_bits == 12);
        CHECK(r.functions == ((r.name == "sin & cos" || r.name == "1/sin & 1/cos") ? 2 : 1));
    }
    int light_tables = 0;
    for (const rom_instance& r : inv.iu.roms)
        if (r.name == "diffuse" || r.name == "specular") {
            CHECK(r.address_bits == 9);
            ++light_tables;
        }
    CHECK(light_tables == 2);
    // The reference algorithms are not hardware.
    d.rotation = d.illumination = "reference";
    const design_inventory none = inventory_of(d);
    CHECK(area_of(none.vru, unit_costs{}).total() == 0.0);
    CHECK(area_of(none.iu, unit_costs{}).total() == 0.0);
}

TEST_CASE("cost: angular-xyz holds the paper's multipliers + 2 and quarter-wave sin & cos ROMs") {
    design_choice d;
    d.rotation = "angular-xyz";
    d.illumination = "cartesian-positive";
    d.numeric.index_bits = 10;
    const design_inventory inv = inventory_of(d);
    design_choice paper;
    const design_inventory p = inventory_of(paper);
    CHECK(inv.vru.multipliers + inv.iu.multipliers == p.vru.multipliers + p.iu.multipliers + 2);
    CHECK(inv.vru.multipliers == 4);  // 2 per lane, L and H
    CHECK(inv.vru.dividers + inv.vru.square_roots + inv.iu.dividers + inv.iu.square_roots == 0);
    // The model reads full-turn tables at 12 bits; the ROMs hold a quarter turn at 10.
    CHECK(make_rotation("angular-xyz", d.numeric)->tables()[table_id::sin].index().bits == 12);
    bool sin_cos = false;
    for (const rom_instance& r : inv.vru.roms) {
        INFO(r.name);
        CHECK(r.address_bits == 10);
        sin_cos = sin_cos || r.name == "sin & cos";
    }
    CHECK(sin_cos);
    // Light tables: 10-bit, as the paper's.
    for (const rom_instance& r : inv.iu.roms) CHECK(r.address_bits == 10);
}
