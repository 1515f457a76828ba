// The two angular rotation algorithms: the paper's (section 4.1) and an exact one in the same
// table-and-adder style (docs/errata.md, the last section). All angles are in turns. Each is
// one template over the datapath (model/datapath.h): float and bit-accurate mode run the same
// text.
#include "model/rotation_angular.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace bumpsim {

namespace {

constexpr double quarter = 0.25;  // the paper's "90" (degrees)

template <class V>
struct angular_inputs {
    V phi_a, theta_a, phi_n, theta_n;
};

// Inline, as every function below (and input_angles, model/datapath.h), so that the words' binary
// points stay constants where the formats are (a word passed to a function compiled apart
// carries its point at run time).
// The input words restated (angle_input_word, model/datapath.h): after the copies of the
// normal's words into both rotations of a pair, the compiler keeps the binary point and the
// range a constant only when told again.
template <class Dp, class V = typename Dp::value>
[[gnu::always_inline]] inline angular_inputs<V> inputs_of(const Dp& dp, const polar_words<V>& a, const polar_words<V>& n) {
    const fixed_format& f = dp.formats().angle;
    return {angle_input_word(a.phi, f), angle_input_word(a.theta, f), angle_input_word(n.phi, f),
            angle_input_word(n.theta, f)};
}

template <class Dp>
[[gnu::always_inline]] inline angular_inputs<typename Dp::value> read_inputs(const Dp& dp, const polar& a, const polar& n) {
    return inputs_of(dp, input_angles(dp, a), input_angles(dp, n));
}

}  // namespace

// Eqs. 6-22 as printed, except erratum E1 (X and Y without the /2). Domain gaps (E5), each
// resolved where it arises below: the hemisphere of theta_x, the quadrant of phi', negative Z,
// |y_k| > 1, and sin Z or cos Z = 0.
// Per call: 3 multiplies, 8 adds; table reads sin 2, cos 2, asin 1, 1/sin 1, 1/cos 1, atan 1,
// T_prop 1 (the paper's six ROMs: two sin & cos ROMs, for X and Y, one 1/sin & 1/cos ROM, asin,
// atan and T_prop).
paper_rotation::paper_rotation(const numeric_config& config, bool printed_e1_halves)
    : rotation_algorithm(config), printed_e1_halves_(printed_e1_halves) {
    path_counts_ = make_op_counts(3, 8,
                                  {{table_id::sin, 2}, {table_id::cos, 2}, {table_id::asin, 1},
                                   {table_id::rsin, 1}, {table_id::rcos, 1}, {table_id::atan, 1},
                                   {table_id::tprop, 1}});
}

polar paper_rotation::compute(const polar& a, const polar& n, const polar*, op_counts* each) {
    return with_datapath(tables_, each, [&](auto dp) {
        const auto in = read_inputs(dp, a, n);
        return printed_e1_halves_ ? run<true>(dp, in) : run<false>(dp, in);
    });
}

std::pair<polar, polar> paper_rotation::compute_pair(const polar& a, const polar& b, const polar& n) {
    // One datapath call per form of eq. 6, so that the compiler cannot merge the two forms'
    // code (which left X and Y with a binary point known only at run time).
    auto pair = [&](auto printed_e1_halves) {
        return with_datapath(tables_, nullptr, [&](auto dp) {
            const auto nw = input_angles(dp, n);
            const auto in_a = inputs_of(dp, input_angles(dp, a), nw), in_b = inputs_of(dp, input_angles(dp, b), nw);
            const polar ra = run<printed_e1_halves>(dp, in_a);
            return std::pair<polar, polar>{ra, run<printed_e1_halves>(dp, in_b)};
        });
    };
    return printed_e1_halves_ ? pair(std::true_type{}) : pair(std::false_type{});
}

