// One ROM lookup table: an index map (how an input value becomes an address) and 2^bits entries
// in a stated fixed-point format. Read-only once built.
#pragma once

#include "model/numeric/fixed_point.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace bumpsim {

// How an input value becomes a table address. Every kind rounds to the nearest grid point.
struct index_map {
    enum class kind {
        periodic,   // angle in turns, wraps: address = round(x * 2^bits) mod 2^bits
        linear,     // [lo, hi] with 2^bits grid points including both ends; saturates
        minifloat,  // magnitude |x| >= 0 as a small float: exp_bits exponent bits (with
                    // subnormals below 2^emin), bits - exp_bits mantissa bits; saturates at
                    // the top. A leading-one detector and a shifter in hardware.
    };
    kind type = kind::linear;
    int bits = 10;
    double lo = 0.0, hi = 1.0;  // linear
    int exp_bits = 4;           // minifloat
    int emin = -8;              // minifloat: values below 2^emin are subnormal (linear)
    int range_log2 = 0;         // linear: log2(hi - lo) when that is an integer (see linear())
    int64_t lo_integer = 0;     // linear: lo, an integer (checked by lookup_table)
    // linear: |lo| <= 1 and range_log2 in [0, 21], decided once by linear(): the address of a
    // word below 2^40 with 1 to 39 fraction bits is then formed in 64 bits (address_of_kind)
    bool small_range = false;

    static index_map periodic(int bits);
    static index_map linear(int bits, double lo, double hi);
    // A minifloat index covering [0, max_value) with ~2^exp_bits octaves below max_value.
    static index_map minifloat(int bits, double max_value);

    uint32_t size() const { return 1u << bits; }
    // The address of a value (the specification: rounding in double, exact for every word).
    uint32_t address_of(double x) const;
    // The address of a datapath word, with integer operations as the hardware forms it: a bit
    // slice (periodic), a subtraction, a multiply by 2^bits - 1 and a shift (linear: its range
    // hi - lo must be a power of two), a leading-one detector and a shift (minifloat). Equal
    // to address_of(value_of(w)) for every word (tests/core/test_tables.cpp).
    uint32_t address_of(fixed_word w) const;
    // address_of(w) for a map of kind K (the caller knows the kind: one branch less per read).
    // BitsChecked: `bits` is known to lie in [1, 20] (lookup_table checks its map), so that the
    // range tests of the periodic address's shift fold away where w's point is a constant.
    template <kind K, bool BitsChecked = false>
    uint32_t address_of_kind(fixed_word w) const;
    double grid_value(uint32_t address) const;  // the input value an entry stands for
    std::string describe() const;
};

// x * 2^-s rounded to nearest, ties up (an adder of half an LSB and an arithmetic shift).
inline __int128 round_shift_nearest(__int128 x, int s) {
    if (s > 0 && s < 62 && x > -(__int128{1} << 61) && x < (__int128{1} << 61))  // the same in 64 bits
        return (static_cast<int64_t>(x) + (int64_t{1} << (s - 1))) >> s;
    if (s > 0) return (x + (static_cast<__int128>(1) << (s - 1))) >> s;
    return times_pow2(x, -s);
}

// round_shift_nearest in 64 bits for 0 <= x < 2^61 and s < 62 (s <= 0: an exact left shift
// whose result the caller knows to fit, as a minifloat's mantissa does).
inline int64_t round_shift_nearest_64(int64_t x, int s) {
    return s > 0 ? (x + (int64_t{1} << (s - 1))) >> s : x * (int64_t{1} << -s);
}

