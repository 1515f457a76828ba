// The bounds of the stability test. Every number was measured (printed with
// BUMPSIM_TEST_VERBOSE=1 (10^6 random inputs at every width plus the edge cases, 16-bit
// entries, 32-bit datapath, default Phong parameters) and then given a margin of ~15 % (+1 for
// integer levels). The measured values are in the comments, in the bounds' units.
#include "stability_bounds.h"

#include "model/numeric/polar.h"

#include <algorithm>
#include <stdexcept>

namespace bumpsim::testing {

namespace {

constexpr int first_width = 6, last_width = 14;
constexpr int width_count = last_width - first_width + 1;
using bound_table = error_bound[width_count];  // index: index_bits - 6

const error_bound& at(const bound_table& t, const numeric_config& c) {
    if (c.index_bits < first_width || c.index_bits > last_width)
        throw std::out_of_range("stability bounds exist for 6- to 14-bit tables");
    return t[c.index_bits - first_width];
}

error_bound in_radians(const error_bound& degrees_bound) {
    return {radians(degrees_bound.mean), radians(degrees_bound.p99), radians(degrees_bound.max)};
}

// Float mode: the brief's 1e-12 rad for the exact algorithms (measured: exact-angular max
// 2.0e-15 rad, cartesian 1.0e-15) and 1e-12 for the illumination dot products (measured
// <= 1.2e-15). Exact arithmetic leaves no 8-bit level error (measured 0).
constexpr error_bound float_exact{1e-12, 1e-12, 1e-12};

// paper against reference, degrees. Its algorithmic error (E3, E4) dominates from 8 bits on and
// is the same as in float mode (measured float: mean 16.94, p99 49.07, max 59.85). At 6 and 7
// bits the atan ROM's minifloat address has only 2 exponent bits (index_map::minifloat), so
// tan phi' below 64 (6 bits) or 32 (7 bits) is read in steps of 4 or 2 and phi' is far off.
const error_bound paper_float_deg{17.5, 50.5, 62.0};
const bound_table paper_deg = {
    {37.5, 94.0, 112.0},  //  6: measured 35.85 91.89 107.5
    {29.5, 82.5, 94.5},   //  7: 27.89 80.24 90.85
    {17.5, 50.5, 62.0},   //  8: 16.96 49.08 60.26
    {17.5, 50.5, 62.0},   //  9: 16.95 49.07 59.95
    {17.5, 50.5, 62.0},   // 10: 16.95 49.06 59.87
    {17.5, 50.5, 62.0},   // 11: 16.94 49.07 59.87
    {17.5, 50.5, 62.0},   // 12: 16.94 49.06 59.80
    {17.5, 50.5, 62.0},   // 13: 16.94 49.07 59.84
    {17.5, 50.5, 62.0},   // 14: 16.94 49.07 59.84
};

// paper with tables against paper in float mode (random inputs only, see test_stability.cpp),
// degrees: the table and datapath error of the paper's unit alone. From 12 bits on it stops
// shrinking: 1/sin Z and 1/cos Z are s16.7 words (LSB 1/128, to hold the saturation at 128),
// and y_k = y / cos Z near 1 feeds T_prop where acos is steep (with 24-bit entries the 14-bit
// max falls from 4.4 to 1.1 deg).
const bound_table paper_tables_deg = {
    {29.5, 67.5, 78.0},  //  6: measured 25.55 58.66 67.67
    {21.5, 51.5, 54.0},  //  7: 18.51 44.53 46.69
    {0.56, 2.4, 9.4},    //  8: 0.4864 2.062 8.135
    {0.29, 1.16, 6.8},   //  9: 0.2476 1.003 5.863
    {0.155, 0.64, 5.6},  // 10: 0.133 0.5557 4.858
    {0.095, 0.45, 5.3},  // 11: 0.08151 0.3882 4.606
    {0.07, 0.39, 5.3},   // 12: 0.0607 0.3397 4.606
    {0.061, 0.375, 5.2}, // 13: 0.05308 0.3256 4.51
    {0.058, 0.37, 5.2},  // 14: 0.05046 0.3215 4.51
};

// exact-angular against reference, degrees: ~halves per index bit up to 12 bits, then theta'
// stops improving at ~0.033 deg mean: rho = max(|x'|, |y'|) / cos(psi) reads 1/cos from the
// rcos ROM, whose s16.7 entries (LSB 1/128) give rho a relative error up to 0.4 % (with 24-bit
// entries the 14-bit mean falls to 0.0066 deg).
const bound_table exact_angular_deg = {
    {1.85, 4.25, 7.1},     //  6: measured 1.592 3.693 6.194
    {0.92, 2.15, 3.55},    //  7: 0.7981 1.855 3.07
    {0.46, 1.07, 1.83},    //  8: 0.3998 0.9301 1.59
    {0.235, 0.545, 0.95},  //  9: 0.2023 0.4718 0.8213
    {0.122, 0.29, 0.52},   // 10: 0.1054 0.2502 0.4493
    {0.071, 0.177, 0.29},  // 11: 0.06095 0.1534 0.2502
    {0.049, 0.134, 0.2},   // 12: 0.04257 0.1159 0.1728
    {0.041, 0.119, 0.165}, // 13: 0.03568 0.103 0.1427
    {0.039, 0.115, 0.145}, // 14: 0.03332 0.09934 0.1245
};

// cartesian against reference, degrees: 16-bit vector components whatever the index width
// (it reads no table). Measured at every width: mean 0.001748, p99 0.003903, max 0.005744.
const error_bound cartesian_deg{0.002, 0.0045, 0.0066};

// Dot products N.L, N.H: the cosine tables' half-cell phase error, pi / 2^w rad, makes the
// error proportional to 2^-w. Bounds k * 2^-w with k measured (min..max over 6..14 bits):
//   paper mean 1.54..1.58, p99 3.32..3.48, max 4.23..4.76
//   kim   mean 1.90..1.96, p99 4.83..4.95, max 6.43..7.12
// cartesian reads no cosine table: 16-bit components, measured 2.817e-5 6.372e-5 9.014e-5.
constexpr error_bound paper_dot_k{1.8, 4.0, 5.5};
constexpr error_bound kim_dot_k{2.25, 5.7, 8.2};
constexpr error_bound cartesian_dot{3.3e-5, 7.4e-5, 1.04e-4};

// 8-bit output levels of the intensity.
const bound_table paper_levels = {
    {2.0, 12, 34},   //  6: measured 1.729 11 29
    {0.98, 6, 19},   //  7: 0.8525 5 16
    {0.5, 4, 10},    //  8: 0.4296 3 8
    {0.25, 2, 5},    //  9: 0.2138 1 4
    {0.125, 2, 3},   // 10: 0.1068 1 2
    {0.062, 2, 2},   // 11: 0.05313 1 1
    {0.031, 2, 2},   // 12: 0.02691 1 1
    {0.016, 2, 2},   // 13: 0.01333 1 1
    {0.0082, 1, 2},  // 14: 0.007091 0 1
};
const bound_table kim_levels = {
    {2.35, 14, 47},  //  6: measured 2.036 13 41
    {1.16, 7, 21},   //  7: 1.008 6 18
    {0.59, 4, 11},   //  8: 0.508 3 9
    {0.29, 3, 6},    //  9: 0.2524 2 5
    {0.146, 2, 4},   // 10: 0.1263 1 3
    {0.073, 2, 2},   // 11: 0.0631 1 1
    {0.037, 2, 2},   // 12: 0.03186 1 1
    {0.019, 2, 2},   // 13: 0.01596 1 1
    {0.0098, 1, 2},  // 14: 0.008441 0 1
};
const bound_table cartesian_levels = {
    {1.0, 9, 23},    //  6: measured 0.8622 8 20
    {0.5, 5, 12},    //  7: 0.4292 4 10
    {0.25, 3, 7},    //  8: 0.2145 2 6
    {0.125, 2, 4},   //  9: 0.107 1 3
    {0.062, 2, 3},   // 10: 0.05353 1 2
    {0.03, 2, 2},    // 11: 0.02606 1 1
    {0.0155, 2, 2},  // 12: 0.01335 1 1
    {0.008, 1, 2},   // 13: 0.006939 0 1
    {0.0048, 1, 2},  // 14: 0.004157 0 1
};

// blinn: cartesian's operands without the normalisation: measured at every width exactly
// cartesian's figures (mean 0.001748, p99 0.003903, max 0.005744 deg), so cartesian's bound.
// texram against reference, degrees: the edge cases with theta_N = 0 (and pi, once rounded) are
// its singular frame, where A' collapses onto +-N (docs/numeric_core.md): they set the max and
// most of the mean. Measured float: mean 0.01126, p99 3.2e-14, max 90; bit-accurate, at every
// width: mean 0.047, p99 0.006489, max 90.
const error_bound texram_float_deg{0.013, 1e-10, 104.0};
const error_bound texram_deg{0.055, 0.0075, 104.0};
// truga001: its reflection angle (the plane distance of the angles) is the error, in every mode:
// N.H up to 2 off where N' and H are near the lower pole (alpha^2 / 2 limited to 2, cos alpha = 1),
// measured at every width mean 0.4908..0.4922, p99 1.714..1.715, max 2.
const error_bound truga001_dot{0.57, 1.98, 2.01};
// truga001 8-bit levels: measured float 0.8751 23 76.
const error_bound truga001_float_levels{1.01, 24, 77};
const bound_table truga001_levels = {
    {2.9, 25, 83},   //  6: measured 2.506 24 82
    {1.91, 24, 82},  //  7: 1.657 23 81
    {1.45, 24, 78},  //  8: 1.257 23 77
    {1.22, 24, 77},  //  9: 1.056 23 76
    {1.11, 24, 77},  // 10: 0.9619 23 76
    {1.06, 24, 77},  // 11: 0.9179 23 76
    {1.04, 24, 77},  // 12: 0.8965 23 76
    {1.04, 24, 77},  // 13: 0.8855 23 76
    {1.04, 24, 77},  // 14: 0.8803 23 76
};
// imem: N.L and N.H are cos of the exact angular rotation's theta' (its address generation):
// its error k * 2^-w, k measured (6..12 bits) mean 1.418..1.421, p99 3.40..3.42, max 4.61..4.86.
constexpr error_bound imem_dot_k{1.65, 3.95, 5.6};
// imem 8-bit levels: the address's error at narrow tables, then the maps' 2^10 rows of theta.
const bound_table imem_levels = {
    {1.52, 8, 23},   //  6: measured 1.314 7 22
    {0.76, 5, 11},   //  7: 0.6594 4 10
    {0.39, 3, 6},    //  8: 0.3324 2 5
    {0.2, 2, 4},     //  9: 0.1713 1 3
    {0.11, 2, 3},    // 10: 0.09581 1 2
    {0.076, 2, 2},   // 11: 0.06547 1 1
    {0.065, 2, 2},   // 12: 0.05609 1 1
    {0.065, 2, 2},   // 13: 0.05381 1 1
    {0.065, 2, 2},   // 14: 0.05312 1 1
};

error_bound times(const error_bound& k, double s) { return {k.mean * s, k.p99 * s, k.max * s}; }

}  // namespace

error_bound rotation_bound(const std::string& algorithm, const numeric_config& c) {
    if (algorithm == "reference") return {0.0, 0.0, 0.0};  // against itself
    if (algorithm == "paper") return in_radians(c.float_mode ? paper_float_deg : at(paper_deg, c));
    if (algorithm == "texram") return in_radians(c.float_mode ? texram_float_deg : texram_deg);
    if (c.float_mode) return float_exact;
    if (algorithm == "blinn") return in_radians(cartesian_deg);
    if (algorithm == "exact-angular") return in_radians(at(exact_angular_deg, c));
    // exact-angular's x', y', z' read at 4x the angle resolution (quarter-wave ROMs), no atan2:
    // below exact-angular's bound at every width.
    if (algorithm == "angular-xyz") return in_radians(at(exact_angular_deg, c));
    if (algorithm == "cartesian") return in_radians(cartesian_deg);
    throw std::invalid_argument("no rotation bound for " + algorithm);
}

error_bound paper_table_bound(const numeric_config& c) { return in_radians(at(paper_tables_deg, c)); }

error_bound dot_bound(const std::string& algorithm, const numeric_config& c) {
    if (algorithm == "reference") return {0.0, 0.0, 0.0};
    if (algorithm == "truga001") return truga001_dot;  // its reflection angle's error, in any mode
    if (algorithm == "visa" || c.float_mode) return float_exact;  // visa: float mode always
    const double step = 1.0 / static_cast<double>(1 << c.index_bits);
    if (algorithm == "imem") return times(imem_dot_k, step);
    if (algorithm == "paper") return times(paper_dot_k, step);
    if (algorithm == "kim") return times(kim_dot_k, step);
    if (algorithm == "cartesian" || algorithm == "ernst" || algorithm == "cartesian-positive")
        return cartesian_dot;  // one dot product text
    throw std::invalid_argument("no dot-product bound for " + algorithm);
}

error_bound level_bound(const std::string& algorithm, const numeric_config& c) {
    if (algorithm == "truga001") return c.float_mode ? truga001_float_levels : at(truga001_levels, c);
    if (algorithm == "reference" || algorithm == "visa" || c.float_mode) return {0.0, 0.0, 0.0};
    if (algorithm == "imem") return at(imem_levels, c);
    if (algorithm == "paper") return at(paper_levels, c);
    if (algorithm == "kim") return at(kim_levels, c);
    // ernst: cartesian's dot products and specular table, its diffuse term computed instead of
    // read: within cartesian's bounds.
    // cartesian-positive: cartesian's dot products, its light tables twice as fine over [0, 1].
    if (algorithm == "cartesian" || algorithm == "ernst" || algorithm == "cartesian-positive")
        return at(cartesian_levels, c);
    throw std::invalid_argument("no level bound for " + algorithm);
}

// 0.01 for every algorithm but truga001 in bit-accurate mode: its N.L = cos(dtheta) - sin sin
// (1 - cos dphi) subtracts a product of up to 2 from a cosine read at its own address, so the
// cosine table's half-cell phase error (pi / 2^w) reaches the result twice over: measured
// max |N.L| - 1 = 0.098, 0.049, 0.024, 0.012, 0.006 at 6..10 bits (6.3 / 2^w).
double dot_range_margin(const std::string& algorithm, const numeric_config& c) {
    if (algorithm == "truga001" && !c.float_mode) return std::max(0.01, 7.0 / static_cast<double>(1 << c.index_bits));
    return 0.01;
}

}  // namespace bumpsim::testing
