// The arithmetic of a unit: one algorithm text, two number types.
//
// An algorithm is written once, as a template over a datapath `Dp` (basic_datapath<Arith,
// Count>), and instantiated twice:
// - float_arith: every operation is exact double arithmetic and every table read evaluates the
//   exact function;
// - fixed_arith: values are raw integer words (fixed_word), each result is rounded to the
//   fixed-point format the algorithm states for it, and each table read returns the ROM word
//   at the address the hardware forms from the word's bits.
// Neither instantiation tests the mode per operation: the mode is chosen once per call
// (with_datapath).
//
// Counting costs nothing per operation: every algorithm has a single path per call (the same
// operations for every input), stated once as a table (its path_counts); the algorithm tallies
// its calls per path and adds the tables times the calls when its counts are read (path_tally). The count_each_op policy counts every
// operation as it is performed; tests/core/test_counts.cpp checks the path tables against it.
#pragma once

#include "model/numeric/fixed_point.h"
#include "model/numeric/polar.h"
#include "tables/table_set.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <type_traits>
#include <utility>

namespace bumpsim {

struct op_counts {
    uint64_t multiplies = 0;
    uint64_t adds = 0;  // adders and subtractors (the paper counts both as adders)
    uint64_t divides = 0;
    uint64_t square_roots = 0;
    std::array<uint64_t, table_count> table_reads{};

