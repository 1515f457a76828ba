// Shared helpers of the numeric core tests: a deterministic input generator, the adversarial
// input sets, error statistics and small angle helpers.
#pragma once

#include "model/numeric/polar.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim::testing {

// splitmix64: a fixed, platform-independent sequence for a given seed (the standard library's
// distributions are not portable, so no <random> here).
class sample_generator {
public:
    explicit sample_generator(uint64_t seed) : state_(seed) {}
    uint64_t next_u64();
    double uniform01();                      // [0, 1), 53 random bits
    double uniform(double lo, double hi);    // [lo, hi)
    polar sphere_point();                    // uniform over the whole sphere
    polar upper_hemisphere_point();          // uniform over theta in [0, pi/2]

private:
    uint64_t state_;
};

// The largest double below 2 pi: "phi just below 2 pi".
double phi_just_below_two_pi();

// Circular distance of two azimuths, radians, in [0, pi].
double phi_distance(double a, double b);

// Angle between the directions of two polar vectors (radians).
double angle_error(const polar& a, const polar& b);

struct rotation_input {
    polar a, n;
};
std::vector<rotation_input> random_rotation_inputs(std::size_t count, uint64_t seed);
// Inputs that hit every domain edge of the angular algorithms (docs/errata.md, E5): theta = 0 and
// pi, phi at 0 and just below 2 pi, theta_N = 90 deg, Z = 0, cos Z = 0, y_k at +-1 (and just
// beyond), dphi = +-90 and +-180 deg, A = N and A = -N.
std::vector<rotation_input> adversarial_rotation_inputs();

// The paper's intermediate angles for an input (eqs. 6-10, 31, with E5's hemisphere of
// theta_x), in double, radians: to check that the edge cases hit what they are meant to.
struct paper_geometry {
    double dphi;     // phi_A - phi_N, as the adder computes it (not wrapped)
    double theta_x;  // eq. 7
    double z;        // eq. 9, wrapped to [-pi, pi)
    double y;        // sin theta_A sin dphi
    double y_k;      // eq. 31, y / cos Z (infinite when cos Z = 0)
};
paper_geometry paper_geometry_of(const rotation_input& in);

struct shade_input {
    polar l, h, n;
};
std::vector<shade_input> random_shade_inputs(std::size_t count, uint64_t seed);
// Edges of the illumination unit: poles, phi wrap, dphi = 0, +-90, +-180 deg, L = N, L = -N,
// grazing light (N.L = 0), H = N (N.H = 1).
std::vector<shade_input> adversarial_shade_inputs();

// Mean, 99th percentile and maximum of a set of errors.
struct error_stats {
    double mean = 0.0;
    double p99 = 0.0;
    double max = 0.0;
    std::size_t count = 0;
};
error_stats summarize(std::vector<double> errors);

// Failures of a check made in a hot loop: how many, and a description of the first (Catch's
// REQUIRE and CAPTURE cost a microsecond or more per call, too much for 10^5 iterations).
// Use: log.check(ok, [&] { return format("x = %g", x); }); then CHECK(log.count == 0) with
// INFO(log.first).
struct failure_log {
    int count = 0;
    std::string first;
    template <class Describe>
    void check(bool ok, Describe describe) {
        if (!ok && count++ == 0) first = describe();
    }
};
// printf into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Prints measured values when BUMPSIM_TEST_VERBOSE is set in the environment: how the bounds
// of these tests were measured (`BUMPSIM_TEST_VERBOSE=1 ./bumpsim_core_tests`).
bool verbose();
void report(const std::string& what, const error_stats& s, double scale, const char* unit);

}  // namespace bumpsim::testing