// Inline: every table read of the bit-accurate datapath forms an address.
template <index_map::kind K, bool BitsChecked>
[[gnu::always_inline]] inline uint32_t index_map::address_of_kind(fixed_word w) const {
    const int address_bits = BitsChecked ? static_cast<int>(known_within(bits, 1, 20)) : bits;
    const uint32_t n = 1u << address_bits;
    if constexpr (K == kind::periodic) {  // the bits below one turn, rounded at the address's LSB
        const int s = w.frac - address_bits;
        // (raw + 2^(s-1)) >> s, as ((raw >> (s-1)) + 1) >> 1: the same floor, and no overflow
        if (s > 0 && s < 64) return static_cast<uint32_t>(((w.raw >> (s - 1)) + 1) >> 1) & (n - 1);
        return static_cast<uint32_t>(static_cast<uint64_t>(round_shift_nearest(w.raw, s))) & (n - 1);
    } else if constexpr (K == kind::linear) {
        const int s = w.frac + range_log2;
        if (w.frac >= 1 && w.frac < 40 && small_range && below_pow2(w.raw, 40)) {
            // the same in 64 bits: s in [1, 60], |lo| <= 1 makes |offset| <= 2^41, and
            // n <= 2^20, so the sum stays below 2^62
            const int64_t offset = w.raw - lo_integer * (int64_t{1} << w.frac);
            const int64_t k = (offset * (n - 1) + (int64_t{1} << (s - 1))) >> s;
            return static_cast<uint32_t>(k < 0 ? 0 : (k > n - 1 ? n - 1 : k));
        }
        const __int128 offset = w.raw - times_pow2(static_cast<int64_t>(lo), w.frac);
        const __int128 k = round_shift_nearest(offset * (n - 1), w.frac + range_log2);
        return static_cast<uint32_t>(k < 0 ? 0 : (k > n - 1 ? n - 1 : k));
    } else {
        const int mant_bits = address_bits - exp_bits;
        const uint64_t m = static_cast<uint64_t>(w.raw < 0 ? -w.raw : w.raw);
        if (m == 0) return 0;
        const int lead = 63 - __builtin_clzll(m);  // leading-one detector
        const int exponent = lead - w.frac;         // |x| in [2^exponent, 2^(exponent+1))
        if (exponent >= emin + (1 << exp_bits) - 1) return n - 1;  // saturate
        if (lead <= 60) {  // the same in 64 bits: every value shifted below is under 2^61
            int64_t a;
            if (exponent < emin) {  // subnormal; a shift of 62 or more rounds m < 2^61 to 0
                const int s = w.frac + emin - mant_bits;
                a = s >= 62 ? 0 : round_shift_nearest_64(static_cast<int64_t>(m), s);
            } else {
                const int64_t mant = round_shift_nearest_64(static_cast<int64_t>(m - (uint64_t{1} << lead)), lead - mant_bits);
                a = (static_cast<int64_t>(exponent - emin + 1) << mant_bits) + mant;  // carry ok
            }
            return static_cast<uint32_t>(a > n - 1 ? n - 1 : a);
        }
        __int128 address;
        if (exponent < emin) {  // subnormal: |x| / 2^emin in mant_bits bits
            address = round_shift_nearest(m, w.frac + emin - mant_bits);
        } else {
            const int k = exponent - emin + 1;
            const __int128 mant = round_shift_nearest(m - (uint64_t{1} << lead), lead - mant_bits);
            address = (static_cast<__int128>(k) << mant_bits) + mant;  // carry ok
        }
        return static_cast<uint32_t>(address > n - 1 ? n - 1 : address);
    }
}

[[gnu::always_inline]] inline uint32_t index_map::address_of(fixed_word w) const {
    switch (type) {
        case kind::periodic: return address_of_kind<kind::periodic>(w);
        case kind::linear: return address_of_kind<kind::linear>(w);
        case kind::minifloat: return address_of_kind<kind::minifloat>(w);
    }
    return 0;
}


class lookup_table {
public:
    // `f` fills the entries; `exact` (default: f) is what float mode evaluates. They differ
    // only where f saturates to fit the entry format (the reciprocals), so that float mode
    // keeps the algorithm's own accuracy and still never divides by zero.
    lookup_table(std::string name, std::string function, std::function<double(double)> f,
                 index_map index, fixed_format entry, std::string domain,
                 std::function<double(double)> exact = nullptr);

    // The ROM entry at the address of a datapath word, as a word of the entry format. The reads
    // are counted by the unit's table_set (table_set::record_accesses), not here: one table may
    // serve several units and threads, read-only.
    [[gnu::always_inline]] fixed_word read_word(fixed_word x) const { return {code_at(x), entry_.frac}; }
    // The ROM code alone (its binary point: entry_format().frac).
    [[gnu::always_inline]] int64_t code_at(fixed_word x) const { return codes_[index_.address_of(x)]; }
    // code_at(x) for a table whose index map is of kind K.
    template <index_map::kind K>
    [[gnu::always_inline]] int64_t code_at_kind(fixed_word x) const { return codes_[index_.address_of_kind<K, true>(x)]; }

    // The entry at the address of x (the specification's address map, in double).
    double read(double x) const { return entries_[index_.address_of(x)]; }
    double evaluate(double x) const { return function_(x); }
    double exact(double x) const { return exact_(x); }  // float mode's read

    const std::string& name() const { return name_; }
    const std::string& function() const { return function_text_; }
    const std::string& domain() const { return domain_; }
    const index_map& index() const { return index_; }
    const fixed_format& entry_format() const { return entry_; }
    const std::vector<double>& entries() const { return entries_; }  // the codes' values
    const std::vector<int64_t>& codes() const { return codes_; }     // the ROM words

private:
    std::string name_;
    std::string function_text_;
    std::function<double(double)> function_;
    std::function<double(double)> exact_;
    index_map index_;
    fixed_format entry_;
    std::string domain_;
    std::vector<int64_t> codes_;
    std::vector<double> entries_;
};

}  // namespace bumpsim
