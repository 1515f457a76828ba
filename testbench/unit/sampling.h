// Deterministic random directions for the evaluations, the same on every platform:
// std::mt19937_64's raw output is fixed by the C++ standard (unlike the distributions of
// <random>), and directions are built from it directly. u = the top 53 bits / 2^53, uniform in
// [0, 1); a point uniform on the sphere is z = 2u - 1, phi = 2 pi v (Archimedes).
#pragma once

#include "model/numeric/polar.h"

#include <cstdint>
#include <random>

namespace bumpsim {

class direction_sampler {
public:
    // One stream per (seed, stream): blocks of an evaluation do not share samples.
    direction_sampler(uint64_t seed, uint32_t stream);

    double uniform();  // [0, 1)

    polar on_sphere();
    // Uniform on the hemisphere about n (n.a >= 0): a sphere point, mirrored through the
    // origin when it falls on the other side.
    polar on_hemisphere_about(const polar& n);
    // Uniform in the cone theta <= max_theta about +z (pi / 2: the upper hemisphere).
    polar in_cone_about_z(double max_theta);

private:
    polar with_z(double z);  // phi uniform, cos theta = z

    std::mt19937_64 rng_;
};

}  // namespace bumpsim
