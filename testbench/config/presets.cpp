#include "testbench/config/presets.h"

#include "model/errors.h"

namespace bumpsim {

const std::vector<preset>& presets() {
    // Keys and choices are validated by parameters::set when a preset is applied; the tests
    // apply every preset, so a renamed key fails there and not in a user's hands.
    static const std::vector<preset> table{
        {"paper",
         "the paper's architecture: angular rotation (eqs. 6-22, E1 corrected) and illumination "
         "(eqs. 28/29, E8 corrected), 10-bit ROMs, 8 + 8-bit polar texels (the defaults)",
         {"vru.algorithm=paper", "iu.algorithm=paper"}},
        {"exact-angular",
         "the paper's pipeline with an exact rotation in angles (same building blocks, 15 table reads "
         "per vector)",
         {"vru.algorithm=exact-angular", "iu.algorithm=paper"}},
        {"cartesian",
         "SGI / Peercy: L and H rotated by the 3x3 tangent matrix and normalised, Cartesian dot "
         "products, x, y, z 8-bit texels, vectors interpolated component-wise",
         {"vru.algorithm=cartesian", "iu.algorithm=cartesian", "bvf.format=cartesian",
          "raster.interpolation=cartesian"}},
        {"ernst",
         "Ernst et al. 1998: SGI's set-up (the cartesian rotation; k = -1 lives in the bump map) and Phong "
         "computed straightforwardly: Cartesian dot products, the diffuse term by a multiplier, a power table",
         {"vru.algorithm=cartesian", "iu.algorithm=ernst", "bvf.format=cartesian",
          "raster.interpolation=cartesian"}},
        {"kim",
         "Kim, Lee, Park 2001: angular illumination (eqs. 3-4, 6 multipliers) with light tables; its "
         "exact environment setup modelled by the exact angular rotation",
         {"vru.algorithm=exact-angular", "iu.algorithm=kim"}},
        {"blinn",
         "Blinn 1978: the normal perturbed in object space, as its equivalent: L and H into the frame "
         "T, B, N by 3 dot products, no normalisation; Cartesian dot products and texels",
         {"vru.algorithm=blinn", "iu.algorithm=cartesian", "bvf.format=cartesian",
          "raster.interpolation=cartesian"}},
        {"imem",
         "IMEM (Kugler 1998): polar normal, diffuse and specular light maps of 2^20 x 16 bits addressed "
         "by N' about L and H (exact angular address generation); rotation by the exact angular one",
         {"vru.algorithm=exact-angular", "iu.algorithm=imem"}},
        {"truga001",
         "Truga001 (Ikedo, Ma 1998): the matrix transform (the cartesian rotation), Phong in angles "
         "with the reflection angle from the angles taken as linear coordinates",
         {"vru.algorithm=cartesian", "iu.algorithm=truga001"}},
        {"visa",
         "Visa+ (Bennebroek et al. 1997), float mode: the matrix transform, light maps addressed by "
         "N' about L and H through a divide and an atan; Cartesian texels",
         {"vru.algorithm=cartesian", "iu.algorithm=visa", "numeric.float_mode=true", "bvf.format=cartesian",
          "raster.interpolation=cartesian"}},
        {"texram",
         "Texram (Schilling et al. 1996): the local frame from N and the constant axis +z per pixel "
         "(normalisations, cross products), Cartesian dot products and texels",
         {"vru.algorithm=texram", "iu.algorithm=cartesian", "bvf.format=cartesian",
          "raster.interpolation=cartesian"}},
        {"angular-xyz",
         "beyond the paper: exact-angular's x', y', z' by product-to-sum (2 multipliers per vector, no atan2), "
         "quarter-wave sin & cos ROMs, Cartesian dot products with light tables over [0, 1]; Cartesian texels, "
         "angles interpolated as in the paper (docs/numeric_core.md)",
         {"vru.algorithm=angular-xyz", "iu.algorithm=cartesian-positive", "bvf.format=cartesian"}},
        {"reference",
         "double precision: reference rotation and illumination, exact functions, unquantised "
         "arithmetic, 16 + 16-bit polar texels",
         {"vru.algorithm=reference", "iu.algorithm=reference", "numeric.float_mode=true",
          "bvf.phi_bits=16", "bvf.theta_bits=16"}},
        {"ideal",
         "per-pixel ideal: reference with N and the tangent frame interpolated perspective-correctly as "
         "vectors, L, V and H formed per fragment from the interpolated position, Blinn-Phong in double precision",
         {"vru.algorithm=reference", "iu.algorithm=reference", "numeric.float_mode=true",
          "bvf.phi_bits=16", "bvf.theta_bits=16", "raster.interpolation=cartesian", "raster.vectors=per-fragment"}},
    };
    return table;
}

const preset* find_preset(const std::string& name) {
    for (const preset& p : presets())
        if (p.name == name) return &p;
    return nullptr;
}

std::string preset_names_text() {
    std::string names;
    for (const preset& p : presets()) names += (names.empty() ? "" : ", ") + p.name;
    return names;
}

void apply_preset(parameters& params, const std::string& name, const std::string& option) {
    const preset* p = find_preset(name);
    if (!p) throw user_error(option + " " + name + ": unknown preset (one of: " + preset_names_text() + ")");
    for (const std::string& o : p->overrides) params.set(o);
}

}  // namespace bumpsim
