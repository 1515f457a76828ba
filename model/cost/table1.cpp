#include "model/cost/table1.h"

#include <cmath>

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

// A unit the model does not run, from the counts of its description: LUTs of the paper's size
// (2^10 x 16 bits, section 5.2) unless stated, maps of `map_address_bits` x 16 bits.
unit_inventory described(const std::string& name, uint32_t mul, uint32_t div, uint32_t sqrt, uint32_t add,
                         uint32_t luts, uint32_t maps = 0, int map_address_bits = 0) {
    unit_inventory u;
    u.name = name;
    u.algorithm = "description";
    u.multipliers = mul;
    u.dividers = div;
    u.square_roots = sqrt;
    u.adders = add;
    if (luts) u.roms.push_back({"lut", 10, 16, 1, luts, false});
    if (maps) u.roms.push_back({"map", map_address_bits, 16, 1, maps, true});
    return u;
}

// The environment setup (L and H, two rotation lanes) and the illumination (one IU lane) of a
// design the model runs.
design_inventory modelled(const std::string& rotation, const std::string& illumination, const numeric_config& n) {
    design_choice d;
    d.rotation = rotation;
    d.illumination = illumination;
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
    const design_inventory sgi = modelled("cartesian", "cartesian", n);
    const design_inventory kim = modelled("exact-angular", "kim", n);
    const design_inventory ernst = modelled("cartesian", "ernst", n);
    const design_inventory ours = modelled("paper", "paper", n);
    const design_inventory exact = modelled("exact-angular", "paper", n);

    rows.push_back({"SGI", "[16]", "Cartesian", "model: vru=cartesian x2 (L, H), iu=cartesian", sgi.vru, sgi.iu,
                    step_counts{27, 9, 3, 18, 0, 0}, std::nullopt, true,
                    {"setup: the paper counts three normalisations (its text: 9 multipliers, 3 SQRT, 9 dividers, 6 "
                     "adders), the model two (L and H): the difference, 3 mul + 3 div + 1 sqrt + 2 add, is one more "
                     "normalised vector (presumably the interpolated N)",
                     matrix_note,
                     "illumination: Table 1 prints 'not available'; the model's Cartesian IU is two dot products "
                     "(3 mul, 2 add each), the two light tables and the adder D + S"}});
    rows.push_back({"IMEM", "[22]", "polar", "description (the model does not run IMEM)",
                    described("setup", 5, 0, 0, 2, 3, 1, 14), described("illumination", 8, 0, 0, 4, 5, 2, 19),
                    step_counts{5, 0, 0, 2, 3, 1}, step_counts{8, 0, 0, 4, 5, 2}, false,
                    {"counts as printed; the map of the setup is 32 KB (2^14 x 16 bits, section 5.3), the two light "
                     "maps 1 MB each (2^19 x 16 bits; section 5.2 says 2^20 x 16 bits and more)",
                     "section 2 describes three rotations of 2 adds and 1 LUT each, which would be 6 adds and 3 LUTs; "
                     "Table 1 prints 2 adds"}});
    rows.push_back({"Kim", "[17]", "polar", "model: vru=exact-angular x2 (stand-in), iu=kim", kim.vru, kim.iu,
                    step_counts{31, 0, 0, 18, 6, 0}, step_counts{6, 0, 0, 5, 12, 0}, false,
                    {"setup: the model has no Kim environment setup (31 multipliers by Table 1); its kim preset "
                     "rotates with the exact angular algorithm, whose counts are shown",
                     matrix_note, "illumination: equal (eqs. 3/4 with E2 corrected: 5 reads, 3 mul, 2 add per dot "
                     "product)"}});
    rows.push_back({"Ernst", "[20]", "Cartesian", "model: vru=cartesian x2 (L, H), iu=ernst", ernst.vru, ernst.iu,
                    step_counts{27, 9, 3, 18, 0, 0}, step_counts{7, 0, 0, 5, 1, 0}, false,
                    {"setup: SGI's scheme with k = -1 (only the bump map's content differs): the SGI row's difference "
                     "(one normalisation) applies",
                     matrix_note,
                     "illumination (Phong, straightforward): two Cartesian dot products (6 mul, 4 add), Ii kd N.L "
                     "(1 mul), a power table for Ii ks (N.H)^n (1 LUT), D + S (1 add), and the adder of the ambient "
                     "term Ia ka: 6 adders against Table 1's 5, which leaves the ambient term out"}});
    rows.push_back({"Ours", "", "polar", "model: vru=paper x2, iu=paper", ours.vru, ours.iu,
                    step_counts{6, 0, 0, 16, 12, 0}, step_counts{2, 0, 0, 11, 8, 0}, false,
                    {"setup: equal: per vector 3 mul, 8 add and six ROMs (two sin & cos, one 1/sin & 1/cos, asin, "
                     "atan, T_prop: 9 reads)",
                     "illumination: 13 adders against Table 1's 11 (erratum E6, docs/errata.md): eqs. 28/29 need 6 "
                     "per dot product and one for D + S, as section 5.2 says"}});
    rows.push_back({"exact-angular", "", "polar", "model: vru=exact-angular x2, iu=paper", exact.vru, exact.iu,
                    std::nullopt, std::nullopt, false,
                    {"not in the paper: the exact rotation with the paper's building blocks (docs/numeric_core.md): "
                     "15 reads per vector, 11 ROMs (four sin & cos)"}});
    rows.push_back({"Blinn", "[11]", "Cartesian", "description; illumination: model iu=cartesian",
                    described("setup", 21, 3, 1, 14, 0), sgi.iu, std::nullopt, std::nullopt, false,
                    {"setup: per-pixel N' = N + Bu (N x Pv) - Bv (N x Pu) (eq. 1): two cross products (6 mul, 3 add "
                     "each), the two scalings (6 mul), the sums (6 add), then N' normalised (3 mul, 2 add, 1 sqrt, "
                     "3 div); the paper's text counts 20 multiplies and 8 adds for the perturbation alone",
                     "no rotation of L and H: the dot products are taken in object space"}});
    rows.push_back({"Truga001", "[14,15]", "polar", "description",
                    described("setup", 12, 3, 1, 8, 0), described("illumination", 5, 0, 0, 6, 1),
                    std::nullopt, std::nullopt, false,
                    {"setup: the normal transformed by a 3 x 3 matrix (9 mul, 6 add) and normalised (3 mul, 2 add, "
                     "1 sqrt, 3 div)",
                     "illumination (Phong as it is): N.L (3 mul, 2 add), the reflection angle interpolated linearly "
                     "between L and N (1 mul, 2 add), cos^n of it from one table, kd N.L (1 mul), the sums (2 add); "
                     "assumed, the paper gives no counts"}});
    rows.push_back({"Visa+", "[13,21]", "Cartesian", "description",
                    described("setup", 9, 3, 1, 8, 0), described("illumination", 0, 1, 0, 1, 2, 2, 19),
                    std::nullopt, std::nullopt, false,
                    {"setup: the displacement (du, dv) mapped by the per-pixel 3 x 2 matrix A (6 mul, 3 add), added "
                     "to N (3 add), normalised (3 mul, 2 add, 1 sqrt, 3 div); A's per-pixel recomputation not counted",
                     "illumination: the light maps' address from N': phi = atan(y / x) (1 div, 1 LUT), theta from z "
                     "(1 LUT); diffuse and specular maps assumed of IMEM's size (1 MB each); D + S (1 add)"}});
    rows.push_back({"Texram", "[19]", "Cartesian", "description; illumination: model iu=cartesian",
                    described("setup", 24, 6, 2, 16, 0), sgi.iu, std::nullopt, std::nullopt, false,
                    {"setup: the local frame from N and the constant polar axis h: e1 = h x N (6 mul, 3 add) "
                     "normalised (3 mul, 2 add, 1 sqrt, 3 div), e2 = N x e1 (6 mul, 3 add), N normalised (3 mul, "
                     "2 add, 1 sqrt, 3 div), N' = n + Bu e1 + Bv e2 (6 mul, 6 add)",
                     "illumination in object space, as the Cartesian IU"}});
    return rows;
}

}  // namespace bumpsim