    uint64_t table_accesses() const;
    op_counts& operator+=(const op_counts& o);
    op_counts times(uint64_t n) const;  // n calls of a path
    bool operator==(const op_counts& o) const;
};

// An op_counts from its parts (the algorithms' path tables).
op_counts make_op_counts(uint64_t multiplies, uint64_t adds,
                         std::initializer_list<std::pair<table_id, uint64_t>> reads,
                         uint64_t divides = 0, uint64_t square_roots = 0);

// Adds the table reads of `c` to the tables' own access counters.
void record_table_accesses(const table_set& tables, const op_counts& c);

// The calls of an algorithm's paths, tallied as one increment per call and folded into its
// op_counts and its tables' access counters only when the counts are read: exact, and nearly
// free per call (the algorithms fold when counts() or tables() is asked for).
template <size_t Paths>
class path_tally {
public:
    void add(size_t path, uint64_t calls = 1) { pending_[path] += calls; }
    // Adds the pending calls of every path (paths[i]: the operations of one call of path i) to
    // `counts` and to the tables' access counters, and clears them.
    void fold(const std::array<const op_counts*, Paths>& paths, op_counts& counts, const table_set& tables) {
        for (size_t i = 0; i < Paths; ++i) {
            if (!pending_[i]) continue;
            const op_counts c = paths[i]->times(pending_[i]);
            counts += c;
            record_table_accesses(tables, c);
            pending_[i] = 0;
        }
    }
    void clear() { pending_ = {}; }

private:
    std::array<uint64_t, Paths> pending_{};
};

// The word formats of a datapath of `bits`-bit adders and multipliers.
struct datapath_formats {
    fixed_format angle;  // turns, signed, 3 integer bits (+-4 turns before wrapping)
    fixed_format value;  // sums and products of trig values, dot products: +-8
    fixed_format ratio;  // tangents and y_k: half the bits integer
    static constexpr datapath_formats for_width(int bits) {
        return {{bits, bits - 3, true}, {bits, bits - 4, true}, {bits, bits / 2, true}};
    }
};

// Float mode: double arithmetic, exact functions.
struct float_arith {
    using value = double;
    static value input(double x, const fixed_format&) { return x; }
    static value input_in_unit(double x, const fixed_format&) { return x; }
    static value constant(double c, const fixed_format&) { return c; }
    static value exactly(double x) { return x; }
    static value add(value a, value b, const fixed_format&) { return a + b; }
    static value sub(value a, value b, const fixed_format&) { return a - b; }
    static value mul(value a, value b, const fixed_format&) { return a * b; }
    static value div(value a, value b, const fixed_format& f) {
        if (b == 0.0) return a == 0.0 ? 0.0 : (a > 0.0 ? f.max_value() : -f.max_value());
        return a / b;  // a hardware divider saturates on 0; so does float mode
    }
    static value sqrt(value a, const fixed_format&) { return a > 0.0 ? std::sqrt(a) : 0.0; }
    static constexpr bool constant_formats = false;
    static value read(const lookup_table& t, table_id, value x) { return t.exact(x); }
    static std::pair<value, value> read_pair(const table_set& t, table_id a, table_id b, value x) {
        return t.exact_pair(a, b, x);
    }
};

// Bit-accurate mode: integer words, ROM words; the formats read at run time (any configuration).
struct fixed_arith {
    using value = fixed_word;
    static constexpr bool constant_formats = false;
    [[gnu::always_inline]] static value input(double x, const fixed_format& f) { return known_word_of(to_word(x, f), f); }
    [[gnu::always_inline]] static value input_in_unit(double x, const fixed_format& f) { return to_word_in_unit(x, f); }
    [[gnu::always_inline]] static value constant(double c, const fixed_format& f) { return known_word_of(to_word(c, f), f); }
    static value exactly(double x) { return exact_word(x); }
    [[gnu::always_inline]] static value add(value a, value b, const fixed_format& f) { return word_add(a, b, f); }
    [[gnu::always_inline]] static value sub(value a, value b, const fixed_format& f) { return word_sub(a, b, f); }
    [[gnu::always_inline]] static value mul(value a, value b, const fixed_format& f) { return word_mul(a, b, f); }
    // Words of f (restated, a constant binary point where f is: see word_add_wide).
    static value div(value a, value b, const fixed_format& f) { return known_word_of(word_div(a, b, f), f); }
    static value sqrt(value a, const fixed_format& f) { return known_word_of(word_sqrt(a, f), f); }
    [[gnu::always_inline]] static value read(const lookup_table& t, table_id, value x) { return t.read_word(x); }
    static std::pair<value, value> read_pair(const table_set& t, table_id a, table_id b, value x) {
        return {read(t[a], a, x), read(t[b], b, x)};
    }
};

// Bit-accurate mode with the formats of the paper's datapath as constants: 32-bit adders and
// multipliers, 16-bit ROM entries (what every preset runs; fits() says when a table set is
// that). The same operations on the same words as fixed_arith, so the same results bit for bit
// (tests/core/test_datapath.cpp, "constant formats"; tests/core/test_counts.cpp compares every
// algorithm's results with the per-operation counting path, which runs fixed_arith); but with
// every word's binary point a compile-time constant, the compiler resolves each operation's
// alignment and rounding shifts, saturation bounds and the range tests of word_add and word_mul
// that depend on formats only, once, at compile time.
struct fixed_arith_paper_formats : fixed_arith {
    static constexpr bool constant_formats = true;
    static constexpr datapath_formats formats = datapath_formats::for_width(32);
    // The light tables' entries, whose range follows the material: light_entry_frac_at_16_bits
    // where table_set::paper_formats() holds; a brighter material runs fixed_arith.
    static constexpr int light_entry_frac = light_entry_frac_at_16_bits;
    static bool fits(const table_set& t) { return t.paper_formats(); }
    // The entry's binary point: entry_frac_at_16_bits (checked when the table is built), or
    // light_entry_frac (checked by fits()).
    [[gnu::always_inline]] static value read(const lookup_table& t, table_id id, value x) {
        const int frac = entry_frac_at_16_bits(id) >= 0 ? entry_frac_at_16_bits(id) : light_entry_frac;
        switch (index_kind_of(id)) {  // a constant where the algorithm names its table
            case index_map::kind::periodic: return {entry_code(t.code_at_kind<index_map::kind::periodic>(x)), frac};
            case index_map::kind::linear: return {entry_code(t.code_at_kind<index_map::kind::linear>(x)), frac};
            case index_map::kind::minifloat: return {entry_code(t.code_at_kind<index_map::kind::minifloat>(x)), frac};
        }
        return t.read_word(x);  // not reached: every kind is a case
    }
    // A ROM code of a 16-bit entry, signed or not (fits() holds: every entry has 16 bits).
    [[gnu::always_inline]] static int64_t entry_code(int64_t code) { return known_within(code, -(int64_t{1} << 15), (int64_t{1} << 16) - 1); }
    [[gnu::always_inline]] static std::pair<value, value> read_pair(const table_set& t, table_id a, table_id b, value x) {
        return {read(t[a], a, x), read(t[b], b, x)};
    }
};

// Counting policies.
struct count_nothing {
    void add() {}
    void mul() {}
    void div() {}
    void sqrt() {}
    void read(table_id) {}
};
struct count_each_op {
    op_counts* counts;
    void add() { ++counts->adds; }
    void mul() { ++counts->multiplies; }
    void div() { ++counts->divides; }
    void sqrt() { ++counts->square_roots; }
    void read(table_id id) { ++counts->table_reads[static_cast<int>(id)]; }
};

template <class Arith, class Count = count_nothing>
class basic_datapath {
public:
    using value = typename Arith::value;

