#include "model/numeric/polar.h"

#include "model/numeric/fixed_point.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace bumpsim {

double wrap_phi_out_of_range(double phi) {
    double w = std::fmod(phi, two_pi);
    if (w < 0.0) w += two_pi;
    if (w >= two_pi) w = 0.0;  // fmod of a value just below a multiple can round up
    return w;
}

glm::dvec3 to_cartesian(const polar& p) {
    const double s = std::sin(p.theta);
    return {s * std::cos(p.phi), s * std::sin(p.phi), std::cos(p.theta)};
}

polar to_polar(const glm::dvec3& v) {
    const double rxy = std::hypot(v.x, v.y);
    polar p;
    p.theta = std::atan2(rxy, v.z);  // stable everywhere, unlike acos(z / |v|)
    p.phi = rxy > 0.0 ? wrap_phi(std::atan2(v.y, v.x)) : 0.0;
    return p;
}

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

double angle_between(const polar& a, const polar& b) {
    return angle_between(to_cartesian(a), to_cartesian(b));
}

polar_encoding::code polar_encoding::encode(const polar& p) const {
    const double phi_codes = pow2(phi_bits);  // 2^bits: the same double as ldexp(1, bits)
    const double theta_max = pow2(theta_bits) - 1.0;
    code c;
    const double k = floor_exact(wrap_phi(p.phi) / two_pi * phi_codes + 0.5);
    c.phi = static_cast<uint32_t>(k >= phi_codes ? k - phi_codes : k);  // k in [0, 2^bits]: k mod 2^bits
    const double t = std::clamp(p.theta, 0.0, pi) / pi * theta_max;
    c.theta = static_cast<uint32_t>(floor_exact(t + 0.5));
    return c;
}

}  // namespace bumpsim
