// The two angular rotation algorithms: the paper's (section 4.1) and an exact one in the same
// table-and-adder style (NOTES.md, last bullet of the errata). All angles are in turns.
#include "model/rotation_angular.h"

#include <algorithm>
#include <cmath>

namespace bumpsim {

namespace {

constexpr double quarter = 0.25;  // the paper's "90" (degrees)

struct angular_inputs {
    double phi_a, theta_a, phi_n, theta_n;
};

angular_inputs read_inputs(const datapath& dp, const polar& a, const polar& n) {
    const fixed_format& f = dp.formats().angle;
    return {dp.input(radians_to_turns(wrap_phi(a.phi)), f),
            dp.input(radians_to_turns(std::clamp(a.theta, 0.0, pi)), f),
            dp.input(radians_to_turns(wrap_phi(n.phi)), f),
            dp.input(radians_to_turns(std::clamp(n.theta, 0.0, pi)), f)};
}

polar to_output(double phi_turns, double theta_turns) {
    return {wrap_phi(turns_to_radians(wrap_unsigned_turns(phi_turns))),
            std::clamp(turns_to_radians(theta_turns), 0.0, pi)};
}

}  // namespace

// atan2(num, den) from atan(|num / den|) and the two sign bits (E5: eq. 10's atan alone loses
// the quadrant). Wiring only: a constant subtraction from half a turn and a conditional negation.
double quadrant_phi(double atan_magnitude, bool num_negative, bool den_negative) {
    const double half_plane = den_negative ? 0.5 - atan_magnitude : atan_magnitude;
    return wrap_unsigned_turns(datapath::negate_if(num_negative, half_plane));
}

// Eqs. 6-22 as printed, except erratum E1 (X and Y without the /2). Domain gaps (E5), each
// resolved where it arises below: the hemisphere of theta_x, the quadrant of phi', negative Z,
// |y_k| > 1, and sin Z or cos Z = 0.
// Per call: 3 multiplies, 8 adds; table reads sin 2, cos 2, asin 1, 1/sin 1, 1/cos 1, atan 1,
// T_prop 1 (the paper's six ROMs: two sin & cos ROMs, for X and Y, one 1/sin & 1/cos ROM, asin,
// atan and T_prop).
polar paper_rotation::rotate(const polar& a, const polar& n, const polar*) {
    datapath dp(tables_, counts_);
    const auto& f = dp.formats();
    const angular_inputs in = read_inputs(dp, a, n);

    const double dphi = dp.sub(in.phi_a, in.phi_n, f.angle);  // adder 1
    double x_angle = dp.add(in.theta_a, dphi, f.angle);  // adder 2 (eq. 6, E1)
    double y_angle = dp.sub(in.theta_a, dphi, f.angle);  // adder 3
    if (printed_e1_halves_) {  // eq. 6 as printed, for study: far off (NOTES.md E1)
        x_angle = datapath::half(x_angle);
        y_angle = datapath::half(y_angle);
    }
    const double sin_x = dp.read(table_id::sin, x_angle);
    const double cos_x = dp.read(table_id::cos, x_angle);
    const double sin_y = dp.read(table_id::sin, y_angle);
    const double cos_y = dp.read(table_id::cos, y_angle);
    // (sin X + sin Y) / 2 = sin theta_A cos dphi, the x of A_z (eq. 7's argument)
    const double ax = datapath::half(dp.add(sin_x, sin_y, f.value));  // adder 4
    // (cos Y - cos X) / 2 = sin theta_A sin dphi, the y of A_z and of A' (eq. 10's numerator)
    const double ay = datapath::half(dp.sub(cos_y, cos_x, f.value));  // adder 5

    // E5, hemisphere: asin gives the xz-plane point of A_z's circle x = const on the upper
    // half only. When A_z is below the xy plane (theta_A > 90 deg, the top bit of theta_A) the
    // point is on the lower half: theta_x = +-180 deg - asin(x).
    double theta_x = dp.read(table_id::asin, ax);
    if (in.theta_a > quarter) theta_x = datapath::negate_if(true, theta_x) + (ax >= 0 ? 0.5 : -0.5);

    // Z = theta_x - theta_N (eq. 9), wrapped to [-180, 180) deg by the adder's overflow.
    const double z = wrap_signed_turns(dp.sub(theta_x, in.theta_n, f.angle));  // adder 6
    // 1/sin Z and 1/cos Z saturate in the ROM (E5: sin Z = 0, cos Z = 0).
    const double inv_sin_z = dp.read(table_id::rsin, z);
    const double inv_cos_z = dp.read(table_id::rcos, z);

    // eq. 10: phi' = atan(y / sin Z), quadrant from the signs of y and sin Z (= sign of Z).
    const double tan_phi = dp.mul(ay, inv_sin_z, f.ratio);  // multiplier 1
    const double atan_mag = dp.read(table_id::atan, tan_phi);
    const double phi_out = quadrant_phi(atan_mag, ay < 0.0, z < 0.0);

    // eq. 31: y_k = y / cos Z; T_prop's address saturates |y_k| to [0, 1] (E5: |y_k| > 1).
    // The table takes |y_k|: the proportion is symmetric in y, the sign of y lives in phi'.
    const double y_k = dp.mul(ay, inv_cos_z, f.ratio);  // multiplier 2
    const double prop = dp.read(table_id::tprop, datapath::negate_if(y_k < 0.0, y_k));

    // eq. 20: theta' = Z + (90 - Z) theta_prop, with Z taken as the unsigned angle from +z of
    // the xz-plane point (E5: negative Z means the point lies at x < 0, |Z| from +z).
    const double z_mag = datapath::negate_if(z < 0.0, z);
    const double to_equator = dp.sub(quarter, z_mag, f.angle);  // adder 7
    const double lift = dp.mul(to_equator, prop, f.angle);      // multiplier 3
    const double theta_out = dp.add(z_mag, lift, f.angle);      // adder 8
    return to_output(phi_out, theta_out);
}

// The exact rotation in angles. With x' = T.A, y' = B.A, z' = N.A:
//   x' = sin thA cos dphi cos thN - cos thA sin thN,   y' = sin thA sin dphi,
//   z' = cos theta' = 1/2 [cos(thA - thN) + cos(thA + thN)] + 1/2 cos dphi [cos(thA - thN) - cos(thA + thN)]
// The products of sines and cosines are sums of table reads (product-to-sum), as in the paper's
// unit. Both angles come from an octant-reduced atan2: phi' = atan2(y', x'), theta' = atan2(rho, z')
// with rho = sqrt(x'^2 + y'^2) = max(|x'|, |y'|) / cos(psi), psi the reduced angle of phi'. The ratio
// fed to the atan ROM is then always in [0, 1] and its divisor never small, so that neither angle
// loses accuracy near +-90 deg or near N (where acos of z' would be steep).
namespace {

struct reduced_angle {
    double angle;  // atan2(|num|, |den|) in turns, [0, 1/4]
    double psi;    // the octant-reduced angle atan(min / max), [0, 1/8]
    double big;    // max(|num|, |den|)
};

// One comparator, one reciprocal read, one multiply, one atan read and one subtractor (both
// octants are computed, the comparator selects): the same count for every input. The divisor
// is normalised first (leading-one detector and shifters: wiring), so the reciprocal ROM only
// holds 1/m for m in [1, 2] at full entry precision.
reduced_angle octant_atan2(datapath& dp, double num, double den) {
    const auto& f = dp.formats();
    const double a = std::fabs(num), b = std::fabs(den);  // sign-magnitude: wiring
    const bool steep = dp.sub(a, b, f.value) > 0.0;         // comparator
    const double big = steep ? a : b, small = steep ? b : a;
    double ratio = 0.0;
    if (big > 0.0) {
        int e = 0;
        const double m = 2.0 * std::frexp(big, &e);  // big = m * 2^(e-1), m in [1, 2)
        const double shifted = std::ldexp(small, 1 - e);
        ratio = dp.mul(shifted, dp.read(table_id::recip, m), f.ratio);
    } else {
        dp.mul(0.0, dp.read(table_id::recip, 1.0), f.ratio);  // both zero: angle 0, same cost
    }
    const double psi = dp.read(table_id::atan_octant, ratio);
    const double complement = dp.sub(quarter, psi, f.angle);
    return {steep ? complement : psi, psi, big};
}

}  // namespace

polar exact_angular_rotation::rotate(const polar& a, const polar& n, const polar*) {
    datapath dp(tables_, counts_);
    const auto& f = dp.formats();
    const angular_inputs in = read_inputs(dp, a, n);

    const double dphi = dp.sub(in.phi_a, in.phi_n, f.angle);
    const double x_angle = dp.add(in.theta_a, dphi, f.angle);
    const double y_angle = dp.sub(in.theta_a, dphi, f.angle);
    const double sum_p = dp.add(in.theta_n, in.theta_a, f.angle);   // thN + thA
    const double diff_m = dp.sub(in.theta_n, in.theta_a, f.angle);  // thN - thA
    // sin thA cos dphi and sin thA sin dphi, as in the paper's unit
    const double sa_cd = datapath::half(
        dp.add(dp.read(table_id::sin, x_angle), dp.read(table_id::sin, y_angle), f.value));
    const double y_ref = datapath::half(
        dp.sub(dp.read(table_id::cos, y_angle), dp.read(table_id::cos, x_angle), f.value));
    // cos thA sin thN = 1/2 [sin(thN + thA) + sin(thN - thA)]
    const double ca_sn = datapath::half(
        dp.add(dp.read(table_id::sin, sum_p), dp.read(table_id::sin, diff_m), f.value));
    const double cos_n = dp.read(table_id::cos, in.theta_n);
    const double x_ref = dp.sub(dp.mul(sa_cd, cos_n, f.value), ca_sn, f.value);

    const double cos_m = dp.read(table_id::cos, diff_m);  // cos(thA - thN)
    const double cos_p = dp.read(table_id::cos, sum_p);   // cos(thA + thN)
    const double cos_d = dp.read(table_id::cos, dphi);
    const double even = dp.add(cos_m, cos_p, f.value);
    const double odd = dp.sub(cos_m, cos_p, f.value);
    const double z_ref = datapath::half(dp.add(even, dp.mul(odd, cos_d, f.value), f.value));

    const reduced_angle azimuth = octant_atan2(dp, y_ref, x_ref);
    const double phi_out = wrap_unsigned_turns(datapath::negate_if(
        y_ref < 0.0, x_ref < 0.0 ? 0.5 - azimuth.angle : azimuth.angle));
    // rho = max(|x'|, |y'|) / cos(psi), psi in [0, 45 deg]: a ROM of 1/cos over [1, sqrt 2] only.
    const double rho = dp.mul(azimuth.big, dp.read(table_id::sec_octant, azimuth.psi), f.value);
    const reduced_angle polar_angle = octant_atan2(dp, rho, z_ref);
    const double theta_out = z_ref < 0.0 ? 0.5 - polar_angle.angle : polar_angle.angle;
    return to_output(phi_out, theta_out);
}

}  // namespace bumpsim
