// One fragment as it travels down the pipeline: what the rasterizer interpolates, and the fields
// the later stages fill in (bump vector fetch: N'; rotation: L', H'; illumination: the pixel).
#pragma once

#include "model/numeric/polar.h"

#include <array>
#include <cstdint>

namespace bumpsim {

using rgba8 = std::array<uint8_t, 4>;

// Lights a scene may have: each one's L (and H) is interpolated, rotated and shaded per fragment.
constexpr int max_lights = 4;

struct fragment {
    // rasterizer
    uint16_t x = 0, y = 0;  // pixel
    uint32_t depth = 0;     // 32-bit unsigned normalised depth, 0 = near
    int object = 0;         // index into the scene's objects
    double u = 0.0, v = 0.0;  // perspective-correct texture coordinates (repeat addressing)
    uint8_t light_count = 1;  // lights 0 .. light_count - 1 are used
    bool specular = false;    // the object's ks != 0: H is interpolated, rotated and shaded
    polar n;  // interpolated surface normal, object space
    std::array<polar, max_lights> l{};  // light vectors, object space
    std::array<polar, max_lights> h{};  // half vectors, object space ((0, 0) when !specular)
    double twist = 0.0;      // E7: angle from e_theta(n) to the surface tangent, radians
    int8_t handedness = 1;   // +1: bitangent = N x T; -1: mirrored uv
    // bump vector fetch
    polar n_perturbed;  // perturbed normal in reference space ((0, 0) = no bump map)
    rgba8 base_color{255, 255, 255, 255};  // color texture sample or the object's color
    // The object has no bump map (N' = N): the VRU passes the fragment by and the IU takes N.L
    // and N.H from the unrotated angles n, l, h (model/render/shading.h).
    bool unrotated = false;
    // vector rotation unit
    std::array<polar, max_lights> l_ref{};  // L in the reference space of n
    std::array<polar, max_lights> h_ref{};  // H in the reference space of n
    // illumination unit
    double intensity = 0.0;
    rgba8 pixel{0, 0, 0, 255};
};

// What the timing model reads of a fragment shaded ahead (model/render/block_shading.h): the
// BVF's texel addresses (object, u, v), the VRU's rotations (unrotated, light_count, specular),
// the IU's counts and framebuffer write (object, x, y, pixel). 32 bytes against the fragment's
// 368: what crosses from a shading thread to the SystemC thread, and what the units time, when
// nothing else reads the vectors (no fragment file, no light-map reads). The fields have the
// names and types of the fragment's, so that one text of the units' timing reads either
// (tlm/fragment_batch.h, visit_records).
struct fragment_timing {
    uint16_t x = 0, y = 0;
    int32_t object = 0;
    double u = 0.0, v = 0.0;
    rgba8 pixel{0, 0, 0, 255};
    uint8_t light_count = 1;
    bool specular = false;
    bool unrotated = false;
};

inline fragment_timing timing_of(const fragment& f) {
    return {f.x, f.y, f.object, f.u, f.v, f.pixel, f.light_count, f.specular, f.unrotated};
}

}  // namespace bumpsim
