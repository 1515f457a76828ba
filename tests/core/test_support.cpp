#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace bumpsim::testing {

uint64_t sample_generator::next_u64() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

double sample_generator::uniform01() { return std::ldexp(static_cast<double>(next_u64() >> 11), -53); }

double sample_generator::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

polar sample_generator::sphere_point() {
    const double z = uniform(-1.0, 1.0);
    return {wrap_phi(uniform(0.0, two_pi)), std::acos(z)};
}

polar sample_generator::upper_hemisphere_point() {
    const double z = uniform01();
    return {wrap_phi(uniform(0.0, two_pi)), std::acos(z)};
}

double phi_just_below_two_pi() { return std::nextafter(two_pi, 0.0); }

double phi_distance(double a, double b) {
    const double d = std::fabs(wrap_phi(a - b));
    return std::min(d, two_pi - d);
}

double angle_error(const polar& a, const polar& b) { return angle_between(a, b); }

std::vector<rotation_input> random_rotation_inputs(std::size_t count, uint64_t seed) {
    sample_generator g(seed);
    std::vector<rotation_input> v(count);
    for (auto& in : v) {
        in.a = g.sphere_point();
        in.n = g.sphere_point();
    }
    return v;
}

namespace {

// The paper's xz-plane angle of A after the turn about z (eq. 7 with the hemisphere of E5).
double paper_theta_x(double theta_a, double dphi) {
    const double ax = std::sin(theta_a) * std::cos(dphi);
    const double s = std::asin(std::clamp(ax, -1.0, 1.0));
    if (theta_a <= pi / 2) return s;
    return ax >= 0.0 ? pi - s : -pi - s;
}

// Adds A = (phi_n + dphi, theta_a), N = (phi_n, theta_n) when theta_n is a valid polar angle.
void add_if_valid(std::vector<rotation_input>& v, double phi_n, double dphi, double theta_a,
                  double theta_n) {
    if (!(theta_n >= 0.0 && theta_n <= pi)) return;
    v.push_back({{wrap_phi(phi_n + dphi), theta_a}, {wrap_phi(phi_n), theta_n}});
}

}  // namespace

std::vector<rotation_input> adversarial_rotation_inputs() {
    std::vector<rotation_input> v;
    const double tiny = 1e-9;
    const double thetas[] = {0.0, tiny, pi / 4, pi / 2 - tiny, pi / 2, pi / 2 + tiny, pi - tiny, pi};
    const double phis[] = {0.0, tiny, pi / 2, pi, 3 * pi / 2, phi_just_below_two_pi()};
    // The grid: every pole, the equator, every axis azimuth and the wrap, for A and N (this
    // includes theta_N = 90 deg and dphi = 0, +-90, +-180 deg and phi at 0 / just below 2 pi).
    for (double ta : thetas)
        for (double tn : thetas)
            for (double pa : phis)
                for (double pn : phis) v.push_back({{pa, ta}, {pn, tn}});

    sample_generator g(0xad5e7);
    for (int i = 0; i < 400; ++i) {
        const double phi_n = g.uniform(0.0, two_pi);
        const double theta_a = g.uniform(0.0, pi);
        const double theta_n = g.uniform(0.0, pi);
        // dphi = 0, +-90, +-180 deg at random thetas; theta_N = 90 deg at a random A
        for (double dphi : {0.0, pi / 2, -pi / 2, pi, -pi})
            add_if_valid(v, phi_n, dphi, theta_a, theta_n);
        add_if_valid(v, phi_n, g.uniform(-pi, pi), theta_a, pi / 2);
        // A = N and A = -N
        v.push_back({{wrap_phi(phi_n), theta_n}, {wrap_phi(phi_n), theta_n}});
        v.push_back({{wrap_phi(phi_n + pi), pi - theta_n}, {wrap_phi(phi_n), theta_n}});

        // Z = 0, cos Z = 0 and y_k = +-1 (and 0.1 % beyond): theta_N = theta_x - Z.
        const double dphi = g.uniform(-pi, pi);
        const double tx = paper_theta_x(theta_a, dphi);
        const double ay = std::fabs(std::sin(theta_a) * std::sin(dphi));
        add_if_valid(v, phi_n, dphi, theta_a, tx);  // Z = 0
        for (double z : {pi / 2, -pi / 2}) add_if_valid(v, phi_n, dphi, theta_a, tx - z);
        for (double c : {ay, ay * (1.0 - 1e-3)}) {  // |cos Z| = |y|: y_k = +-1, then beyond
            const double z0 = std::acos(std::clamp(c, 0.0, 1.0));
            for (double z : {z0, -z0, pi - z0, z0 - pi}) add_if_valid(v, phi_n, dphi, theta_a, tx - z);
        }
    }
    return v;
}

