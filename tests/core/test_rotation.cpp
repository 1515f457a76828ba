// Rotation algorithms: identities, the worked cases of docs/errata.md, agreement of the exact ones
// with the reference, the tangent frame.
#include "model/rotation.h"
#include "model/rotation_angular.h"
#include "rotation_support.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace bumpsim;
using namespace bumpsim::testing;

namespace {

const std::vector<std::string> exact_algorithms{"exact-angular", "cartesian", "reference"};

// Every algorithm, in float mode and with 8-, 10-, 12- and 14-bit tables.
std::vector<numeric_config> all_configs() {
    return {float_config(), table_config(8), table_config(10), table_config(12), table_config(14)};
}

// Largest theta' of rotating N into its own frame, per configuration (the first entry is float
// mode, then 8, 10, 12, 14 bits), over the normals of the test below.
//  - float mode: the brief's 1e-9 rad (measured: paper 5.1e-12, the others 2e-16).
//  - paper, tables: asin's linear address is coarsest where asin is steep: for theta_N near
//    90 deg, sin theta_N rounds to a grid value up to half a cell h = 1 / (2^w - 1) away, and
//    asin(1) - asin(1 - h) ~ sqrt(2 h). Bound sqrt(4 / 2^w) = 2^(1 - w/2) rad; measured 0.086,
//    0.046, 0.024, 0.0136 rad at 8, 10, 12, 14 bits (0.69 to 0.87 of the bound).
//  - exact-angular, tables: measured 0.0118, 0.0029, 0.00074, 0.00024 rad (~3 x 2^-w); bounds
//    1.25 x measured.
//  - cartesian, tables: 16-bit vector components, whatever the index width: measured 9.1e-5 rad.
double self_rotation_bound(const std::string& algorithm, const numeric_config& c) {
    if (algorithm == "reference") return 1e-12;
    if (c.float_mode) return 1e-9;
    if (algorithm == "paper") return std::ldexp(1.0, 1) / std::sqrt(std::ldexp(1.0, c.index_bits));
    if (algorithm == "cartesian") return 1.2e-4;
    switch (c.index_bits) {  // exact-angular
        case 8: return 0.015;
        case 10: return 0.0037;
        case 12: return 0.00093;
        default: return 0.0003;  // 14
    }
}

}  // namespace

TEST_CASE("rotating N into its own frame gives theta' = 0", "[rotation]") {
    std::vector<polar> normals;
    sample_generator g(21);
    for (int i = 0; i < 20000; ++i) normals.push_back(g.sphere_point());
    for (double t : {0.0, 1e-9, pi / 4, pi / 2, 3 * pi / 4, pi - 1e-9, pi})
        for (double p : {0.0, pi / 2, pi, phi_just_below_two_pi()}) normals.push_back({p, t});
    const auto configs = all_configs();
    for (std::size_t ci = 0; ci < configs.size(); ++ci)
        for (const std::string& name : rotation_algorithm_names()) {
            auto r = make_rotation(name, configs[ci]);
            double worst = 0.0;
            polar worst_n;
            for (const polar& n : normals) {
                const double theta = r->rotate(n, n).theta;
                if (!(theta <= worst)) worst = theta, worst_n = n;
            }
            const double bound = self_rotation_bound(name, configs[ci]);
            CAPTURE(name, configs[ci].describe(), worst, bound, worst_n.phi, worst_n.theta);
            if (verbose()) std::printf("self rotation %-14s %-40s max theta' %.3g rad\n", name.c_str(),
                                       configs[ci].describe().c_str(), worst);
            CHECK(worst <= bound);
        }
}

TEST_CASE("N = (0, 0) is the identity for the exact algorithms (float mode)", "[rotation]") {
    sample_generator g(22);
    std::vector<polar> points;
    for (int i = 0; i < 20000; ++i) points.push_back(g.sphere_point());
    for (double t : {0.0, pi / 4, pi / 2, 3 * pi / 4, pi})
        for (double p : {0.0, pi / 2, pi, phi_just_below_two_pi()}) points.push_back({p, t});
    for (const std::string& name : exact_algorithms) {
        auto r = make_rotation(name, float_config());
        double worst = 0.0;
        for (const polar& a : points) worst = std::max(worst, angle_error(r->rotate(a, {0.0, 0.0}), a));
        CAPTURE(name, worst);
        CHECK(worst < 1e-12);
    }
}

TEST_CASE("theta_N = 0, phi_N != 0 is a pure turn about z (exact algorithms, float mode)", "[rotation]") {
    sample_generator g(23);
    for (const std::string& name : exact_algorithms) {
        auto r = make_rotation(name, float_config());
        double worst_phi = 0.0, worst_theta = 0.0;
        for (int i = 0; i < 20000; ++i) {
            const polar a{g.uniform(0.0, two_pi), g.uniform(0.05, pi - 0.05)};  // phi' defined
            const polar n{g.uniform(1e-3, two_pi), 0.0};
            const polar out = r->rotate(a, n);
            worst_phi = std::max(worst_phi, phi_distance(out.phi, a.phi - n.phi));
            worst_theta = std::max(worst_theta, std::fabs(out.theta - a.theta));
        }
        CAPTURE(name, worst_phi, worst_theta);
        CHECK(worst_phi < 1e-12);
        CHECK(worst_theta < 1e-12);
    }
}