    explicit basic_datapath(const table_set& tables, Count count = {})
        : tables_(tables), count_(count), formats_(datapath_formats::for_width(tables.config().datapath_bits)) {}

    const datapath_formats& formats() const {
        if constexpr (Arith::constant_formats) return Arith::formats;
        return formats_;
    }
    const table_set& tables() const { return tables_; }

    // A value entering the unit (an input register): quantised, not counted.
    value input(double x, const fixed_format& f) const { return Arith::input(x, f); }
    // input(x, f) for x in [0, 1] (not NaN), in fewer operations.
    [[gnu::always_inline]] value input_in_unit(double x, const fixed_format& f) const { return Arith::input_in_unit(x, f); }
    // A constant operand (e.g. 90 degrees), as a word of f. Not counted: wiring.
    value constant(double c, const fixed_format& f) const { return Arith::constant(c, f); }
    // An earlier result of this datapath, kept as a double between calls, as a value again
    // (exact: no rounding). Not counted.
    value exactly(double x) const { return Arith::exactly(x); }

    // Inline (the operations of the bit-accurate datapath are a few integer instructions each).
    [[gnu::always_inline]] value add(value a, value b, const fixed_format& f) { count_.add(); return Arith::add(a, b, f); }
    [[gnu::always_inline]] value sub(value a, value b, const fixed_format& f) { count_.add(); return Arith::sub(a, b, f); }
    [[gnu::always_inline]] value mul(value a, value b, const fixed_format& f) { count_.mul(); return Arith::mul(a, b, f); }
    value div(value a, value b, const fixed_format& f) { count_.div(); return Arith::div(a, b, f); }
    value sqrt(value a, const fixed_format& f) { count_.sqrt(); return Arith::sqrt(a, f); }
    [[gnu::always_inline]] value read(table_id id, value x) {
        count_.read(id);
        return Arith::read(tables_[id], id, x);
    }
    // Two tables read at one address, e.g. sin and cos of one angle (the words of a sin & cos
    // ROM): {read(a, x), read(b, x)}, counted as two reads. Float mode computes sin and cos
    // together (table_set::exact_pair).
    [[gnu::always_inline]] std::pair<value, value> read_pair(table_id a, table_id b, value x) {
        count_.read(a);
        count_.read(b);
        return Arith::read_pair(tables_, a, b, x);
    }

private:
    const table_set& tables_;
    Count count_;
    datapath_formats formats_;
};

// Runs `algorithm(dp)` (a generic lambda) on the datapath of the tables' mode; with `each`
// non-null, counting each operation into it (always with the formats read at run time). The
// one mode test of a call (with the test of the formats).
template <class F>
auto with_datapath(const table_set& tables, op_counts* each, F&& algorithm) {
    if (tables.config().float_mode) {
        if (each) return algorithm(basic_datapath<float_arith, count_each_op>(tables, {each}));
        return algorithm(basic_datapath<float_arith>(tables));
    }
    if (each) return algorithm(basic_datapath<fixed_arith, count_each_op>(tables, {each}));
    if (fixed_arith_paper_formats::fits(tables))
        return algorithm(basic_datapath<fixed_arith_paper_formats>(tables));
    return algorithm(basic_datapath<fixed_arith>(tables));
}

// A direction's angles as words of the angle format, in turns (the input registers of the
// angular units): phi wrapped into [0, 2 pi), theta clamped to [0, pi]. Inline, so that the
// words' binary points stay constants where the formats are. An angle already in range (every
// unit's output, nearly every input) takes input_in_unit: its turns lie in [0, 1].
template <class V>
struct polar_words {
    V phi, theta;  // turns
};
// A word of input_angles (of the angle format f, in [0, 1] turn) restated as such, e.g. after
// a copy: where f is a constant, so are its binary point and range for the compiler, which then
// drops the saturation of a sum or difference of two angles that cannot fire. Not a test.
inline double angle_input_word(double x, const fixed_format&) { return x; }
[[gnu::always_inline]] inline fixed_word angle_input_word(fixed_word w, const fixed_format& f) {
    if (f.frac < 0 || f.frac > 61) return w;
    return {known_within(w.raw, 0, int64_t{1} << f.frac), f.frac};
}
template <class Dp>
[[gnu::always_inline]] inline polar_words<typename Dp::value> input_angles(const Dp& dp, const polar& p) {
    const fixed_format& f = dp.formats().angle;
    const bool phi_in_range = p.phi >= 0.0 && p.phi < two_pi;  // wrap_phi's own test
    const bool theta_in_range = p.theta >= 0.0 && p.theta <= pi;
    const auto phi = phi_in_range ? dp.input_in_unit(radians_to_turns(p.phi), f) : dp.input(radians_to_turns(wrap_phi(p.phi)), f);
    const auto theta = theta_in_range ? dp.input_in_unit(radians_to_turns(p.theta), f)
                                      : dp.input(radians_to_turns(std::clamp(p.theta, 0.0, pi)), f);
    return {angle_input_word(phi, f), angle_input_word(theta, f)};
}

// Wiring, not arithmetic, so not counted, for both number types: a shift by one, a
// conditional negation or a constant bit flip driven by a sign bit (the quadrant fix-ups of
// erratum E5), the sign-magnitude of a word, and the free overflow of a turn counter.
inline double half(double x) { return 0.5 * x; }
inline fixed_word half(fixed_word x) { return {x.raw, x.frac + 1}; }
inline double negate_if(bool c, double x) { return c ? -x : x; }
inline fixed_word negate_if(bool c, fixed_word x) { return {c ? -x.raw : x.raw, x.frac}; }
inline double magnitude(double x) { return std::fabs(x); }
inline fixed_word magnitude(fixed_word x) { return {x.raw < 0 ? -x.raw : x.raw, x.frac}; }
inline double value_of(double x) { return x; }
inline bool is_negative(double x) { return x < 0.0; }
inline bool is_negative(fixed_word x) { return x.raw < 0; }
// x + c for a constant c that is exact at x's binary point (e.g. half a turn).
inline double offset(double x, double c) { return x + c; }
inline fixed_word offset(fixed_word x, double c) {
    return {x.raw + static_cast<int64_t>(c * pow2(x.frac)), x.frac};
}

// Wrap an angle in turns into [-0.5, 0.5) and [0, 1).
inline double wrap_signed_turns(double t) { return t - floor_exact(t + 0.5); }
inline double wrap_unsigned_turns(double t) {
    const double w = t - floor_exact(t);
    return w >= 1.0 ? 0.0 : w;
}
inline fixed_word wrap_signed_turns(fixed_word t) {  // requires t.frac >= 1
    const int64_t turn = int64_t{1} << t.frac;
    return {((t.raw + turn / 2) & (turn - 1)) - turn / 2, t.frac};
}
inline fixed_word wrap_unsigned_turns(fixed_word t) {  // requires t.frac >= 0
    return {t.raw & ((int64_t{1} << t.frac) - 1), t.frac};
}

// A nonzero magnitude `big` normalised to m in [1, 2) by a leading-one detector and a shift,
// and `small` shifted by the same amount (wiring): m = big * 2^-e, shifted = small * 2^-e.
struct normalised_pair {
    double m, shifted;
};
inline normalised_pair normalise(double big, double small) {
    int e = 0;
    const double m = 2.0 * std::frexp(big, &e);  // big = m * 2^(e-1)
    return {m, std::ldexp(small, 1 - e)};
}
struct normalised_words {
    fixed_word m, shifted;
};
inline normalised_words normalise(fixed_word big, fixed_word small) {  // big.raw > 0
    const int lead = 63 - __builtin_clzll(static_cast<uint64_t>(big.raw));
    const int e = lead - big.frac;  // big in [2^e, 2^(e+1))
    return {{big.raw, lead}, {small.raw, small.frac + e}};
}

// Selects of the algorithms, for both number types: a multiplexer (wiring, not counted). Written
// as selects (both inputs computed) so that the lane arrays below run the same text.
inline double select(bool c, double a, double b) { return c ? a : b; }
inline fixed_word select(bool c, fixed_word a, fixed_word b) { return c ? a : b; }

// ---------------------------------------------------------------------------------------------
// Batch arithmetic: the same algorithm text over a batch of lanes (structure of arrays). A lane
// array holds one word per lane (the words of one step of the algorithm for `N` fragments); each
// operation is a loop over the lanes of the scalar operation (a lane's result is the scalar
// datapath's, bit for bit), a table read a gather, a per-fragment branch a select. Counting: a
// batch of n lanes counts n calls of the path (the algorithms' path tables).
constexpr size_t batch_lanes = 2;

// Lanes of bit-accurate words: every operation of a step rounds into one format, so the lanes
// share one binary point.
template <size_t N>
struct word_lanes {
    static constexpr size_t size = N;
    using word = fixed_word;
    std::array<int64_t, N> raw;
    int frac;
    [[gnu::always_inline]] fixed_word operator[](size_t i) const { return {raw[i], frac}; }
    [[gnu::always_inline]] void set(size_t i, fixed_word w) {
        raw[i] = w.raw;
        frac = w.frac;
    }
};
template <size_t N>
struct double_lanes {
    static constexpr size_t size = N;
    using word = double;
    std::array<double, N> v;
    [[gnu::always_inline]] double operator[](size_t i) const { return v[i]; }
    [[gnu::always_inline]] void set(size_t i, double x) { v[i] = x; }
};
template <size_t N>
struct lane_mask {
    std::array<bool, N> m;
    bool operator[](size_t i) const { return m[i]; }
};

template <class L>
struct is_lanes : std::false_type {};
template <size_t N>
struct is_lanes<word_lanes<N>> : std::true_type {};
template <size_t N>
struct is_lanes<double_lanes<N>> : std::true_type {};
template <class L, class R = L>
using if_lanes = std::enable_if_t<is_lanes<L>::value, R>;
template <class L, class Op>
[[gnu::always_inline]] inline L lanewise(Op op) {
    L r;
    for (size_t i = 0; i < L::size; ++i) r.set(i, op(i));
    return r;
}
template <class V, size_t N>
struct lanes_of;
template <size_t N>
struct lanes_of<double, N> {
    using type = double_lanes<N>;
};
template <size_t N>
struct lanes_of<fixed_word, N> {
    using type = word_lanes<N>;
};

// The arithmetic of `N` lanes of the scalar policy `Scalar` (float_arith, fixed_arith,
// fixed_arith_paper_formats): its formats and table reads, lane by lane. Inputs enter through
// input_angles (below), lane by lane through the scalar datapath.
template <class Scalar, size_t N>
struct lane_arith : Scalar {
    using scalar_value = typename Scalar::value;
    using value = typename lanes_of<scalar_value, N>::type;
    static constexpr size_t lanes = N;

