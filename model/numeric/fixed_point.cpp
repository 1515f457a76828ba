#include "model/numeric/fixed_point.h"

#include <cmath>
#include <stdexcept>

namespace bumpsim {

double fixed_format::lsb() const { return std::ldexp(1.0, -frac); }

double fixed_format::max_value() const {
    const int magnitude_bits = is_signed ? bits - 1 : bits;
    return std::ldexp(std::ldexp(1.0, magnitude_bits) - 1.0, -frac);
}

double fixed_format::min_value() const {
    return is_signed ? -std::ldexp(1.0, bits - 1 - frac) : 0.0;
}

std::string fixed_format::describe() const {
    return std::string(is_signed ? "s" : "u") + std::to_string(bits) + "." + std::to_string(frac);
}

fixed_format fixed_format::for_range(int bits, double max_abs, bool is_signed) {
    if (bits < 2 || bits > 62) throw std::invalid_argument("fixed_format: bits out of range");
    // integer bits k: the smallest k with max_abs < 2^k (k may be negative for small ranges)
    int k = -64;
    while (std::ldexp(1.0, k) <= max_abs) ++k;
    fixed_format f;
    f.bits = bits;
    f.is_signed = is_signed;
    f.frac = bits - (is_signed ? 1 : 0) - k;
    return f;
}

bool operator==(const fixed_format& a, const fixed_format& b) {
    return a.bits == b.bits && a.frac == b.frac && a.is_signed == b.is_signed;
}

namespace {

// Powers of two 2^k for k in [-128, 128]: multiplying by one is exact and much faster than
// ldexp on a long double (quantize is the model's innermost operation).
struct powers_of_two {
    long double p[257];
    powers_of_two() {
        for (int k = -128; k <= 128; ++k) p[k + 128] = std::ldexp(1.0L, k);
    }
    long double operator()(int k) const { return p[k + 128]; }
};
const powers_of_two pow2;

}  // namespace

double quantize(long double x, const fixed_format& f) {
    if (std::isnan(x)) return 0.0;  // callers never pass NaN; a NaN must not escape regardless
    const long double scaled = x * pow2(f.frac);
    const int magnitude_bits = f.is_signed ? f.bits - 1 : f.bits;
    const long double hi = pow2(magnitude_bits) - 1.0L;
    const long double lo = f.is_signed ? -pow2(magnitude_bits) : 0.0L;
    long double r = std::floor(scaled + 0.5L);
    if (r > hi) r = hi;
    if (r < lo) r = lo;
    return static_cast<double>(r * pow2(-f.frac));
}

int64_t to_raw(double x, const fixed_format& f) {
    return static_cast<int64_t>(std::llround(std::ldexp(x, f.frac)));
}

uint64_t to_bits(int64_t raw, const fixed_format& f) {
    const uint64_t mask = f.bits >= 64 ? ~0ull : ((1ull << f.bits) - 1);
    return static_cast<uint64_t>(raw) & mask;
}

}  // namespace bumpsim
