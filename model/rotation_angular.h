// Angular rotation algorithms (see rotation.h for the interface).
#pragma once

#include "model/rotation.h"

#include <algorithm>

namespace bumpsim {

// atan2 from atan(|num / den|) and the signs; angles in turns, result in [0, 1). Wiring only:
// a constant subtraction from half a turn and a conditional negation (E5: eq. 10's atan alone
// loses the quadrant). For both number types (double, fixed_word).
template <class V>
V quadrant_phi(V atan_magnitude, bool num_negative, bool den_negative) {
    const V half_plane = den_negative ? offset(negate_if(true, atan_magnitude), 0.5) : atan_magnitude;
    return wrap_unsigned_turns(negate_if(num_negative, half_plane));
}

// The unit's output angles from its words in turns (phi wrapped into [0, 1) by the unit), in
// radians: phi in [0, 2 pi), theta clamped to [0, pi].
inline polar output_angles(double phi_turns, double theta_turns) {
    return {wrap_phi(turns_to_radians(wrap_unsigned_turns(phi_turns))),
            std::clamp(turns_to_radians(theta_turns), 0.0, pi)};
}
// The same doubles as output_angles(value_of(phi), value_of(theta)) for a phi word of raw in
// [0, 2^frac) (tests/core/test_rotation.cpp), in fewer operations: its value times 2 pi is below
// 2 pi (the gap, 2 pi 2^-frac, is far above the product's rounding), so the wrappings leave it
// as it is; theta is clamped on the word (the product is monotone, and half a turn times 2 pi
// is pi exactly). Requires theta.frac >= 1 (every angle format has 13 or more).
[[gnu::always_inline]] inline polar output_angles(fixed_word phi_turns, fixed_word theta_turns) {
    const int64_t half_turn = int64_t{1} << (theta_turns.frac - 1);
    const int64_t t = theta_turns.raw < 0 ? 0 : (theta_turns.raw > half_turn ? half_turn : theta_turns.raw);
    return {turns_to_radians(value_of(phi_turns)), turns_to_radians(value_of(fixed_word{t, theta_turns.frac}))};
}

class paper_rotation final : public rotation_algorithm {
public:
    paper_rotation(const numeric_config& config, bool printed_e1_halves = false);
    const char* name() const override { return "paper"; }

protected:
    polar compute(const polar& a, const polar& n, const polar* tangent, op_counts* each) override;
    std::pair<polar, polar> compute_pair(const polar& a, const polar& b, const polar& n) override;

private:
    // Eq. 6 as printed or with E1 as a template parameter, so that X's and Y's binary points
    // stay constants in the datapath of constant formats.
    // Inlined into its callers, so that the input words' binary points stay constants there.
    template <bool PrintedE1Halves, class Dp, class In>
    [[gnu::always_inline]] inline polar run(Dp& dp, const In& in) const;
    bool printed_e1_halves_;
};

class exact_angular_rotation final : public rotation_algorithm {
public:
    explicit exact_angular_rotation(const numeric_config& config);
    const char* name() const override { return "exact-angular"; }

protected:
    polar compute(const polar& a, const polar& n, const polar* tangent, op_counts* each) override;
    std::pair<polar, polar> compute_pair(const polar& a, const polar& b, const polar& n) override;

private:
    template <class Dp, class In>
    [[gnu::always_inline]] inline polar run(Dp& dp, const In& in) const;
};

// exact-angular's x', y', z' (2 multipliers), without its two atan2: the vector leaves the unit
// Cartesian, for Cartesian dot products (docs/numeric_core.md, "angular-xyz").
class angular_xyz_rotation final : public rotation_algorithm {
public:
    explicit angular_xyz_rotation(const numeric_config& config);
    const char* name() const override { return "angular-xyz"; }

protected:
    polar compute(const polar& a, const polar& n, const polar* tangent, op_counts* each) override;
};

}  // namespace bumpsim
