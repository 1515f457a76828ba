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
    int64_t max_raw() const { return (int64_t{1} << (is_signed ? bits - 1 : bits)) - 1; }
    int64_t min_raw() const { return is_signed ? -(int64_t{1} << (bits - 1)) : 0; }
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

// A double entering the datapath (an input register): rounded and saturated into f, exactly
// (no intermediate rounding). Throws model_bug for NaN: a NaN reaching the datapath is a bug.
fixed_word to_word(double x, const fixed_format& f);

// The exact word arithmetic of the bit-accurate datapath (results rounded into f).
inline fixed_word word_add(fixed_word a, fixed_word b, const fixed_format& f) {
    const int point = a.frac > b.frac ? a.frac : b.frac;  // align the binary points
    return round_to(times_pow2(a.raw, point - a.frac) + times_pow2(b.raw, point - b.frac),
                    point, f);
}
inline fixed_word word_sub(fixed_word a, fixed_word b, const fixed_format& f) {
    return word_add(a, {-b.raw, b.frac}, f);
}
inline fixed_word word_mul(fixed_word a, fixed_word b, const fixed_format& f) {
    return round_to(static_cast<__int128>(a.raw) * b.raw, a.frac + b.frac, f);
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
