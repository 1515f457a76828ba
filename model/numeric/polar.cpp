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

// k = round(x) for x = phi / 2 pi * 2^phi_bits in [0, 2^phi_bits] and for theta / pi * theta_max:
// x + 0.5 >= 0.5 is positive, so its floor is its truncation; k = 2^phi_bits (phi just below
// 2 pi) wraps to 0, the bits below 2^phi_bits.
polar_encoding::code polar_encoding::encode(const polar& p) const {
    const uint32_t phi_codes = uint32_t{1} << phi_bits;
    const double theta_max = pow2(theta_bits) - 1.0;
    code c;
    c.phi = static_cast<uint32_t>(wrap_phi(p.phi) / two_pi * pow2(phi_bits) + 0.5) & (phi_codes - 1);
    c.theta = static_cast<uint32_t>(std::clamp(p.theta, 0.0, pi) / pi * theta_max + 0.5);
    return c;
}

}  // namespace bumpsim
