// Angular rotation algorithms (see rotation.h for the interface).
#pragma once

#include "model/rotation.h"

namespace bumpsim {

// atan2 from atan(|num / den|) and the signs; angles in turns, result in [0, 1). Wiring only:
// a constant subtraction from half a turn and a conditional negation (E5: eq. 10's atan alone
// loses the quadrant). For both number types (double, fixed_word).
template <class V>
V quadrant_phi(V atan_magnitude, bool num_negative, bool den_negative) {
    const V half_plane = den_negative ? offset(negate_if(true, atan_magnitude), 0.5) : atan_magnitude;
    return wrap_unsigned_turns(negate_if(num_negative, half_plane));
}

class paper_rotation final : public rotation_algorithm {
public:
    paper_rotation(const numeric_config& config, bool printed_e1_halves = false);
    const char* name() const override { return "paper"; }

protected:
    polar compute(const polar& a, const polar& n, const polar* tangent, op_counts* each) override;

private:
    // Eq. 6 as printed or with E1 as a template parameter, so that X's and Y's binary points
    // stay constants in the datapath of constant formats.
    template <bool PrintedE1Halves, class Dp>
    polar run(Dp& dp, const polar& a, const polar& n) const;
    bool printed_e1_halves_;
};

class exact_angular_rotation final : public rotation_algorithm {
public:
    explicit exact_angular_rotation(const numeric_config& config);
    const char* name() const override { return "exact-angular"; }

protected:
    polar compute(const polar& a, const polar& n, const polar* tangent, op_counts* each) override;

private:
    template <class Dp>
    polar run(Dp& dp, const polar& a, const polar& n) const;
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
