// Table 1 from the model: the rows the model instantiates against the numbers the paper prints.
#include "model/cost/table1.h"
#include "testbench/config/presets.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace bumpsim;

namespace {

const table1_row& row(const std::vector<table1_row>& rows, const std::string& design) {
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const table1_row& r) { return r.design == design; });
    REQUIRE(it != rows.end());
    return *it;
}

bool mentions(const table1_row& r, const std::string& text) {
    return std::any_of(r.notes.begin(), r.notes.end(),
                       [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

}  // namespace

TEST_CASE("table1: Ours as the model instantiates it against the paper's row") {
    const auto rows = table1_rows();
    const table1_row& ours = row(rows, "Ours");
    // Environment setup: 6 multipliers, 12 LUTs, 16 adders, nothing else, as printed.
    const step_counts setup = counts_of(ours.setup);
    CHECK(setup.multipliers == 6);
    CHECK(setup.luts == 12);
    CHECK(setup.adders == 16);
    CHECK(setup.dividers + setup.square_roots + setup.maps == 0);
    REQUIRE(ours.printed_setup);
    CHECK(setup == *ours.printed_setup);
    // Illumination: 2 multipliers and 8 LUTs as printed; 13 adders against 11 (E6), explained.
    const step_counts illumination = counts_of(ours.illumination);
    REQUIRE(ours.printed_illumination);
    CHECK(illumination.multipliers == ours.printed_illumination->multipliers);
    CHECK(illumination.luts == ours.printed_illumination->luts);
    CHECK(illumination.adders == 13);
    CHECK(ours.printed_illumination->adders == 11);
    CHECK(mentions(ours, "E6"));
}

TEST_CASE("table1: SGI is the paper's row less one normalisation, Kim's illumination is as printed") {
    const auto rows = table1_rows();
    const table1_row& sgi = row(rows, "SGI");
    const step_counts m = counts_of(sgi.setup);
    REQUIRE(sgi.printed_setup);
    const step_counts& p = *sgi.printed_setup;
    CHECK(p.multipliers - m.multipliers == 3);  // x^2 + y^2 + z^2
    CHECK(p.adders - m.adders == 2);
    CHECK(p.square_roots - m.square_roots == 1);
    CHECK(p.dividers - m.dividers == 3);
    CHECK(sgi.printed_illumination_na);
    CHECK(mentions(sgi, "matrix per pixel"));

    const table1_row& kim = row(rows, "Kim");
    REQUIRE(kim.printed_illumination);
    CHECK(counts_of(kim.illumination) == *kim.printed_illumination);
}

TEST_CASE("table1: every design has its rows, each difference from the paper explained") {
    const auto rows = table1_rows();
    const char* expected[] = {"SGI", "IMEM", "Kim", "Ernst", "Ours", "exact-angular", "angular-xyz", "Blinn", "Truga001", "Visa+", "Texram"};
    REQUIRE(rows.size() == std::size(expected));
    for (size_t i = 0; i < rows.size(); ++i) {
        const table1_row& r = rows[i];
        INFO(r.design);
        CHECK(r.design == expected[i]);
        CHECK_FALSE(r.notes.empty());
        const bool differs = (r.printed_setup && !(counts_of(r.setup) == *r.printed_setup)) ||
                             (r.printed_illumination && !(counts_of(r.illumination) == *r.printed_illumination));
        if (differs) CHECK(r.notes.size() >= 2);
    }
    // IMEM's maps are vector-indexed and large: 2^20 x 16 bits and more in the paper's words.
    const table1_row& imem = row(rows, "IMEM");
    CHECK(imem.illumination.map_count() == 2);
    CHECK(area_of(imem.illumination, unit_costs{}).roms > 100.0);
}

// One list of designs: every row's algorithms are those of the preset that renders it, and every
// preset but the reference has its row (the cost model costs what the renderer instantiates).
TEST_CASE("table1: each row is a preset's design, each preset but the reference and the ideal a row") {
    const auto rows = table1_rows();
    for (const table1_row& r : rows) {
        INFO(r.design);
        const preset* p = find_preset(r.preset);
        REQUIRE(p);
        auto sets = [&](const std::string& o) {
            return std::find(p->overrides.begin(), p->overrides.end(), o) != p->overrides.end();
        };
        CHECK(sets("vru.algorithm=" + r.rotation));
        CHECK(sets("iu.algorithm=" + r.illumination_algorithm));
        CHECK(r.setup.algorithm == r.rotation);
        CHECK(r.illumination.algorithm == r.illumination_algorithm);
    }
    for (const preset& p : presets()) {
        if (p.name == "reference" || p.name == "ideal") continue;  // exact arithmetic: no hardware
        INFO(p.name);
        CHECK(std::any_of(rows.begin(), rows.end(), [&](const table1_row& r) { return r.preset == p.name; }));
    }
}

// IMEM's and Visa+'s light maps are instantiated as maps of 2^20 entries of the entry width.
TEST_CASE("table1: the map designs instantiate two 2^20 x 16-bit light maps") {
    const auto rows = table1_rows();
    for (const char* design : {"IMEM", "Visa+"}) {
        INFO(design);
        const table1_row& r = row(rows, design);
        int maps = 0;
        for (const rom_instance& rom : r.illumination.roms)
            if (rom.map) {
                ++maps;
                CHECK(rom.address_bits == 20);
                CHECK(rom.entry_bits == 16);
                CHECK(rom.bits() == Approx(1048576.0 * 16));
            }
        CHECK(maps == 2);
    }
}