    // Written as plain loops (not through lanewise) so that each operation's lanes stay inline.
    [[gnu::always_inline]] static value constant(double c, const fixed_format& f) {
        const scalar_value w = Scalar::constant(c, f);
        value r;
        for (size_t i = 0; i < N; ++i) r.set(i, w);
        return r;
    }
    [[gnu::always_inline]] static value add(const value& a, const value& b, const fixed_format& f) {
        value r;
        for (size_t i = 0; i < N; ++i) r.set(i, Scalar::add(a[i], b[i], f));
        return r;
    }
    [[gnu::always_inline]] static value sub(const value& a, const value& b, const fixed_format& f) {
        value r;
        for (size_t i = 0; i < N; ++i) r.set(i, Scalar::sub(a[i], b[i], f));
        return r;
    }
    [[gnu::always_inline]] static value mul(const value& a, const value& b, const fixed_format& f) {
        value r;
        for (size_t i = 0; i < N; ++i) r.set(i, Scalar::mul(a[i], b[i], f));
        return r;
    }
    static value div(const value& a, const value& b, const fixed_format& f) {
        value r;
        for (size_t i = 0; i < N; ++i) r.set(i, Scalar::div(a[i], b[i], f));
        return r;
    }
    static value sqrt(const value& a, const fixed_format& f) {
        value r;
        for (size_t i = 0; i < N; ++i) r.set(i, Scalar::sqrt(a[i], f));
        return r;
    }
    [[gnu::always_inline]] static value read(const lookup_table& t, table_id id, const value& x) {  // a gather
        value r;
        for (size_t i = 0; i < N; ++i) r.set(i, Scalar::read(t, id, x[i]));
        return r;
    }
    [[gnu::always_inline]] static std::pair<value, value> read_pair(const table_set& t, table_id a, table_id b, const value& x) {
        value ra, rb;
        for (size_t i = 0; i < N; ++i) {
            const auto [wa, wb] = Scalar::read_pair(t, a, b, x[i]);
            ra.set(i, wa);
            rb.set(i, wb);
        }
        return {ra, rb};
    }
};

// Runs `algorithm(dp)` on the lane datapath of the tables' mode (as with_datapath; counting is
// the caller's, per path).
template <size_t N, class F>
auto with_lane_datapath(const table_set& tables, F&& algorithm) {
    if (tables.config().float_mode) return algorithm(basic_datapath<lane_arith<float_arith, N>>(tables));
    if (fixed_arith_paper_formats::fits(tables))
        return algorithm(basic_datapath<lane_arith<fixed_arith_paper_formats, N>>(tables));
    return algorithm(basic_datapath<lane_arith<fixed_arith, N>>(tables));
}

// The wiring and selects above, lane by lane (for the lane types only).
template <class L>
inline if_lanes<L> half(const L& x) { return lanewise<L>([&](size_t i) { return half(x[i]); }); }
template <size_t N>
inline double_lanes<N> select(const lane_mask<N>& c, const double_lanes<N>& a, const double_lanes<N>& b) {
    return lanewise<double_lanes<N>>([&](size_t i) { return select(c[i], a[i], b[i]); });
}
// Words of two binary points (e.g. a ROM entry or a sum, a halved word or not) selected into
// lanes of one: the finer point, the other input's codes shifted to it, exactly (the same values,
// and every operation's result depends on its operands' values only).
template <size_t N>
inline word_lanes<N> select(const lane_mask<N>& c, const word_lanes<N>& a, const word_lanes<N>& b) {
    word_lanes<N> r;
    r.frac = a.frac > b.frac ? a.frac : b.frac;
    const int64_t scale_a = int64_t{1} << (r.frac - a.frac), scale_b = int64_t{1} << (r.frac - b.frac);
    for (size_t i = 0; i < N; ++i) r.raw[i] = c[i] ? a.raw[i] * scale_a : b.raw[i] * scale_b;
    return r;
}
template <class L>
inline if_lanes<L, lane_mask<L::size>> is_negative(const L& x) {
    lane_mask<L::size> r;
    for (size_t i = 0; i < L::size; ++i) r.m[i] = is_negative(x[i]);
    return r;
}

// One value's lanes for the code after an algorithm (its outputs): a scalar is one lane.
inline double lane(double x, size_t) { return x; }
inline fixed_word lane(fixed_word x, size_t) { return x; }
template <class L>
inline if_lanes<L, typename L::word> lane(const L& x, size_t i) { return x[i]; }
template <class F>
inline void for_lanes(double, F f) { f(0); }
template <class F>
inline void for_lanes(fixed_word, F f) { f(0); }
template <class L, class F>
inline if_lanes<L, void> for_lanes(const L&, F f) {
    for (size_t i = 0; i < L::size; ++i) f(i);
}

// The input registers of a batch: input_angles lane by lane, through the scalar datapath.
template <class Scalar, size_t N, class Count>
[[gnu::always_inline]] inline polar_words<typename lane_arith<Scalar, N>::value> input_angles(
    const basic_datapath<lane_arith<Scalar, N>, Count>& dp, const std::array<polar, N>& p) {
    const basic_datapath<Scalar> scalar(dp.tables());
    polar_words<typename lane_arith<Scalar, N>::value> r;
    for (size_t i = 0; i < N; ++i) {
        const auto w = input_angles(scalar, p[i]);
        r.phi.set(i, w.phi);
        r.theta.set(i, w.theta);
    }
    return r;
}

}  // namespace bumpsim