TEST_CASE("worked cases of docs/errata.md (E3, E4)", "[rotation]") {
    const double tol = radians(0.01);
    struct worked {
        polar a, n;
        polar paper, exact;
    };
    const worked cases[] = {
        {degrees_polar(45, 45), degrees_polar(0, 0), degrees_polar(45, 53.51), degrees_polar(45, 45)},
        {degrees_polar(30, 60), degrees_polar(0, 0), degrees_polar(30, 67.41), degrees_polar(30, 60)},
        {degrees_polar(60, 50), degrees_polar(10, 30), degrees_polar(90.85, 36.24), degrees_polar(79.85, 36.60)},
        // the mirror image of the last one (dphi -> -dphi): phi' mirrors, theta' stays
        {degrees_polar(320, 50), degrees_polar(10, 30), degrees_polar(360 - 90.85, 36.24),
         degrees_polar(360 - 79.85, 36.60)},
    };
    for (const worked& w : cases) {
        for (const std::string& name : rotation_algorithm_names()) {
            // N = +z is texram's singular frame (A' collapses onto N; tests/core/test_designs.cpp)
            if (name == "texram" && w.n.theta == 0.0) continue;
            auto r = make_rotation(name, float_config());
            const polar want = name == "paper" ? w.paper : w.exact;
            const polar got = r->rotate(w.a, w.n);
            CAPTURE(name, degrees(w.a.phi), degrees(w.a.theta), degrees(got.phi), degrees(got.theta));
            CHECK(phi_distance(got.phi, want.phi) < tol);
            CHECK(std::fabs(got.theta - want.theta) < tol);
        }
        // with 12-bit tables the paper's unit stays within 0.1 deg of its float result
        // (measured: at most 0.055 deg over these cases)
        auto paper12 = make_rotation("paper", table_config(12));
        const polar got = paper12->rotate(w.a, w.n);
        CAPTURE(degrees(got.phi), degrees(got.theta));
        if (verbose())
            std::printf("worked case, paper 12-bit: phi off by %.4f deg, theta by %.4f deg\n",
                        degrees(phi_distance(got.phi, w.paper.phi)), degrees(std::fabs(got.theta - w.paper.theta)));
        CHECK(phi_distance(got.phi, w.paper.phi) < radians(0.1));
        CHECK(std::fabs(got.theta - w.paper.theta) < radians(0.1));
    }
}

TEST_CASE("float mode: exact-angular and cartesian agree with reference to 1e-12 rad", "[rotation]") {
    const auto inputs = random_rotation_inputs(100000, 24);
    auto ref = make_rotation("reference", float_config());
    for (const std::string& name : {std::string("exact-angular"), std::string("cartesian")}) {
        auto r = make_rotation(name, float_config());
        std::vector<double> errors;
        for (const auto& in : inputs) errors.push_back(angle_error(r->rotate(in.a, in.n), ref->rotate(in.a, in.n)));
        const error_stats s = summarize(errors);
        report("float agreement " + name, s, 1.0, "rad");
        CAPTURE(name, s.max);
        CHECK(s.max < 1e-12);
    }
}

TEST_CASE("frame_of is orthonormal and right-handed", "[rotation]") {
    sample_generator g(25);
    failure_log log;
    for (int i = 0; i < 20000; ++i) {
        const polar n = g.sphere_point();
        const polar t = g.sphere_point();
        for (const polar* tangent : {static_cast<const polar*>(nullptr), &t}) {
            const reference_frame f = frame_of(n, tangent);
            auto unit = [](const glm::dvec3& v) { return std::fabs(glm::length(v) - 1.0) < 1e-12; };
            const bool orthogonal = std::fabs(glm::dot(f.t, f.b)) < 1e-12 && std::fabs(glm::dot(f.t, f.n)) < 1e-12 &&
                                    std::fabs(glm::dot(f.b, f.n)) < 1e-12;
            const bool right_handed = glm::distance(glm::cross(f.t, f.b), f.n) < 1e-12;
            log.check(unit(f.t) && unit(f.b) && unit(f.n) && orthogonal && right_handed &&
                          glm::distance(f.n, to_cartesian(n)) < 1e-15,
                      [&] { return format("N = (%.17g, %.17g), tangent %s", n.phi, n.theta, tangent ? "given" : "none"); });
        }
    }
    INFO(log.first);
    CHECK(log.count == 0);
    // default frame: T = e_theta, B = e_phi of N
    const polar n = degrees_polar(30, 40);
    const reference_frame f = frame_of(n, nullptr);
    CHECK(glm::distance(f.t, glm::dvec3(std::cos(n.theta) * std::cos(n.phi), std::cos(n.theta) * std::sin(n.phi),
                                        -std::sin(n.theta))) < 1e-15);
    CHECK(glm::distance(f.b, glm::dvec3(-std::sin(n.phi), std::cos(n.phi), 0.0)) < 1e-15);
}

