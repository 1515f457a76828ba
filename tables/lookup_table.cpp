#include "tables/lookup_table.h"
#include "model/errors.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bumpsim {

index_map index_map::periodic(int bits) {
    index_map m;
    m.type = kind::periodic;
    m.bits = bits;
    m.lo = 0.0;
    m.hi = 1.0;
    return m;
}

index_map index_map::linear(int bits, double lo, double hi) {
    index_map m;
    m.type = kind::linear;
    m.bits = bits;
    m.lo = lo;
    m.hi = hi;
    int e = 0;
    const double fr = std::frexp(hi - lo, &e);
    m.range_log2 = fr == 0.5 ? e - 1 : 0;  // checked by lookup_table: hi - lo = 2^range_log2
    m.lo_integer = static_cast<int64_t>(lo);  // checked by lookup_table: lo is an integer
    m.small_range = m.lo_integer >= -1 && m.lo_integer <= 1 && m.range_log2 >= 0 && m.range_log2 <= 21;
    return m;
}

index_map index_map::minifloat(int bits, double max_value) {
    index_map m;
    m.type = kind::minifloat;
    m.bits = bits;
    m.exp_bits = bits >= 8 ? 4 : 3;  // 3 at 6-7 bits: 2 left the ratios below 2^6 subnormal
    // normal exponents k = 1 .. 2^exp_bits - 1 cover [2^emin, 2^(emin + 2^exp_bits - 1) * 2)
    const int top = static_cast<int>(std::ceil(std::log2(max_value)));
    m.emin = top - ((1 << m.exp_bits) - 1);
    m.lo = 0.0;
    m.hi = max_value;
    return m;
}

uint32_t index_map::address_of(double x) const {
    const uint32_t n = size();
    switch (type) {
        case kind::periodic: {
            const double k = std::floor(x * n + 0.5);
            const double w = k - std::floor(k / n) * n;  // k mod n, for negative k too
            return static_cast<uint32_t>(w) & (n - 1);
        }
        case kind::linear: {
            const double t = (x - lo) / (hi - lo) * (n - 1);
            const double k = std::floor(t + 0.5);
            return static_cast<uint32_t>(std::clamp(k, 0.0, static_cast<double>(n - 1)));
        }
        case kind::minifloat: {
            const int mant_bits = bits - exp_bits;
            const double m = std::fabs(x);
            const double sub_limit = std::ldexp(1.0, emin);
            double address;
            if (!(m < std::ldexp(2.0, emin + (1 << exp_bits) - 2))) {
                address = n - 1;  // saturate (also catches NaN and infinity)
            } else if (m < sub_limit) {
                address = std::floor(m / sub_limit * std::ldexp(1.0, mant_bits) + 0.5);
            } else {
                int e = 0;
                const double fr = std::frexp(m, &e);  // m = fr * 2^e, fr in [0.5, 1)
                const int exponent = e - 1;           // m = (2 fr) * 2^exponent
                const int k = exponent - emin + 1;
                const double mant = std::floor((2.0 * fr - 1.0) * std::ldexp(1.0, mant_bits) + 0.5);
                address = std::ldexp(static_cast<double>(k), mant_bits) + mant;  // carry ok
            }
            return static_cast<uint32_t>(std::min(address, static_cast<double>(n - 1)));
        }
    }
    return 0;
}

double index_map::grid_value(uint32_t address) const {
    const uint32_t n = size();
    switch (type) {
        case kind::periodic: return static_cast<double>(address) / n;
        case kind::linear: return lo + (hi - lo) * address / (n - 1);
        case kind::minifloat: {
            const int mant_bits = bits - exp_bits;
            const uint32_t k = address >> mant_bits;
            const double mant = std::ldexp(static_cast<double>(address & ((1u << mant_bits) - 1)),
                                           -mant_bits);
            if (k == 0) return mant * std::ldexp(1.0, emin);
            return (1.0 + mant) * std::ldexp(1.0, emin + static_cast<int>(k) - 1);
        }
    }
    return 0.0;
}

std::string index_map::describe() const {
    std::ostringstream s;
    switch (type) {
        case kind::periodic:
            s << bits << "-bit address = round(x * 2^" << bits << ") mod 2^" << bits
              << ", x an angle in turns (1 turn = 2 pi)";
            break;
        case kind::linear:
            s << bits << "-bit address = round((x - " << lo << ") / (" << hi << " - " << lo
              << ") * (2^" << bits << " - 1)), saturated";
            break;
        case kind::minifloat:
            s << bits << "-bit address = |x| as a minifloat: " << exp_bits << " exponent bits, "
              << (bits - exp_bits) << " mantissa bits, subnormal below 2^" << emin
              << ", round to nearest, saturated";
            break;
    }
    return s.str();
}

lookup_table::lookup_table(std::string name, std::string function, std::function<double(double)> f,
                           index_map index, fixed_format entry, std::string domain,
                           std::function<double(double)> exact)
    : name_(std::move(name)),
      function_text_(std::move(function)),
      function_(std::move(f)),
      exact_(exact ? std::move(exact) : function_),
      index_(index),
      entry_(entry),
      domain_(std::move(domain)) {
    if (index_.bits < 1 || index_.bits > 20)
        throw model_bug("lookup_table " + name_ + ": index bits out of range");
    if (index_.type == index_map::kind::linear &&
        (std::ldexp(1.0, index_.range_log2) != index_.hi - index_.lo || index_.lo != std::floor(index_.lo)))
        throw model_bug("lookup_table " + name_ +
                                    ": a linear index needs an integer lo and a power-of-two range");
    codes_.resize(index_.size());
    entries_.resize(index_.size());
    for (uint32_t a = 0; a < index_.size(); ++a) {
        const double v = function_(index_.grid_value(a));
        codes_[a] = std::isnan(v) ? 0 : to_word(v, entry_).raw;  // saturated; no NaN in a ROM
        entries_[a] = value_of({codes_[a], entry_.frac});
    }
}

}  // namespace bumpsim
