#include "table_specs.h"

#include "model/numeric/polar.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bumpsim::testing {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double float_limit = 1e15;  // float mode's reciprocals: finite, never hit by real angles

// The smallest |g(t)| over [u, v] for g = sin or cos of 2 pi t, or 0 if g has a zero inside:
// |sin| and |cos| are concave between their zeros, so the minimum is at an end.
double min_abs_trig(double u, double v, bool cosine) {
    const double shift = cosine ? 0.25 : 0.0;  // zeros at shift + k / 2
    if (std::floor((v - shift) * 2.0) != std::floor((u - shift) * 2.0) ||
        std::fmod((u - shift) * 2.0, 1.0) == 0.0)
        return 0.0;
    auto g = [&](double t) { return std::fabs(cosine ? std::cos(two_pi * t) : std::sin(two_pi * t)); };
    return std::min(g(u), g(v));
}

double max_abs(double u, double v) { return std::max(std::fabs(u), std::fabs(v)); }
double min_abs(double u, double v) { return (u <= 0.0 && v >= 0.0) ? 0.0 : std::min(std::fabs(u), std::fabs(v)); }

}  // namespace

double reciprocal_saturation(int entry_bits) { return std::ldexp(1.0, (entry_bits + 1) / 2 - 1); }

std::vector<table_id> all_table_ids() {
    std::vector<table_id> ids;
    for (int i = 0; i < table_count; ++i) ids.push_back(static_cast<table_id>(i));
    return ids;
}

table_spec spec_of(table_id id, int entry_bits, const phong_params& ph) {
    const double rlim = reciprocal_saturation(entry_bits);
    auto clamp_to = [](double v, double lim) { return std::clamp(v, -lim, lim); };
    table_spec s{id, nullptr, nullptr, nullptr, 0.0, 1.0, false, false, 0.0};
    switch (id) {
        case table_id::sin:
        case table_id::cos: {
            const bool c = id == table_id::cos;
            s.f = [c](double x) { return c ? std::cos(two_pi * x) : std::sin(two_pi * x); };
            s.max_slope = [](double, double) { return two_pi; };  // |d/dx sin(2 pi x)| <= 2 pi
            s.lo = -2.0, s.hi = 2.0, s.is_signed = true;
            break;
        }
        case table_id::asin:  // asin(x) / 2 pi; slope 1 / (2 pi sqrt(1 - x^2)), singular at +-1
            s.f = [](double x) { return std::asin(std::clamp(x, -1.0, 1.0)) / two_pi; };
            s.max_slope = [](double u, double v) {
                const double m = max_abs(u, v);
                return m >= 1.0 ? inf : 1.0 / (two_pi * std::sqrt(1.0 - m * m));
            };
            s.lo = -1.0, s.hi = 1.0, s.is_signed = true;
            break;
        case table_id::atan:  // atan(|x|) / 2 pi; slope 1 / (2 pi (1 + x^2)), largest at 0
            s.f = [](double x) { return std::atan(std::fabs(x)) / two_pi; };
            s.max_slope = [](double u, double v) {
                const double m = min_abs(u, v);
                return 1.0 / (two_pi * (1.0 + m * m));
            };
            s.lo = -512.0, s.hi = 512.0;
            break;
        case table_id::rsin:
        case table_id::rcos: {  // 1 / g(2 pi x) clamped; slope 2 pi / g^2 (at most), singular at g = 0
            const bool c = id == table_id::rcos;
            auto g = [c](double x) { return c ? std::cos(two_pi * x) : std::sin(two_pi * x); };
            s.f = [=](double x) { return clamp_to(1.0 / g(x), rlim); };
            s.exact = [=](double x) { return clamp_to(1.0 / g(x), float_limit); };
            // the clamp flattens the slope below |g| = 1 / rlim; a zero inside flips the sign
            s.max_slope = [=](double u, double v) {
                const double m = min_abs_trig(u, v, c);
                if (m == 0.0) return inf;
                const double e = std::max(m, 1.0 / rlim);
                return two_pi / (e * e);
            };
            s.lo = -2.0, s.hi = 2.0, s.is_signed = true, s.saturates = true, s.limit = rlim;
            break;
        }
        case table_id::tprop:  // 1 - acos(|y|) / (pi / 2); slope (2 / pi) / sqrt(1 - y^2)
            s.f = [](double y) { return 1.0 - std::acos(std::clamp(std::fabs(y), 0.0, 1.0)) / (pi / 2); };
            s.max_slope = [](double u, double v) {
                const double m = max_abs(u, v);
                return m >= 1.0 ? inf : (2.0 / pi) / std::sqrt(1.0 - m * m);
            };
            s.lo = 0.0, s.hi = 1.0;
            break;
        case table_id::recip:  // 1 / m of a normalised divisor, m in [1, 2]; slope 1 / m^2 <= 1
            s.f = [](double m) { return 1.0 / std::clamp(m, 1.0, 2.0); };
            s.max_slope = [](double u, double v) {
                const double m = std::clamp(std::min(u, v), 1.0, 2.0);
                return 1.0 / (m * m);
            };
            s.lo = 1.0, s.hi = 2.0;
            break;
        case table_id::atan_octant:  // atan(x) / 2 pi, x in [0, 1]; slope 1 / (2 pi (1 + x^2))
            s.f = [](double x) { return std::atan(std::clamp(x, 0.0, 1.0)) / two_pi; };
            s.max_slope = [](double u, double v) {
                const double m = std::clamp(std::min(u, v), 0.0, 1.0);
                return 1.0 / (two_pi * (1.0 + m * m));
            };
            s.lo = 0.0, s.hi = 1.0;
            break;
        case table_id::sec_octant:  // 1 / cos(2 pi x), x in [0, 1/8]; slope 2 pi sin / cos^2, largest at 1/8
            s.f = [](double x) { return 1.0 / std::cos(two_pi * std::clamp(x, 0.0, 0.125)); };
            s.max_slope = [](double u, double v) {
                const double m = two_pi * std::clamp(std::max(u, v), 0.0, 0.125);
                return two_pi * std::sin(m) / (std::cos(m) * std::cos(m));
            };
            s.lo = 0.0, s.hi = 0.125;
            break;
        case table_id::diffuse: {  // Ia ka + Ii kd max(0, x); slope Ii kd
            const double amb = ph.ambient_intensity * ph.ka, k = ph.light_intensity * ph.kd;
            s.f = [=](double x) { return amb + k * std::max(0.0, x); };
            s.max_slope = [=](double, double) { return k; };
            s.lo = -1.0, s.hi = 1.0;
            break;
        }
        case table_id::specular: {  // Ii ks max(0, x)^n; slope Ii ks n x^(n-1), largest at the top
            const double k = ph.light_intensity * ph.ks, n = ph.shininess;
            s.f = [=](double x) { return k * std::pow(std::max(0.0, x), n); };
            s.max_slope = [=](double u, double v) {
                const double m = std::max(0.0, std::max(u, v));
                return n >= 1.0 ? k * n * std::pow(m, n - 1.0) : inf;
            };
            s.lo = -1.0, s.hi = 1.0;
            break;
        }
        case table_id::count_: break;
    }
    if (!s.exact) s.exact = s.f;
    return s;
}

}  // namespace bumpsim::testing