template <bool PrintedE1Halves, class Dp, class In>
inline polar paper_rotation::run(Dp& dp, const In& in) const {
    using value = typename Dp::value;
    const auto& f = dp.formats();

    const value dphi = dp.sub(in.phi_a, in.phi_n, f.angle);  // adder 1
    value x_angle = dp.add(in.theta_a, dphi, f.angle);       // adder 2 (eq. 6, E1)
    value y_angle = dp.sub(in.theta_a, dphi, f.angle);       // adder 3
    if constexpr (PrintedE1Halves) {  // eq. 6 as printed, for study: far off (docs/errata.md, E1)
        x_angle = half(x_angle);
        y_angle = half(y_angle);
    }
    const auto [sin_x, cos_x] = dp.read_pair(table_id::sin, table_id::cos, x_angle);
    const auto [sin_y, cos_y] = dp.read_pair(table_id::sin, table_id::cos, y_angle);
    // (sin X + sin Y) / 2 = sin theta_A cos dphi, the x of A_z (eq. 7's argument)
    const value ax = half(dp.add(sin_x, sin_y, f.value));  // adder 4
    // (cos Y - cos X) / 2 = sin theta_A sin dphi, the y of A_z and of A' (eq. 10's numerator)
    const value ay = half(dp.sub(cos_y, cos_x, f.value));  // adder 5

    // E5, hemisphere: asin gives the xz-plane point of A_z's circle x = const on the upper
    // half only. When A_z is below the xy plane (theta_A > 90 deg, the top bit of theta_A) the
    // point is on the lower half: theta_x = +-180 deg - asin(x).
    value theta_x = dp.read(table_id::asin, ax);
    if (value_of(in.theta_a) > quarter)
        theta_x = offset(negate_if(true, theta_x), is_negative(ax) ? -0.5 : 0.5);

    // Z = theta_x - theta_N (eq. 9), wrapped to [-180, 180) deg by the adder's overflow.
    const value z = wrap_signed_turns(dp.sub(theta_x, in.theta_n, f.angle));  // adder 6
    // 1/sin Z and 1/cos Z saturate in the ROM (E5: sin Z = 0, cos Z = 0).
    const auto [inv_sin_z, inv_cos_z] = dp.read_pair(table_id::rsin, table_id::rcos, z);  // one ROM

    // eq. 10: phi' = atan(y / sin Z), quadrant from the signs of y and sin Z (= sign of Z).
    const value tan_phi = dp.mul(ay, inv_sin_z, f.ratio);  // multiplier 1
    const value atan_mag = dp.read(table_id::atan, tan_phi);
    const value phi_out = quadrant_phi(atan_mag, is_negative(ay), is_negative(z));

    // eq. 31: y_k = y / cos Z; T_prop's address saturates |y_k| to [0, 1] (E5: |y_k| > 1).
    // The table takes |y_k|: the proportion is symmetric in y, the sign of y lives in phi'.
    const value y_k = dp.mul(ay, inv_cos_z, f.ratio);  // multiplier 2
    const value prop = dp.read(table_id::tprop, negate_if(is_negative(y_k), y_k));

    // eq. 20: theta' = Z + (90 - Z) theta_prop, with Z taken as the unsigned angle from +z of
    // the xz-plane point (E5: negative Z means the point lies at x < 0, |Z| from +z).
    const value z_mag = negate_if(is_negative(z), z);
    const value to_equator = dp.sub(dp.constant(quarter, f.angle), z_mag, f.angle);  // adder 7
    const value lift = dp.mul(to_equator, prop, f.angle);                              // multiplier 3
    const value theta_out = dp.add(z_mag, lift, f.angle);                              // adder 8
    return output_angles(phi_out, theta_out);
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

template <class V>
struct reduced_angle {
    V angle;  // atan2(|num|, |den|) in turns, [0, 1/4]
    V psi;    // the octant-reduced angle atan(min / max), [0, 1/8]
    V big;    // max(|num|, |den|)
};

// One comparator, one reciprocal read, one multiply, one atan read and one subtractor (both
// octants are computed, the comparator selects): the same count for every input. The divisor
// is normalised first (leading-one detector and shifters: wiring), so the reciprocal ROM only
// holds 1/m for m in [1, 2] at full entry precision.
template <class Dp, class V = typename Dp::value>
[[gnu::always_inline]] inline reduced_angle<V> octant_atan2(Dp& dp, V num, V den) {
    const auto& f = dp.formats();
    const V a = magnitude(num), b = magnitude(den);              // sign-magnitude: wiring
    const bool steep = value_of(dp.sub(a, b, f.value)) > 0.0;  // comparator
    const V big = steep ? a : b, small = steep ? b : a;
    V ratio = dp.constant(0.0, f.ratio);
    if (value_of(big) > 0.0) {
        const auto normal = normalise(big, small);
        ratio = dp.mul(normal.shifted, dp.read(table_id::recip, normal.m), f.ratio);
    } else {  // both zero: angle 0, same cost
        (void)dp.mul(ratio, dp.read(table_id::recip, dp.constant(1.0, f.value)), f.ratio);
    }
    const V psi = dp.read(table_id::atan_octant, ratio);
    const V complement = dp.sub(dp.constant(quarter, f.angle), psi, f.angle);
    return {steep ? complement : psi, psi, big};
}

// The mirror of an angle about a quarter turn's double: half a turn minus it (wiring).
template <class V>
V from_half_turn(V angle) {
    return offset(negate_if(true, angle), 0.5);
}


// x' = T.A, y' = B.A, z' = N.A by product-to-sum (the formulas above): 2 multiplies, 12 adds,
// sin 4 and cos 6 reads. Shared by exact-angular and angular-xyz.
template <class V>
struct reference_components {
    V x, y, z;
};

template <class Dp, class V = typename Dp::value>
[[gnu::always_inline]] inline reference_components<V> components_in_frame(Dp& dp, const angular_inputs<V>& in) {
    const auto& f = dp.formats();
    const V dphi = dp.sub(in.phi_a, in.phi_n, f.angle);
    const V x_angle = dp.add(in.theta_a, dphi, f.angle);
    const V y_angle = dp.sub(in.theta_a, dphi, f.angle);
    const V sum_p = dp.add(in.theta_n, in.theta_a, f.angle);   // thN + thA
    const V diff_m = dp.sub(in.theta_n, in.theta_a, f.angle);  // thN - thA
    const auto [sin_x, cos_x] = dp.read_pair(table_id::sin, table_id::cos, x_angle);
    const auto [sin_y, cos_y] = dp.read_pair(table_id::sin, table_id::cos, y_angle);
    const auto [sin_p, cos_p] = dp.read_pair(table_id::sin, table_id::cos, sum_p);   // cos(thA + thN)
    const auto [sin_m, cos_m] = dp.read_pair(table_id::sin, table_id::cos, diff_m);  // cos(thA - thN)
    // sin thA cos dphi and sin thA sin dphi, as in the paper's unit
    const V sa_cd = half(dp.add(sin_x, sin_y, f.value));
    const V y_ref = half(dp.sub(cos_y, cos_x, f.value));
    // cos thA sin thN = 1/2 [sin(thN + thA) + sin(thN - thA)]
    const V ca_sn = half(dp.add(sin_p, sin_m, f.value));
    const V cos_n = dp.read(table_id::cos, in.theta_n);
    const V x_ref = dp.sub(dp.mul(sa_cd, cos_n, f.value), ca_sn, f.value);

    const V cos_d = dp.read(table_id::cos, dphi);
    const V even = dp.add(cos_m, cos_p, f.value);
    const V odd = dp.sub(cos_m, cos_p, f.value);
    const V z_ref = half(dp.add(even, dp.mul(odd, cos_d, f.value), f.value));
    return {x_ref, y_ref, z_ref};
}

}  // namespace

