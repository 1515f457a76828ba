#include "testbench/unit/sampling.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace bumpsim {

direction_sampler::direction_sampler(uint64_t seed, uint32_t stream) {
    // seed_seq's algorithm is specified by the standard too: portable.
    std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), stream};
    rng_.seed(seq);
}

double direction_sampler::uniform() { return std::ldexp(static_cast<double>(rng_() >> 11), -53); }

polar direction_sampler::with_z(double z) {
    const double phi = two_pi * uniform();
    return {phi, std::acos(std::clamp(z, -1.0, 1.0))};
}

polar direction_sampler::on_sphere() { return with_z(2.0 * uniform() - 1.0); }

polar direction_sampler::on_hemisphere_about(const polar& n) {
    const polar a = on_sphere();
    if (glm::dot(to_cartesian(a), to_cartesian(n)) >= 0.0) return a;
    return {wrap_phi(a.phi + pi), pi - a.theta};  // the antipode
}

polar direction_sampler::in_cone_about_z(double max_theta) {
    return with_z(1.0 - uniform() * (1.0 - std::cos(max_theta)));
}

}  // namespace bumpsim
