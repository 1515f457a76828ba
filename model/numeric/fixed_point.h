// Fixed-point formats: how a hardware datapath holds a value.
//
// A value is stored as a two's-complement (or unsigned) integer of `bits` bits, scaled by
// 2^-frac. Quantisation rounds to nearest (ties toward +infinity, as an adder that adds half an
// LSB and truncates does) and saturates at the format's range. Values are carried in C++ as
// doubles that hold the exact fixed-point value; arithmetic on them is done in long double
// (64-bit mantissa on x86-64), so that sums and products of operands of up to 32 bits are exact
// before they are quantised: the model computes what the hardware would, bit for bit.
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
    std::string describe() const;  // e.g. "s16.14" = signed, 16 bits, 14 fraction bits

    // The narrowest-integer format of `bits` bits that holds values of magnitude < max_abs
    // (and the sign if `is_signed`), giving every remaining bit to the fraction.
    static fixed_format for_range(int bits, double max_abs, bool is_signed);
};

bool operator==(const fixed_format& a, const fixed_format& b);

// Round to nearest (ties up) and saturate into `f`.
double quantize(long double x, const fixed_format& f);

// The raw integer code of an already-representable value (for hex export).
int64_t to_raw(double x, const fixed_format& f);
// Two's-complement bit pattern of `raw` in f.bits bits (for hex export).
uint64_t to_bits(int64_t raw, const fixed_format& f);

}  // namespace bumpsim
