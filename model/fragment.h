// One fragment as it travels down the pipeline: what the rasterizer interpolates, and the fields
// the later stages fill in (bump vector fetch: N'; rotation: L', H'; illumination: the pixel).
#pragma once

#include "model/polar.h"

#include <array>
#include <cstdint>

namespace bumpsim {

using rgba8 = std::array<uint8_t, 4>;

struct fragment {
    // rasterizer
    uint16_t x = 0, y = 0;  // pixel
    uint32_t depth = 0;     // 32-bit unsigned normalised depth, 0 = near
    int object = 0;         // index into the scene's objects
    double u = 0.0, v = 0.0;  // perspective-correct texture coordinates (repeat addressing)
    polar n;  // interpolated surface normal, object space
    polar l;  // light vector, object space
    polar h;  // half vector, object space (left at (0, 0) when the specular term is off)
    // bump vector fetch
    polar n_perturbed;  // perturbed normal in reference space ((0, 0) = no bump map)
    rgba8 base_color{255, 255, 255, 255};  // color texture sample or the object's color
    // vector rotation unit
    polar l_ref;  // L in the reference space of n
    polar h_ref;  // H in the reference space of n
    // illumination unit
    double intensity = 0.0;
    rgba8 pixel{0, 0, 0, 255};
};

}  // namespace bumpsim
