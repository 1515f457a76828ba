#include "model/numeric/fixed_point.h"

#include "model/errors.h"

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
    if (bits < 2 || bits > 62) throw model_bug("fixed_format: bits out of range");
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

void throw_nan_word(const fixed_format& f) {
    throw model_bug("a NaN entered the datapath (a " + f.describe() + " word)");
}

fixed_word exact_word(double x) {
    if (!std::isfinite(x)) throw model_bug("exact_word: a non-finite value carried as a word");
    if (x == 0.0) return {0, 0};
    int e = 0;
    const double fr = std::frexp(x, &e);                      // x = fr * 2^e, |fr| in [0.5, 1)
    int64_t m = static_cast<int64_t>(std::ldexp(fr, 53));     // exact: 53 significant bits
    const int zeros = __builtin_ctzll(static_cast<uint64_t>(m));
    return {m >> zeros, 53 - e - zeros};
}

fixed_word word_add_wide(fixed_word a, fixed_word b, const fixed_format& f) {
    const int point = a.frac > b.frac ? a.frac : b.frac;  // align the binary points
    return round_to(times_pow2(a.raw, point - a.frac) + times_pow2(b.raw, point - b.frac), point, f);
}

fixed_word word_mul_wide(fixed_word a, fixed_word b, const fixed_format& f) {
    return round_to(static_cast<__int128>(a.raw) * b.raw, a.frac + b.frac, f);
}

fixed_word word_div(fixed_word a, fixed_word b, const fixed_format& f) {
    if (b.raw == 0) {  // a hardware divider saturates
        if (a.raw == 0) return {0, f.frac};
        return {a.raw > 0 ? f.max_raw() : -f.max_raw(), f.frac};
    }
    // q = round(a / b * 2^f.frac) = round(N / D), N / D = a.raw * 2^k / b.raw
    const int k = b.frac - a.frac + f.frac;
    if (k >= 64 || k <= -64)
        throw model_bug("word_div: binary points too far apart (" + std::to_string(k) + " bits)");
    __int128 n = a.raw, d = b.raw;
    if (k >= 0) n = times_pow2(n, k); else d = times_pow2(d, -k);
    if (d < 0) { n = -n; d = -d; }
    // floor((2n + d) / 2d): round to nearest, ties toward +infinity
    const __int128 num = 2 * n + d, den = 2 * d;
    __int128 q = num / den;
    if (num % den != 0 && num < 0) --q;
    return round_to(q, f.frac, f);
}

namespace {

// floor(sqrt(x)) for an unsigned 128-bit x: a double estimate, corrected exactly.
unsigned __int128 isqrt(unsigned __int128 x) {
    unsigned __int128 r = static_cast<unsigned __int128>(std::sqrt(static_cast<double>(x)));
    while (r > 0 && r * r > x) --r;
    while ((r + 1) * (r + 1) <= x) ++r;
    return r;
}

}  // namespace

fixed_word word_sqrt(fixed_word a, const fixed_format& f) {
    if (a.raw <= 0) return {0, f.frac};
    // r = round(sqrt(a) * 2^f.frac) = floor((floor(sqrt(4 a 4^f.frac)) + 1) / 2)
    const int k = 2 * f.frac + 2 - a.frac;
    if (k >= 64 || k <= -64)
        throw model_bug("word_sqrt: binary points too far apart (" + std::to_string(k) + " bits)");
    const unsigned __int128 x = k >= 0 ? static_cast<unsigned __int128>(a.raw) << k
                                       : static_cast<unsigned __int128>(a.raw >> -k);
    const unsigned __int128 r = (isqrt(x) + 1) >> 1;
    return round_to(static_cast<__int128>(r), f.frac, f);
}

double quantize(double x, const fixed_format& f) { return value_of(to_word(x, f)); }

int64_t to_raw(double x, const fixed_format& f) {
    return static_cast<int64_t>(std::llround(std::ldexp(x, f.frac)));
}

uint64_t to_bits(int64_t raw, const fixed_format& f) {
    const uint64_t mask = f.bits >= 64 ? ~0ull : ((1ull << f.bits) - 1);
    return static_cast<uint64_t>(raw) & mask;
}

}  // namespace bumpsim
