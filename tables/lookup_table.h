// One ROM lookup table: an index map (how an input value becomes an address), 2^bits entries
// in a stated fixed-point format, and an access counter.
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

    static index_map periodic(int bits);
    static index_map linear(int bits, double lo, double hi);
    // A minifloat index covering [0, max_value) with ~2^exp_bits octaves below max_value.
    static index_map minifloat(int bits, double max_value);

    uint32_t size() const { return 1u << bits; }
    uint32_t address_of(double x) const;
    double grid_value(uint32_t address) const;  // the input value an entry stands for
    std::string describe() const;
};

class lookup_table {
public:
    // `f` fills the entries; `exact` (default: f) is what float mode evaluates. They differ
    // only where f saturates to fit the entry format (the reciprocals), so that float mode
    // keeps the algorithm's own accuracy and still never divides by zero.
    lookup_table(std::string name, std::string function, std::function<double(double)> f,
                 index_map index, fixed_format entry, std::string domain,
                 std::function<double(double)> exact = nullptr);

    // Read in table mode: the entry at the address of x. Counts one access.
    double read(double x) const {
        ++accesses_;
        return entries_[index_.address_of(x)];
    }
    // Read in float mode: the exact function. Counts one access.
    double read_exact(double x) const {
        ++accesses_;
        return exact_(x);
    }
    double evaluate(double x) const { return function_(x); }  // not counted

    const std::string& name() const { return name_; }
    const std::string& function() const { return function_text_; }
    const std::string& domain() const { return domain_; }
    const index_map& index() const { return index_; }
    const fixed_format& entry_format() const { return entry_; }
    const std::vector<double>& entries() const { return entries_; }

    uint64_t accesses() const { return accesses_; }
    void reset_accesses() { accesses_ = 0; }

private:
    std::string name_;
    std::string function_text_;
    std::function<double(double)> function_;
    std::function<double(double)> exact_;
    index_map index_;
    fixed_format entry_;
    std::string domain_;
    std::vector<double> entries_;
    mutable uint64_t accesses_ = 0;
};

}  // namespace bumpsim
