// The arithmetic of a unit: one algorithm, two modes.
//
// In float mode every operation is exact double arithmetic and every table read evaluates the
// exact function. In bit-accurate mode each result is quantised to the fixed-point format the
// algorithm states for it and each table read returns the ROM entry. Every operation is
// counted, so that an algorithm's hardware cost is read off the code that computes it.
#pragma once

#include "model/numeric/fixed_point.h"
#include "tables/table_set.h"

#include <array>
#include <cstdint>

namespace bumpsim {

struct op_counts {
    uint64_t multiplies = 0;
    uint64_t adds = 0;  // adders and subtractors (the paper counts both as adders)
    uint64_t divides = 0;
    uint64_t square_roots = 0;
    std::array<uint64_t, table_count> table_reads{};

    uint64_t table_accesses() const;
    op_counts& operator+=(const op_counts& o);
    bool operator==(const op_counts& o) const;
};

// The word formats of a datapath of `bits`-bit adders and multipliers.
struct datapath_formats {
    fixed_format angle;  // turns, signed, 3 integer bits (+-4 turns before wrapping)
    fixed_format value;  // sums and products of trig values, dot products: +-8
    fixed_format ratio;  // tangents and y_k: half the bits integer
    static datapath_formats for_width(int bits);
};

class datapath {
public:
    datapath(const table_set& tables, op_counts& counts);

    bool float_mode() const { return float_mode_; }
    const datapath_formats& formats() const { return formats_; }

    // A value entering the unit (an input register): quantised, not counted.
    double input(double x, const fixed_format& f) const { return float_mode_ ? x : quantize(x, f); }

    double add(double a, double b, const fixed_format& f) {
        ++counts_.adds;
        return float_mode_ ? a + b : quantize(static_cast<long double>(a) + b, f);
    }
    double sub(double a, double b, const fixed_format& f) {
        ++counts_.adds;
        return float_mode_ ? a - b : quantize(static_cast<long double>(a) - b, f);
    }
    double mul(double a, double b, const fixed_format& f) {
        ++counts_.multiplies;
        return float_mode_ ? a * b : quantize(static_cast<long double>(a) * b, f);
    }
    double div(double a, double b, const fixed_format& f);
    double sqrt(double a, const fixed_format& f);

    double read(table_id id, double x) {
        ++counts_.table_reads[static_cast<int>(id)];
        const lookup_table& t = tables_[id];
        return float_mode_ ? t.read_exact(x) : t.read(x);
    }

    // Wiring, not arithmetic, so not counted: a shift by one, and a conditional negation
    // or a constant bit flip driven by a sign bit (the quadrant fix-ups of erratum E5).
    static double half(double x) { return 0.5 * x; }
    static double negate_if(bool c, double x) { return c ? -x : x; }

private:
    const table_set& tables_;
    op_counts& counts_;
    bool float_mode_;
    datapath_formats formats_;
};

// Wrap an angle in turns into [-0.5, 0.5) and [0, 1): the free overflow of a turn counter.
double wrap_signed_turns(double t);
double wrap_unsigned_turns(double t);

}  // namespace bumpsim
