// Fixed-point formats and words: how a hardware datapath holds a value.
//
// A value is stored as a two's-complement (or unsigned) integer of `bits` bits, scaled by
// 2^-frac. Quantisation rounds to nearest (ties toward +infinity, as an adder that adds half an
// LSB and truncates does) and saturates at the format's range.
//
// The bit-accurate datapath computes on raw integer words (fixed_word: an int64 code and its
// fraction bits): sums are formed exactly after aligning the binary points, products and
// quotients exactly in __int128, and only the result is rounded (add half an LSB, shift right)
// and saturated. Nothing depends on the width of long double.
#pragma once

#include <cstdint>
#include <string>

namespace bumpsim {

struct fixed_format {
    int bits = 32;          // total width, sign bit included
    int frac = 16;          // fraction bits (may exceed bits, or be negative)
    bool is_signed = true;

    double lsb() const;            // value of one LSB
    double max_value() const;      // largest representable value
    double min_value() const;      // smallest representable value (0 when unsigned)
    constexpr int64_t max_raw() const { return (int64_t{1} << (is_signed ? bits - 1 : bits)) - 1; }
    constexpr int64_t min_raw() const { return is_signed ? -(int64_t{1} << (bits - 1)) : 0; }
    std::string describe() const;  // e.g. "s16.14" = signed, 16 bits, 14 fraction bits