paper_geometry paper_geometry_of(const rotation_input& in) {
    paper_geometry g;
    g.dphi = in.a.phi - in.n.phi;
    g.theta_x = paper_theta_x(in.a.theta, g.dphi);
    g.z = g.theta_x - in.n.theta;
    g.z -= two_pi * std::floor((g.z + pi) / two_pi);
    g.y = std::sin(in.a.theta) * std::sin(g.dphi);
    g.y_k = g.y / std::cos(g.z);
    return g;
}

std::vector<shade_input> random_shade_inputs(std::size_t count, uint64_t seed) {
    sample_generator g(seed);
    std::vector<shade_input> v(count);
    for (auto& in : v) {
        in.l = g.sphere_point();
        in.h = g.sphere_point();
        in.n = g.sphere_point();
    }
    return v;
}

std::vector<shade_input> adversarial_shade_inputs() {
    std::vector<shade_input> v;
    const double thetas[] = {0.0, pi / 4, pi / 2, 3 * pi / 4, pi};
    const double phis[] = {0.0, pi / 2, pi, phi_just_below_two_pi()};
    for (double tl : thetas)
        for (double tn : thetas)
            for (double pl : phis)
                for (double pn : phis) {
                    const polar l{pl, tl}, n{pn, tn};
                    v.push_back({l, n, n});  // H = N
                    v.push_back({l, l, n});
                }
    sample_generator g(0x5ade);
    for (int i = 0; i < 200; ++i) {
        const polar n = g.sphere_point();
        const polar anti{wrap_phi(n.phi + pi), pi - n.theta};
        v.push_back({n, n, n});        // L = H = N
        v.push_back({anti, anti, n});  // L = H = -N
        // grazing: in N's meridian plane, 90 deg from N (N.L = 0), where the plane allows it
        for (double t : {n.theta + pi / 2, n.theta - pi / 2})
            if (t >= 0.0 && t <= pi) v.push_back({{n.phi, t}, n, n});
        for (double dphi : {pi / 2, -pi / 2, pi, -pi}) {
            const polar l{wrap_phi(n.phi + dphi), g.uniform(0.0, pi)};
            v.push_back({l, l, n});
        }
    }
    return v;
}

error_stats summarize(std::vector<double> errors) {
    error_stats s;
    s.count = errors.size();
    if (errors.empty()) return s;
    double sum = 0.0;
    for (double e : errors) sum += e;
    s.mean = sum / static_cast<double>(errors.size());
    const std::size_t k = std::min(errors.size() - 1, errors.size() * 99 / 100);
    std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(k), errors.end());
    s.p99 = errors[k];
    s.max = *std::max_element(errors.begin() + static_cast<std::ptrdiff_t>(k), errors.end());
    return s;
}

std::string format(const char* fmt, ...) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return buf;
}

bool verbose() {
    static const bool on = std::getenv("BUMPSIM_TEST_VERBOSE") != nullptr;
    return on;
}

void report(const std::string& what, const error_stats& s, double scale, const char* unit) {
    if (!verbose()) return;
    std::printf("%-48s n=%-8zu mean %.4g  p99 %.4g  max %.4g %s\n", what.c_str(), s.count,
                s.mean * scale, s.p99 * scale, s.max * scale, unit);
}

}  // namespace bumpsim::testing
