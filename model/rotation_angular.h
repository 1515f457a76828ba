// Angular rotation algorithms (see rotation.h for the interface).
#pragma once

#include "model/rotation.h"

namespace bumpsim {

// atan2 from atan(|num / den|) and the signs; angles in turns, result in [0, 1).
double quadrant_phi(double atan_magnitude, bool num_negative, bool den_negative);

class paper_rotation final : public rotation_algorithm {
public:
    paper_rotation(const numeric_config& config, bool printed_e1_halves = false)
        : rotation_algorithm(config), printed_e1_halves_(printed_e1_halves) {}
    const char* name() const override { return "paper"; }
    polar rotate(const polar& a, const polar& n, const polar* tangent) override;

private:
    bool printed_e1_halves_;
};

class exact_angular_rotation final : public rotation_algorithm {
public:
    using rotation_algorithm::rotation_algorithm;
    const char* name() const override { return "exact-angular"; }
    polar rotate(const polar& a, const polar& n, const polar* tangent) override;
};

}  // namespace bumpsim