// Per call: 5 multiplies, 16 adds; table reads sin 4, cos 6, recip 2, atan_octant 2,
// sec_octant 1 (counted in the code below; checked by tests/core/test_counts.cpp).
exact_angular_rotation::exact_angular_rotation(const numeric_config& config) : rotation_algorithm(config) {
    path_counts_ = make_op_counts(5, 16,
                                  {{table_id::sin, 4}, {table_id::cos, 6}, {table_id::recip, 2},
                                   {table_id::atan_octant, 2}, {table_id::sec_octant, 1}});
}

polar exact_angular_rotation::compute(const polar& a, const polar& n, const polar*, op_counts* each) {
    return with_datapath(tables_, each, [&](auto dp) { return run(dp, read_inputs(dp, a, n)); });
}

std::pair<polar, polar> exact_angular_rotation::compute_pair(const polar& a, const polar& b, const polar& n) {
    return with_datapath(tables_, nullptr, [&](auto dp) {
        const auto nw = input_angles(dp, n);
        const polar ra = run(dp, inputs_of(dp, input_angles(dp, a), nw));
        return std::pair<polar, polar>{ra, run(dp, inputs_of(dp, input_angles(dp, b), nw))};
    });
}

template <class Dp, class In>
inline polar exact_angular_rotation::run(Dp& dp, const In& in) const {
    using value = typename Dp::value;
    const auto [x_ref, y_ref, z_ref] = components_in_frame(dp, in);

    const auto azimuth = octant_atan2(dp, y_ref, x_ref);
    const value phi_out = wrap_unsigned_turns(negate_if(
        is_negative(y_ref), is_negative(x_ref) ? from_half_turn(azimuth.angle) : azimuth.angle));
    // rho = max(|x'|, |y'|) / cos(psi), psi in [0, 45 deg]: a ROM of 1/cos over [1, sqrt 2] only.
    const value rho = dp.mul(azimuth.big, dp.read(table_id::sec_octant, azimuth.psi), dp.formats().value);
    const auto polar_angle = octant_atan2(dp, rho, z_ref);
    const value theta_out = is_negative(z_ref) ? from_half_turn(polar_angle.angle) : polar_angle.angle;
    return output_angles(phi_out, theta_out);
}

// angular-xyz (docs/numeric_core.md): exact-angular's x', y', z' and no atan2: A' leaves the unit
// as its Cartesian components in N's frame, for Cartesian dot products in the IU. Per call:
// 2 multiplies, 12 adds; sin 4, cos 6 reads.
namespace {

// The quarter-wave sin & cos ROM of 2^N (+1) entries over [0, 90] deg, read through the quadrant
// (the top two address bits: a mirrored address and a conditional negation, wiring) holds the
// words of a full-turn table of 2^(N + 2) entries: the model reads that table, the cost model
// counts 2^N entries (model/cost/design_inventory.cpp). Capped at the 16-bit address limit.
numeric_config quarter_wave(numeric_config c) {
    c.index_bits = std::min(c.index_bits + 2, 16);
    return c;
}

}  // namespace

angular_xyz_rotation::angular_xyz_rotation(const numeric_config& config) : rotation_algorithm(quarter_wave(config)) {
    path_counts_ = make_op_counts(2, 12, {{table_id::sin, 4}, {table_id::cos, 6}});
}

polar angular_xyz_rotation::compute(const polar& a, const polar& n, const polar*, op_counts* each) {
    return with_datapath(tables_, each, [&](auto dp) {
        const auto c = components_in_frame(dp, read_inputs(dp, a, n));
        return to_polar({value_of(c.x), value_of(c.y), value_of(c.z)});  // conversion outside the unit
    });
}

}  // namespace bumpsim