    // The narrowest-integer format of `bits` bits that holds values of magnitude < max_abs
    // (and the sign if `is_signed`), giving every remaining bit to the fraction.
    static fixed_format for_range(int bits, double max_abs, bool is_signed);
};

bool operator==(const fixed_format& a, const fixed_format& b);

// A datapath word: the value raw * 2^-frac. The format's width only matters where the word is
// produced (rounded and saturated into it); the word itself carries the binary point.
struct fixed_word {
    int64_t raw = 0;
    int frac = 0;
};

// 2^k as a double, for k in [-1022, 1023] (built from its bits: exact, and much faster than
// ldexp in the model's innermost operations).
inline double pow2(int k) {
    const uint64_t bits = static_cast<uint64_t>(1023 + k) << 52;
    double d;
    __builtin_memcpy(&d, &bits, sizeof d);
    return d;
}

// The value of a word: exact, since |raw| < 2^53 in every format the model uses (<= 32 bits).
inline double value_of(fixed_word w) { return static_cast<double>(w.raw) * pow2(-w.frac); }

// x * 2^k for 0 <= k < 127, exact when it fits: the left shift of a word, written as a
// product because shifting a negative value left is undefined behaviour in C++17.
inline __int128 times_pow2(__int128 x, int k) { return x * (static_cast<__int128>(1) << k); }

// x * 2^-from_frac (x exact, e.g. a sum or a product of words) rounded to nearest, ties up,
// and saturated into f. Requires from_frac - f.frac < 127.
inline fixed_word round_to(__int128 x, int from_frac, const fixed_format& f) {
    const int s = from_frac - f.frac;
    const int64_t hi = f.max_raw(), lo = f.min_raw();
    __int128 r;
    if (s > 0) {
        r = (x + (static_cast<__int128>(1) << (s - 1))) >> s;  // add half an LSB, truncate
    } else if (s == 0) {
        r = x;
    } else {
        const int k = -s;  // an exact left shift, saturated before it can overflow
        if (x == 0) return {0, f.frac};
        if (k >= 64) return {x > 0 ? hi : lo, f.frac};
        if (x > (static_cast<__int128>(hi) >> k)) return {hi, f.frac};
        if (x < -((-static_cast<__int128>(lo)) >> k)) return {lo, f.frac};
        r = times_pow2(x, k);
    }
    if (r > hi) r = hi;
    if (r < lo) r = lo;
    return {static_cast<int64_t>(r), f.frac};
}

// A double as a word, exactly: the value of an earlier word carried as a double (frac is the
// fewest fraction bits that hold it). Throws model_bug for NaN or infinity.
fixed_word exact_word(double x);

// floor(x), exactly as std::floor (the sign of a zero result included), inline: the model's
// innermost operations call it per value.
inline double floor_exact(double x) {
    if (!(x > -4503599627370496.0 && x < 4503599627370496.0)) return x;  // |x| >= 2^52: integral (or NaN)
    double t = static_cast<double>(static_cast<int64_t>(x));              // truncation, exact here
    if (t > x) t -= 1.0;
    return __builtin_copysign(t, x);  // floor keeps the sign of x (floor(-0) = -0)
}

// raw, which the caller knows to lie in [lo, hi] (a word rounded and saturated into a format, a
// ROM code of its entry format), said to the compiler: where the bounds are constants it drops
// the range tests and saturations of word_add and word_mul that cannot fire. Not a test.
[[gnu::always_inline]] inline int64_t known_within(int64_t raw, int64_t lo, int64_t hi) {
    if (raw < lo || raw > hi) __builtin_unreachable();
    return raw;
}
// A word of f: its code within f's range.
[[gnu::always_inline]] inline fixed_word known_word_of(fixed_word w, const fixed_format& f) {
    return {known_within(w.raw, f.min_raw(), f.max_raw()), f.frac};
}

[[noreturn]] void throw_nan_word(const fixed_format& f);

// A double entering the datapath (an input register): rounded and saturated into f, exactly
// (no intermediate rounding). Throws model_bug for NaN: a NaN reaching the datapath is a bug.
inline fixed_word to_word(double x, const fixed_format& f) {
    if (x != x) throw_nan_word(f);
    const int64_t hi = f.max_raw(), lo = f.min_raw();
    const double scaled = x * pow2(f.frac);  // exact unless it underflows (then |x| << LSB)
    if (scaled >= static_cast<double>(hi)) return {hi, f.frac};
    if (scaled <= static_cast<double>(lo)) return {lo, f.frac};
    // |scaled| < 2^62 here: the truncation, the floor and the fraction are exact in double
    int64_t whole = static_cast<int64_t>(scaled);
    if (static_cast<double>(whole) > scaled) --whole;
    int64_t r = whole + (scaled - static_cast<double>(whole) >= 0.5 ? 1 : 0);
    if (r > hi) r = hi;
    return {r, f.frac};
}

// to_word(x, f) for x in [0, 1] (the caller's range test, which also excludes NaN), in fewer
// operations where f holds 1 without saturating (every angle format: 3 integer bits): no NaN or
// saturation test, and the floor of a non-negative value is its truncation. The same word as
// to_word (tests/core/test_fixed_point.cpp, "inputs in [0, 1]"); other formats take to_word.
[[gnu::always_inline]] inline fixed_word to_word_in_unit(double x, const fixed_format& f) {
    if (f.frac < 0 || f.frac > 61 || f.max_raw() < (int64_t{1} << f.frac)) return to_word(x, f);
    const double scaled = x * pow2(f.frac);               // in [0, 2^frac]: below f's maximum
    const int64_t whole = static_cast<int64_t>(scaled);  // floor(scaled), scaled >= 0
    return {known_within(whole + (scaled - static_cast<double>(whole) >= 0.5 ? 1 : 0), 0, int64_t{1} << f.frac), f.frac};
}

// The general forms of word_add and word_mul (128-bit sums and products), out of line. Their
// result is a word of f (as round_to's): the inline callers restate it as a word of f
// (known_word_of), so that where f is a constant the compiler keeps the point a constant after
// the call too, and knows the code's range.
fixed_word word_add_wide(fixed_word a, fixed_word b, const fixed_format& f);
fixed_word word_mul_wide(fixed_word a, fixed_word b, const fixed_format& f);

// Whether |raw| < 2^k.
inline bool below_pow2(int64_t raw, int k) {
    return static_cast<uint64_t>(raw) + (uint64_t{1} << k) < (uint64_t{1} << (k + 1));
}

// round_to in 64 bits, bit for bit, for |x| < 2^62 and |s| < 62 (s = from_frac - f.frac): a
// rounding right shift (s > 0), or an exact left shift saturated before it can overflow
// (s < 0: e.g. ROM words of few fraction bits summed into a wider format).
[[gnu::always_inline]] inline fixed_word round_to_64(int64_t x, int s, const fixed_format& f) {
    const int64_t hi = f.max_raw(), lo = f.min_raw();
    if (s < 0) {
        const int k = -s;
        if (x > (hi >> k)) return {hi, f.frac};
        if (x < -((-lo) >> k)) return {lo, f.frac};
        return {x * (int64_t{1} << k), f.frac};
    }
    const int64_t r = s > 0 ? (x + (int64_t{1} << (s - 1))) >> s : x;  // add half an LSB, truncate
    return {r > hi ? hi : (r < lo ? lo : r), f.frac};
}

// The exact word arithmetic of the bit-accurate datapath (results rounded into f). Inline, the
// common case in 64-bit integers: words below 2^31 (every format of the model's datapaths has
// at most 32 bits), binary points at most 28 bits apart and a rounding shift of fewer than 62
// bits either way; the exact sum or product is then below 2^62 and the result is round_to's,
// bit for bit. Every other case takes the 128-bit form.
[[gnu::always_inline]] inline fixed_word word_add(fixed_word a, fixed_word b, const fixed_format& f) {
    const int point = a.frac > b.frac ? a.frac : b.frac;  // align the binary points
    const int sa = point - a.frac, sb = point - b.frac, s = point - f.frac;
    if (sa < 28 && sb < 28 && s > -62 && s < 62 && below_pow2(a.raw, 31) && below_pow2(b.raw, 31))
        return round_to_64(a.raw * (int64_t{1} << sa) + b.raw * (int64_t{1} << sb), s, f);
    return known_word_of(word_add_wide(a, b, f), f);
}
[[gnu::always_inline]] inline fixed_word word_sub(fixed_word a, fixed_word b, const fixed_format& f) {
    return word_add(a, {-b.raw, b.frac}, f);
}
[[gnu::always_inline]] inline fixed_word word_mul(fixed_word a, fixed_word b, const fixed_format& f) {
    const int s = a.frac + b.frac - f.frac;
    if (s > -62 && s < 62 && below_pow2(a.raw, 31) && below_pow2(b.raw, 31))
        return round_to_64(a.raw * b.raw, s, f);
    return known_word_of(word_mul_wide(a, b, f), f);
}
// A divider saturates on a zero divisor: +-max (0 for 0 / 0). The quotient is rounded once,
// from the exact ratio.
fixed_word word_div(fixed_word a, fixed_word b, const fixed_format& f);
// The square root of a word, rounded once to nearest (ties up) from the exact root; 0 for
// a <= 0.
fixed_word word_sqrt(fixed_word a, const fixed_format& f);

// Round to nearest (ties up) and saturate into `f`: value_of(to_word(x, f)). Throws model_bug
// for NaN.
double quantize(double x, const fixed_format& f);

// The raw integer code of an already-representable value (for hex export).
int64_t to_raw(double x, const fixed_format& f);
// Two's-complement bit pattern of `raw` in f.bits bits (for hex export).
uint64_t to_bits(int64_t raw, const fixed_format& f);

}  // namespace bumpsim
