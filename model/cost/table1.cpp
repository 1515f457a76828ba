#include "model/cost/table1.h"
#include "model/errors.h"

#include <cmath>
#include <stdexcept>

namespace bumpsim {

bool step_counts::operator==(const step_counts& o) const {
    return multipliers == o.multipliers && dividers == o.dividers && square_roots == o.square_roots &&
           adders == o.adders && luts == o.luts && maps == o.maps;
}

step_counts counts_of(const unit_inventory& u) {
    step_counts s;
    s.multipliers = u.multipliers;
    s.dividers = u.dividers;
    s.square_roots = u.square_roots;
    s.adders = u.adders;
    s.maps = u.map_count();
    s.luts = u.rom_count() - s.maps;
    return s;
}

frame_activity activity_of(const unit_inventory& u) {
    frame_activity a;
    a.datapath_bits = u.datapath_bits;
    a.multiplies = u.multipliers;
    a.adds = u.adders;
    a.divides = u.dividers;
    a.square_roots = u.square_roots;
    for (const rom_instance& r : u.roms)  // a shared-address ROM reads all its words at once
        a.tables.push_back({r.name, r.count, r.address_bits, r.entry_bits * r.functions});
    return a;
}

namespace {

// Each design of the table as the model runs it: the preset that renders it
// (testbench/config/presets.cpp; tests/cost/test_table1.cpp checks that the two agree) and its
// rotation and illumination algorithms.
struct modelled_design {
    const char* design;
    const char* preset;
    const char* rotation;
    const char* illumination;
};
const modelled_design modelled_designs[] = {
    {"SGI", "cartesian", "cartesian", "cartesian"},   {"IMEM", "imem", "exact-angular", "imem"},
    {"Kim", "kim", "exact-angular", "kim"},           {"Ernst", "ernst", "cartesian", "ernst"},
    {"Ours", "paper", "paper", "paper"},              {"exact-angular", "exact-angular", "exact-angular", "paper"},
    {"angular-xyz", "angular-xyz", "angular-xyz", "cartesian-positive"},
    {"Blinn", "blinn", "blinn", "cartesian"},         {"Truga001", "truga001", "cartesian", "truga001"},
    {"Visa+", "visa", "cartesian", "visa"},           {"Texram", "texram", "texram", "cartesian"},
};

const modelled_design& design_named(const std::string& design) {
    for (const modelled_design& d : modelled_designs)
        if (design == d.design) return d;
    throw model_bug("Table 1: no modelled design " + design);
}

// The environment setup (L and H, two rotation lanes) and the illumination (one IU lane) of a
// design as the model runs it.
design_inventory modelled(const std::string& design, const numeric_config& n) {
    const modelled_design& m = design_named(design);
    design_choice d;
    d.rotation = m.rotation;
    d.illumination = m.illumination;
    d.numeric = n;
    d.vru_lanes = 2;
    d.iu_lanes = 1;
    d.vru_stages = d.iu_stages = 0;  // Table 1 counts arithmetic and tables, not pipeline registers
    return inventory_of(d);
}

const char* const matrix_note =
    "the paper (section 5.3): SGI, Ernst and Kim also recompute the transform matrix per pixel, which Table 1 "
    "leaves out; so does the model (the frame T, B, N enters the VRU as an input)";

}  // namespace

std::vector<table1_row> table1_rows(const numeric_config& n) {
    std::vector<table1_row> rows;
    const design_inventory sgi = modelled("SGI", n);
    const design_inventory kim = modelled("Kim", n);
    const design_inventory ernst = modelled("Ernst", n);
    const design_inventory ours = modelled("Ours", n);
    const design_inventory exact = modelled("exact-angular", n);
    const design_inventory xyz = modelled("angular-xyz", n);
    const design_inventory imem = modelled("IMEM", n);
    const design_inventory blinn = modelled("Blinn", n);
    const design_inventory truga = modelled("Truga001", n);
    const design_inventory visa = modelled("Visa+", n);
    const design_inventory texram = modelled("Texram", n);

    rows.push_back({"SGI", "[16]", "Cartesian", "model: vru=cartesian x2 (L, H), iu=cartesian", sgi.vru, sgi.iu,
                    step_counts{27, 9, 3, 18, 0, 0}, std::nullopt, true,
                    {"setup: the paper counts three normalisations (its text: 9 multipliers, 3 SQRT, 9 dividers, 6 "
                     "adders), the model two (L and H): the difference, 3 mul + 3 div + 1 sqrt + 2 add, is one more "
                     "normalised vector (presumably the interpolated N)",
                     matrix_note,
                     "illumination: Table 1 prints 'not available'; the model's Cartesian IU is two dot products "
                     "(3 mul, 2 add each), the two light tables and the adder D + S"}, "", "", ""});
    rows.push_back({"IMEM", "[22]", "polar", "model: vru=exact-angular x2 (stand-in), iu=imem", imem.vru, imem.iu,
                    step_counts{5, 0, 0, 2, 3, 1}, step_counts{8, 0, 0, 4, 5, 2}, false,
                    {"setup: IMEM's three rotations of 2 adds and 1 LUT each (section 2; Table 1 prints 5 mul, 2 add, "
                     "3 LUT and a 32 KB map) are not modelled: its preset rotates with the exact angular algorithm, "
                     "whose counts are shown",
                     "illumination: the two light maps are the model's, 2^20 x 16 bits each (2 MB; section 5.2: "
                     "2^20 x 16 bits and more, section 5.3: 1 MB), addressed by N' about L and about H; the address "
                     "generation (Table 1: 8 mul, 4 add, 5 LUT) is modelled by two exact angular rotations, hence "
                     "the larger counts (docs/numeric_core.md, IMEM)"}, "", "", ""});
    rows.push_back({"Kim", "[17]", "polar", "model: vru=exact-angular x2 (stand-in), iu=kim", kim.vru, kim.iu,
                    step_counts{31, 0, 0, 18, 6, 0}, step_counts{6, 0, 0, 5, 12, 0}, false,
                    {"setup: the model has no Kim environment setup (31 multipliers by Table 1); its kim preset "
                     "rotates with the exact angular algorithm, whose counts are shown",
                     matrix_note, "illumination: equal (eqs. 3/4 with E2 corrected: 5 reads, 3 mul, 2 add per dot "
                     "product)"}, "", "", ""});
    rows.push_back({"Ernst", "[20]", "Cartesian", "model: vru=cartesian x2 (L, H), iu=ernst", ernst.vru, ernst.iu,
                    step_counts{27, 9, 3, 18, 0, 0}, step_counts{7, 0, 0, 5, 1, 0}, false,
                    {"setup: SGI's scheme with k = -1 (only the bump map's content differs): the SGI row's difference "
                     "(one normalisation) applies",
                     matrix_note,
                     "illumination (Phong, straightforward): two Cartesian dot products (6 mul, 4 add), Ii kd N.L "
                     "(1 mul), a power table for Ii ks (N.H)^n (1 LUT), D + S (1 add), and the adder of the ambient "
                     "term Ia ka: 6 adders against Table 1's 5, which leaves the ambient term out"}, "", "", ""});
    rows.push_back({"Ours", "", "polar", "model: vru=paper x2, iu=paper", ours.vru, ours.iu,
                    step_counts{6, 0, 0, 16, 12, 0}, step_counts{2, 0, 0, 11, 8, 0}, false,
                    {"setup: equal: per vector 3 mul, 8 add and six ROMs (two sin & cos, one 1/sin & 1/cos, asin, "
                     "atan, T_prop: 9 reads)",
                     "illumination: 13 adders against Table 1's 11 (erratum E6, docs/errata.md): eqs. 28/29 need 6 "
                     "per dot product and one for D + S, as section 5.2 says"}, "", "", ""});
    rows.push_back({"exact-angular", "", "polar", "model: vru=exact-angular x2, iu=paper", exact.vru, exact.iu,
                    std::nullopt, std::nullopt, false,
                    {"not in the paper: the exact rotation with the paper's building blocks (docs/numeric_core.md): "
                     "15 reads per vector, 11 ROMs (four sin & cos)"}, "", "", ""});
    rows.push_back({"angular-xyz", "", "Cartesian", "model: vru=angular-xyz x2, iu=cartesian-positive", xyz.vru, xyz.iu,
                    std::nullopt, std::nullopt, false,
                    {"not in the paper: exact-angular's x', y', z' without its atan2 (2 mul per vector), quarter-wave "
                     "sin & cos ROMs, Cartesian dot products with light tables over [0, 1] (docs/numeric_core.md)"},
                    "", "", ""});
    rows.push_back({"Blinn", "[11]", "Cartesian", "model: vru=blinn x2, iu=cartesian", blinn.vru, blinn.iu,
                    std::nullopt, std::nullopt, false,
                    {"setup: Blinn perturbs N in object space (eq. 1; the paper's text: 20 multiplies and 8 adds); "
                     "the model computes the equivalent dot products by taking L and H into the frame T, B, N "
                     "(9 mul, 6 add each, no normalisation), the perturbation itself precomputed in the bump map "
                     "(docs/numeric_core.md, Blinn)",
                     "illumination: Cartesian dot products and the light tables"}, "", "", ""});
    rows.push_back({"Truga001", "[14,15]", "polar", "model: vru=cartesian x2, iu=truga001", truga.vru, truga.iu,
                    std::nullopt, std::nullopt, false,
                    {"setup: the matrix transform (section 2) as the cartesian rotation",
                     "illumination: N'.L' by the angular identity (2 mul, 4 add, 4 LUT), the reflection angle from "
                     "the angles as linear coordinates (7 mul, 5 add with a comparator, 4 LUT), the two light tables, D + S; assumed, "
                     "the paper gives no counts (docs/numeric_core.md, Truga001)"}, "", "", ""});
    rows.push_back({"Visa+", "[13,21]", "Cartesian", "model: vru=cartesian x2, iu=visa (float mode)", visa.vru, visa.iu,
                    std::nullopt, std::nullopt, false,
                    {"setup: the per-pixel matrix as the cartesian rotation; the recomputation of A is not counted",
                     "illumination: per light map N' through A's frame (9 mul, 6 add), phi = atan(y / x) (1 div, "
                     "1 LUT), the map addressed by (phi, z): two 2^20 x 16-bit maps, D + S (docs/numeric_core.md, "
                     "Visa+)"}, "", "", ""});
    rows.push_back({"Texram", "[19]", "Cartesian", "model: vru=texram x2, iu=cartesian", texram.vru, texram.iu,
                    std::nullopt, std::nullopt, false,
                    {"setup: per vector N normalised, e1 = h x N (h = +z: wiring) normalised, e2 = N x e1, A into "
                     "(e1, e2, N): 20 mul, 12 add, 5 div, 2 sqrt (docs/numeric_core.md, Texram)",
                     "illumination: Cartesian dot products and the light tables"}, "", "", ""});
    for (table1_row& r : rows) {  // the preset and algorithms, from the one list above
        const modelled_design& m = design_named(r.design);
        r.preset = m.preset;
        r.rotation = m.rotation;
        r.illumination_algorithm = m.illumination;
    }
    return rows;
}

}  // namespace bumpsim
