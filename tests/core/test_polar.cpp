// Polar vectors: conversions, wrapping, angles between directions, the storage encoding.
#include "model/numeric/polar.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <utility>

using namespace bumpsim;
using testing::phi_distance;
using testing::phi_just_below_two_pi;

namespace {

bool in_range(const polar& p) { return p.phi >= 0.0 && p.phi < two_pi && p.theta >= 0.0 && p.theta <= pi; }

}  // namespace

TEST_CASE("wrap_phi maps into 0 <= phi < 2 pi", "[polar]") {
    CHECK(wrap_phi(0.0) == 0.0);
    CHECK(wrap_phi(two_pi) == 0.0);
    CHECK(wrap_phi(-two_pi) == 0.0);
    CHECK(wrap_phi(pi) == pi);
    CHECK(wrap_phi(-pi) == Approx(pi).margin(1e-15));
    CHECK(wrap_phi(5 * two_pi + 1.0) == Approx(1.0).margin(1e-13));
    // -tiny wraps to just below 2 pi, never to 2 pi itself
    for (double tiny : {1e-300, 1e-20, 1e-16, 1e-12}) {
        const double w = wrap_phi(-tiny);
        CAPTURE(tiny, w);
        CHECK(w >= 0.0);
        CHECK(w < two_pi);
    }
    CHECK(wrap_phi(phi_just_below_two_pi()) == phi_just_below_two_pi());
}

TEST_CASE("to_polar(to_cartesian(p)) round-trips, poles and phi wrap included", "[polar]") {
    testing::sample_generator g(1);
    std::vector<polar> points;
    for (int i = 0; i < 200000; ++i) points.push_back(g.sphere_point());
    for (double phi : {0.0, 1e-15, 1e-9, pi / 2, pi, 3 * pi / 2, two_pi - 1e-9, phi_just_below_two_pi()})
        for (double theta : {0.0, 1e-12, 1e-6, pi / 2, pi - 1e-6, pi - 1e-12, pi}) points.push_back({phi, theta});

    testing::failure_log log;
    for (const polar& p : points) {
        const glm::dvec3 c = to_cartesian(p);
        const polar q = to_polar(c);
        // phi is defined wherever x or y is not zero (sin(pi) is not 0 in doubles)
        const bool phi_ok = !(std::sin(p.theta) > 0.0) || phi_distance(q.phi, p.phi) < 1e-14;
        log.check(in_range(q) && std::fabs(glm::length(c) - 1.0) < 1e-15 && std::fabs(q.theta - p.theta) < 1e-14 &&
                      phi_ok && angle_between(to_cartesian(q), c) < 1e-14,
                  [&] { return testing::format("p = (%.17g, %.17g), q = (%.17g, %.17g)", p.phi, p.theta, q.phi, q.theta); });
    }
    INFO(log.first);
    CHECK(log.count == 0);
    // exactly on the +z pole phi is 0 by definition
    CHECK(to_polar(glm::dvec3(0, 0, 1)).phi == 0.0);
    CHECK(to_polar(glm::dvec3(0, 0, -2)).phi == 0.0);
    CHECK(to_polar(glm::dvec3(0, 0, -2)).theta == pi);
    CHECK(to_polar(glm::dvec3(0, 0, 0)).theta == 0.0);
    // phi just below 2 pi: a vector at y = -tiny, x > 0
    const polar below = to_polar(glm::dvec3(1.0, -1e-300, 0.0));
    CHECK(below.phi < two_pi);
    CHECK(below.phi >= 0.0);
}

TEST_CASE("to_polar of non-unit vectors gives the direction", "[polar]") {
    testing::sample_generator g(2);
    testing::failure_log log;
    for (int i = 0; i < 10000; ++i) {
        const glm::dvec3 v{g.uniform(-5, 5), g.uniform(-5, 5), g.uniform(-5, 5)};
        const polar p = to_polar(v);
        log.check(in_range(p) && glm::distance(to_cartesian(p), glm::normalize(v)) < 1e-14,
                  [&] { return testing::format("v = (%.17g, %.17g, %.17g)", v.x, v.y, v.z); });
    }
    INFO(log.first);
    CHECK(log.count == 0);
}

