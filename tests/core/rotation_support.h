// Helpers shared by the rotation tests.
#pragma once

#include "model/rotation.h"
#include "test_support.h"

#include <memory>
#include <string>
#include <vector>

namespace bumpsim::testing {

inline numeric_config float_config() {
    numeric_config c;
    c.float_mode = true;
    return c;
}

inline numeric_config table_config(int index_bits, int entry_bits = 16) {
    numeric_config c;
    c.index_bits = index_bits;
    c.entry_bits = entry_bits;
    return c;
}

inline polar degrees_polar(double phi_deg, double theta_deg) { return {radians(phi_deg), radians(theta_deg)}; }

inline bool in_range(const polar& p) {
    return p.phi >= 0.0 && p.phi < two_pi && p.theta >= 0.0 && p.theta <= pi;
}

}  // namespace bumpsim::testing