TEST_CASE("a given tangent sets the frame of cartesian and reference", "[rotation]") {
    sample_generator g(26);
    for (const std::string& name : {std::string("cartesian"), std::string("reference")}) {
        auto r = make_rotation(name, float_config());
        failure_log log;
        int checked = 0;
        for (int i = 0; i < 5000; ++i) {
            const polar a = g.sphere_point();
            const polar n{g.uniform(0.0, two_pi), g.uniform(0.05, pi - 0.05)};
            const polar plain = r->rotate(a, n);
            if (std::sin(plain.theta) < 1e-3) continue;  // phi' undefined near N
            ++checked;
            auto describe = [&] { return format("A = (%.17g, %.17g), N = (%.17g, %.17g)", a.phi, a.theta, n.phi, n.theta); };
            // tangent = e_phi of N: phi' turns by -90 deg, theta' stays
            const polar e_phi{wrap_phi(n.phi + pi / 2), pi / 2};
            const polar turned = r->rotate(a, n, &e_phi);
            log.check(phi_distance(turned.phi, plain.phi - pi / 2) < 1e-9 && std::fabs(turned.theta - plain.theta) < 1e-12,
                      describe);
            // tangent = e_theta of N is the default frame
            const polar e_theta = to_polar(frame_of(n, nullptr).t);
            log.check(angle_error(r->rotate(a, n, &e_theta), plain) < 1e-12, describe);
            // a tangent tilted toward N is made orthogonal to it first: same frame
            const polar tilted = to_polar(glm::normalize(to_cartesian(e_phi) + 0.7 * to_cartesian(n)));
            log.check(angle_error(r->rotate(a, n, &tilted), turned) < 1e-9, describe);
            // a tangent along N gives no frame: the default one is kept
            log.check(angle_error(r->rotate(a, n, &n), plain) < 1e-12, describe);
        }
        CAPTURE(name, log.first);
        CHECK(log.count == 0);
        CHECK(checked > 4500);
    }
}

TEST_CASE("the angular algorithms ignore a tangent (E7: N's spherical frame)", "[rotation]") {
    sample_generator g(27);
    for (const std::string& name : {std::string("paper"), std::string("exact-angular")})
        for (const numeric_config& c : {float_config(), table_config(10)}) {
            auto r = make_rotation(name, c);
            failure_log log;
            for (int i = 0; i < 1000; ++i) {
                const polar a = g.sphere_point(), n = g.sphere_point(), t = g.sphere_point();
                const polar x = r->rotate(a, n), y = r->rotate(a, n, &t);
                log.check(x.phi == y.phi && x.theta == y.theta, [&] { return format("input %d", i); });
            }
            CAPTURE(name, c.describe(), log.first);
            CHECK(log.count == 0);
        }
}

// The angular units' output in radians from their words: the word form gives the doubles of the
// double form on the words' values, at every format's edges and on random words.
TEST_CASE("output_angles of words equals output_angles of their values", "[rotation]") {
    for (int bits : {16, 24, 32}) {
        const fixed_format angle = datapath_formats::for_width(bits).angle;
        CAPTURE(angle.describe());
        const int64_t turn = int64_t{1} << angle.frac;
        std::vector<int64_t> phis{0, 1, turn / 4, turn / 2 - 1, turn / 2, turn / 2 + 1, turn - 2, turn - 1};
        std::vector<int64_t> thetas{angle.min_raw(), -turn / 2, -1, 0, 1, turn / 4, turn / 2 - 1, turn / 2,
                                    turn / 2 + 1, turn - 1, angle.max_raw()};
        uint64_t state = 12345;
        for (int i = 0; i < 20000; ++i) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            phis.push_back(static_cast<int64_t>((state >> 20) % static_cast<uint64_t>(turn)));
            thetas.push_back(angle.min_raw() + static_cast<int64_t>((state >> 8) % static_cast<uint64_t>(angle.max_raw() - angle.min_raw() + 1)));
        }
        int wrong = 0;
        for (size_t i = 0; i < phis.size(); ++i) {
            const fixed_word phi{phis[i], angle.frac};
            for (size_t j : {i, (i * 13 + 5) % thetas.size()}) {
                const fixed_word theta{thetas[j], angle.frac};
                const polar got = output_angles(phi, theta);
                const polar want = output_angles(value_of(phi), value_of(theta));
                if (std::memcmp(&got.phi, &want.phi, sizeof(double)) != 0 ||
                    std::memcmp(&got.theta, &want.theta, sizeof(double)) != 0)
                    ++wrong;
            }
        }
        CHECK(wrong == 0);
    }
}
