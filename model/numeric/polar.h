// Polar (spherical) unit vectors as the paper uses them (Fig. 1): phi is the azimuth of the
// projection on the xy plane, measured from +x toward +y; theta is the angle from +z.
#pragma once

#include "model/numeric/fixed_point.h"

#include <glm/vec3.hpp>

#include <cstdint>

namespace bumpsim {

constexpr double pi = 3.14159265358979323846;
constexpr double two_pi = 2.0 * pi;

// Angles in the datapath are held in turns (1 turn = 2 pi): wrapping modulo 2 pi is then the
// free overflow of a two's-complement adder, as in the hardware.
constexpr double radians_to_turns(double r) { return r / two_pi; }
constexpr double turns_to_radians(double t) { return t * two_pi; }
constexpr double degrees(double r) { return r * 180.0 / pi; }
constexpr double radians(double d) { return d * pi / 180.0; }

// phi into [0, 2 pi). Inline for the common case of an angle already in range (what fmod
// returns then: the angle itself).
double wrap_phi_out_of_range(double phi);
inline double wrap_phi(double phi) { return phi >= 0.0 && phi < two_pi ? phi : wrap_phi_out_of_range(phi); }

struct polar {
    double phi = 0.0;    // radians, [0, 2 pi)
    double theta = 0.0;  // radians, [0, pi]
};

// Unit Cartesian vector of a polar one.
glm::dvec3 to_cartesian(const polar& p);
// Polar form of a (not necessarily unit) vector; the zero vector gives (0, 0).
// On the poles (x = y = 0) phi is undefined and set to 0.
polar to_polar(const glm::dvec3& v);

// Angle between two directions, radians, computed stably (atan2 of |a x b| and a.b).
double angle_between(const glm::dvec3& a, const glm::dvec3& b);
double angle_between(const polar& a, const polar& b);

// E7: a bump vector stored in the (T, B, N) frame (phi from T toward B, theta from N),
// expressed in N's spherical frame: phi' = twist + phi when w = +1, twist - phi when w = -1;
// theta kept. With twist = 0 and w = +1 it is the vector itself (the paper's rotation without
// correction). In hardware: one adder (subtractor) on the phi code.
inline polar tangent_to_spherical_frame(const polar& bump, double twist, double w) {
    return {wrap_phi(w < 0.0 ? twist - bump.phi : twist + bump.phi), bump.theta};
}

// Storage encoding of a polar vector in a memory word: phi in `phi_bits` bits wrapping modulo
// 2 pi (code k means k * 2 pi / 2^phi_bits), theta in `theta_bits` bits over [0, pi] with both
// poles representable (code k means k * pi / (2^theta_bits - 1)). Round to nearest.
struct polar_encoding {
    int phi_bits = 8;
    int theta_bits = 8;

    struct code {
        uint32_t phi = 0;
        uint32_t theta = 0;
    };
    code encode(const polar& p) const;
    polar decode(const code& c) const { return {c.phi * phi_step(), c.theta * theta_step()}; }
    double phi_step() const { return two_pi / pow2(phi_bits); }            // radians per phi LSB
    double theta_step() const { return pi / (pow2(theta_bits) - 1.0); }  // radians per theta LSB
};

}  // namespace bumpsim