TEST_CASE("angle_between is accurate for tiny, right and straight angles", "[polar]") {
    const glm::dvec3 x{1, 0, 0}, y{0, 1, 0};
    CHECK(angle_between(x, x) == 0.0);
    CHECK(angle_between(x, y) == Approx(pi / 2).margin(1e-15));
    CHECK(angle_between(x, -x) == Approx(pi).margin(1e-15));
    // acos(dot) would give 0 here; atan2 resolves 1e-10 rad
    const polar a{0.3, 1.0}, b{0.3, 1.0 + 1e-10};
    CHECK(angle_between(a, b) == Approx(1e-10).epsilon(1e-5));
    CHECK(angle_between(polar{0.0, 0.0}, polar{2.0, 0.0}) == 0.0);  // phi irrelevant on the pole
}

TEST_CASE("polar_encoding round-trips within half a step", "[polar][encoding]") {
    const std::pair<int, int> widths[] = {{4, 4}, {8, 8}, {10, 9}, {12, 12}, {16, 15}, {20, 20}};
    for (auto [pb, tb] : widths) {
        const polar_encoding e{pb, tb};
        CAPTURE(pb, tb);
        CHECK(e.phi_step() == Approx(two_pi / std::ldexp(1.0, pb)));
        CHECK(e.theta_step() == Approx(pi / (std::ldexp(1.0, tb) - 1.0)));
        testing::sample_generator g(3);
        testing::failure_log log;
        for (int i = 0; i < 20000; ++i) {
            const polar p = g.sphere_point();
            const polar_encoding::code c = e.encode(p);
            const polar q = e.decode(c);
            log.check(c.phi < (1u << pb) && c.theta < (1u << tb) &&
                          phi_distance(q.phi, p.phi) <= e.phi_step() / 2 * (1 + 1e-9) &&
                          std::fabs(q.theta - p.theta) <= e.theta_step() / 2 * (1 + 1e-9),
                      [&] { return testing::format("p = (%.17g, %.17g) -> codes %u %u", p.phi, p.theta, c.phi, c.theta); });
        }
        INFO(log.first);
        CHECK(log.count == 0);
        // both poles are codes: theta 0 and pi decode exactly (to rounding)
        const uint32_t theta_top = (1u << tb) - 1;
        CHECK(e.encode({1.0, 0.0}).theta == 0u);
        CHECK(e.encode({1.0, pi}).theta == theta_top);
        CHECK(e.decode({0, 0}).theta == 0.0);
        CHECK(e.decode({0, theta_top}).theta == Approx(pi).epsilon(1e-15));
        // phi wraps: just below 2 pi, and half a step below, round to code 0
        CHECK(e.encode({phi_just_below_two_pi(), 1.0}).phi == 0u);
        CHECK(e.encode({two_pi - 0.49 * e.phi_step(), 1.0}).phi == 0u);
        CHECK(e.encode({two_pi - 0.51 * e.phi_step(), 1.0}).phi == (1u << pb) - 1);
        CHECK(e.encode({-e.phi_step(), 1.0}).phi == (1u << pb) - 1);  // negative phi wraps
        CHECK(e.encode({two_pi + e.phi_step(), 1.0}).phi == 1u);
    }
}

TEST_CASE("polar_encoding: encode(decode(c)) == c for every code", "[polar][encoding]") {
    const std::pair<int, int> widths[] = {{8, 8}, {10, 6}, {6, 10}};
    for (auto [pb, tb] : widths) {
        const polar_encoding e{pb, tb};
        testing::failure_log log;
        for (uint32_t p = 0; p < (1u << pb); ++p)
            for (uint32_t t = 0; t < (1u << tb); ++t) {
                const polar_encoding::code r = e.encode(e.decode({p, t}));
                log.check(r.phi == p && r.theta == t, [&] { return testing::format("codes %u %u", p, t); });
            }
        CAPTURE(pb, tb, log.first);
        CHECK(log.count == 0);
    }
}
