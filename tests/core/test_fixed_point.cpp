// Fixed-point formats: rounding, saturation, range selection, raw codes.
#include "model/errors.h"
#include "model/numeric/fixed_point.h"
#include "model/numeric/fixed_point.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace bumpsim;

TEST_CASE("fixed_format: lsb, range and description", "[fixed_point]") {
    const fixed_format s16_14{16, 14, true};
    CHECK(s16_14.lsb() == std::ldexp(1.0, -14));
    CHECK(s16_14.max_value() == 32767.0 / 16384.0);
    CHECK(s16_14.min_value() == -2.0);
    CHECK(s16_14.describe() == "s16.14");
    const fixed_format u8_8{8, 8, false};
    CHECK(u8_8.max_value() == 255.0 / 256.0);
    CHECK(u8_8.min_value() == 0.0);
    CHECK(u8_8.describe() == "u8.8");
    // fraction bits beyond the width: a small-range format
    const fixed_format s8_10{8, 10, true};
    CHECK(s8_10.max_value() == 127.0 / 1024.0);
}

TEST_CASE("quantize rounds to nearest, ties up", "[fixed_point]") {
    const fixed_format f{16, 14, true};
    const double lsb = f.lsb();
    CHECK(quantize(0.3, f) == std::floor(0.3 * 16384.0 + 0.5) / 16384.0);
    CHECK(quantize(0.4 * lsb, f) == 0.0);
    CHECK(quantize(0.6 * lsb, f) == lsb);
    CHECK(quantize(0.5 * lsb, f) == lsb);    // tie toward +infinity
    CHECK(quantize(-0.5 * lsb, f) == 0.0);   // tie toward +infinity
    CHECK(quantize(-0.6 * lsb, f) == -lsb);
    CHECK(quantize(1.5 * lsb, f) == 2 * lsb);
    CHECK(quantize(-1.5 * lsb, f) == -lsb);

    testing::sample_generator g(11);
    testing::failure_log log;
    for (int i = 0; i < 100000; ++i) {
        const double x = g.uniform(-1.9, 1.9);
        const double q = quantize(x, f);
        log.check(std::fabs(q - x) <= lsb / 2 &&                          // nearest
                      std::ldexp(q, 14) == std::floor(std::ldexp(q, 14)) &&  // on the grid
                      quantize(q, f) == q,                                   // idempotent
                  [&] { return testing::format("x = %.17g -> %.17g", x, q); });
    }
    INFO(log.first);
    CHECK(log.count == 0);
}

TEST_CASE("quantize saturates, and a NaN entering the datapath is a model bug", "[fixed_point]") {
    const fixed_format s{16, 14, true};
    CHECK(quantize(10.0, s) == s.max_value());
    CHECK(quantize(-10.0, s) == s.min_value());
    CHECK(quantize(std::numeric_limits<double>::infinity(), s) == s.max_value());
    CHECK(quantize(-std::numeric_limits<double>::infinity(), s) == s.min_value());
    CHECK_THROWS_AS(quantize(std::numeric_limits<double>::quiet_NaN(), s), model_bug);
    CHECK_THROWS_AS(to_word(std::numeric_limits<double>::quiet_NaN(), s), model_bug);
    const fixed_format u{16, 16, false};
    CHECK(quantize(-0.25, u) == 0.0);
    CHECK(quantize(1.0, u) == u.max_value());
    // a 32-bit word: sums of 32-bit operands are exact before rounding (integer words)
    const fixed_format w{32, 29, true};
    const fixed_word sum = word_add(to_word(0.125, w), {1, 29}, w);
    CHECK(value_of(sum) == 0.125 + std::ldexp(1.0, -29));
}

namespace {

// The reference of the word arithmetic, computed independently of round_to's shifts: the exact
// rational result rounded as floor(x + 1/2) by an integer floor division.
int64_t floor_div(__int128 n, __int128 d) {
    __int128 q = n / d;
    if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
    return static_cast<int64_t>(q);
}

}  // namespace

TEST_CASE("word arithmetic: exact before one rounding, ties up, saturated", "[fixed_point]") {
    const fixed_format v{32, 28, true}, r{32, 16, true}, small{16, 8, true};
    testing::sample_generator g(5);
    int wrong = 0;
    for (int i = 0; i < 200000; ++i) {
        const fixed_word a{static_cast<int64_t>(g.uniform(-2147483648.0, 2147483647.0)), 28};
        const fixed_word b{static_cast<int64_t>(g.uniform(-2147483648.0, 2147483647.0)), 30};
        // a + b at 28 fraction bits: (4 a + b) / 4, rounded
        const int64_t want_sum = std::clamp<int64_t>(floor_div(2 * (4 * static_cast<__int128>(a.raw) + b.raw) + 4, 8),
                                                     v.min_raw(), v.max_raw());
        if (word_add(a, b, v).raw != want_sum) ++wrong;
        // a * b at 16 fraction bits: a b / 2^42, rounded
        const __int128 p = static_cast<__int128>(a.raw) * b.raw;
        const int64_t want_product = std::clamp<int64_t>(floor_div(2 * p + (static_cast<__int128>(1) << 42),
                                                                   static_cast<__int128>(1) << 43),
                                                         r.min_raw(), r.max_raw());
        if (word_mul(a, b, r).raw != want_product) ++wrong;
        // a / b at 16 fraction bits: a 2^18 / b, rounded
        if (b.raw != 0) {
            const __int128 n = times_pow2(a.raw, 18) * (b.raw < 0 ? -1 : 1);
            const __int128 d = b.raw < 0 ? -static_cast<__int128>(b.raw) : b.raw;
            const int64_t want = std::clamp<int64_t>(floor_div(2 * n + d, 2 * d), r.min_raw(), r.max_raw());
            if (word_div(a, b, r).raw != want) ++wrong;
        }
        // sqrt |a| at 28 fraction bits: the nearest integer s to sqrt(|a| 2^28)
        const fixed_word m{a.raw < 0 ? -a.raw : a.raw, 28};
        const int64_t s = word_sqrt(m, v).raw;
        const __int128 x4 = static_cast<__int128>(m.raw) << 30;  // 4 |a| 2^28
        if (m.raw > 0 && !((2 * s - 1) * static_cast<__int128>(2 * s - 1) <= x4 && x4 < (2 * s + 1) * static_cast<__int128>(2 * s + 1)))
            ++wrong;
    }
    CHECK(wrong == 0);
    // ties go up, on both signs
    CHECK(word_mul({1, 0}, {1, 1}, {16, 0, true}).raw == 1);    // 0.5 -> 1
    CHECK(word_mul({-1, 0}, {1, 1}, {16, 0, true}).raw == 0);   // -0.5 -> 0
    CHECK(word_div({3, 0}, {2, 0}, {16, 0, true}).raw == 2);    // 1.5 -> 2
    CHECK(word_div({-3, 0}, {2, 0}, {16, 0, true}).raw == -1);  // -1.5 -> -1
    // saturation, and the divider's zero divisor
    CHECK(word_mul({1000, 0}, {1000, 0}, small).raw == small.max_raw());
    CHECK(word_mul({-1000, 0}, {1000, 0}, small).raw == small.min_raw());
    CHECK(word_add({1, 0}, {0, 0}, {16, 30, true}).raw == 32767);  // left shift saturates
    CHECK(word_div({5, 3}, {0, 3}, small).raw == small.max_raw());
    CHECK(word_div({-5, 3}, {0, 3}, small).raw == -small.max_raw());
    CHECK(word_div({0, 3}, {0, 3}, small).raw == 0);
    CHECK(word_sqrt({-4, 0}, small).raw == 0);
    CHECK(word_sqrt({4, 0}, small).raw == 2 << 8);
    // exact_word and to_word
    CHECK(value_of(exact_word(0.1)) == 0.1);
    CHECK(value_of(exact_word(-3.0 * 1024)) == -3.0 * 1024);
    CHECK(value_of(to_word(1.0 / 3.0, small)) == std::floor(256.0 / 3.0 + 0.5) / 256.0);
}

// The exact value raw * 2^-from_frac rounded (ties up) and saturated into f, by the integer
// floor division above: the reference for any shift, left (from_frac < f.frac) or right.
namespace {

int64_t reference_round(__int128 raw, int from_frac, const fixed_format& f) {
    const int s = from_frac - f.frac;
    __int128 q;
    if (s > 0)
        q = floor_div(2 * raw + (static_cast<__int128>(1) << s), static_cast<__int128>(1) << (s + 1));
    else if (-s < 64)
        q = raw * (static_cast<__int128>(1) << -s);  // |raw| < 2^63: no overflow
    else
        q = raw == 0 ? 0 : (raw > 0 ? f.max_raw() : f.min_raw());
    return static_cast<int64_t>(std::clamp<__int128>(q, f.min_raw(), f.max_raw()));
}

}  // namespace

TEST_CASE("word arithmetic: results with more fraction bits than the operands", "[fixed_point]") {
    // e.g. two 16-bit ROM words (14 fraction bits) summed into a 32-bit word of 28, and results
    // rounded or shifted into formats of every width and binary point
    testing::sample_generator g(11);
    int wrong = 0, left_shifts = 0, saturated = 0;
    for (int i = 0; i < 200000; ++i) {
        const int bits_a = 2 + static_cast<int>(g.next_u64() % 31), bits_b = 2 + static_cast<int>(g.next_u64() % 31);
        const int64_t half_a = int64_t{1} << (bits_a - 1), half_b = int64_t{1} << (bits_b - 1);
        const fixed_word a{static_cast<int64_t>(g.next_u64() % (2 * half_a)) - half_a, static_cast<int>(g.next_u64() % 40) - 6};
        const fixed_word b{static_cast<int64_t>(g.next_u64() % (2 * half_b)) - half_b, a.frac + static_cast<int>(g.next_u64() % 27) - 13};
        const fixed_format f{2 + static_cast<int>(g.next_u64() % 31), static_cast<int>(g.next_u64() % 70) - 10,
                             g.next_u64() % 4 != 0};
        const int point = std::max(a.frac, b.frac);
        const __int128 sum = a.raw * (static_cast<__int128>(1) << (point - a.frac)) +
                             b.raw * (static_cast<__int128>(1) << (point - b.frac));
        const int64_t want_sum = reference_round(sum, point, f);
        const int64_t want_product = reference_round(static_cast<__int128>(a.raw) * b.raw, a.frac + b.frac, f);
        if (word_add(a, b, f).raw != want_sum || word_add(a, b, f).frac != f.frac) ++wrong;
        if (word_mul(a, b, f).raw != want_product || word_mul(a, b, f).frac != f.frac) ++wrong;
        if (point < f.frac) ++left_shifts;
        if (want_sum == f.max_raw() || want_sum == f.min_raw()) ++saturated;
    }
    CHECK(wrong == 0);
    CHECK(left_shifts > 20000);  // the case is well covered
    CHECK(saturated > 20000);
    // 16-bit ROM words into a 32-bit sum: exact, and saturated only past the format's range
    const fixed_format v{32, 28, true};
    CHECK(word_add({16384, 14}, {-8192, 14}, v).raw == int64_t{1} << 27);
    const fixed_format two{32, 30, true};  // [-2, 2): the sum of two values near +-2 saturates
    CHECK(word_add({32767, 14}, {32767, 14}, two).raw == two.max_raw());
    CHECK(word_add({-32768, 14}, {-32768, 14}, two).raw == two.min_raw());
    CHECK(word_add({16384, 14}, {-32768, 14}, two).raw == -(int64_t{1} << 30));
    CHECK(word_mul({3, 2}, {5, 3}, v).raw == int64_t{15} << 23);
    CHECK(word_add({-1, 0}, {0, 0}, {16, 4, false}).raw == 0);  // unsigned: saturates at 0
}

TEST_CASE("fixed_format::for_range picks the narrowest integer part", "[fixed_point]") {
    CHECK(fixed_format::for_range(16, 1.0, true) == fixed_format{16, 14, true});
    CHECK(fixed_format::for_range(16, 0.99, true) == fixed_format{16, 15, true});
    CHECK(fixed_format::for_range(16, 0.25, true) == fixed_format{16, 16, true});
    CHECK(fixed_format::for_range(16, 0.25, false) == fixed_format{16, 17, false});
    CHECK(fixed_format::for_range(16, 1.0, false) == fixed_format{16, 15, false});
    CHECK(fixed_format::for_range(16, 128.0, true) == fixed_format{16, 7, true});
    CHECK(fixed_format::for_range(24, 1.0, true) == fixed_format{24, 22, true});
    // the property: max_abs fits, and one more fraction bit would not hold it
    for (int bits : {8, 16, 24, 32})
        for (double m : {0.01, 0.25, 0.3, 0.5, 1.0, 1.5, 2.0, 100.0, 512.0})
            for (bool sgn : {true, false}) {
                const fixed_format f = fixed_format::for_range(bits, m, sgn);
                CAPTURE(bits, m, sgn, f.describe());
                CHECK(f.bits == bits);
                CHECK(f.is_signed == sgn);
                const double limit = std::ldexp(1.0, bits - (sgn ? 1 : 0) - f.frac);  // 2^k
                CHECK(m < limit);
                CHECK(m >= limit / 2);
            }
    CHECK_THROWS_AS(fixed_format::for_range(1, 1.0, true), bumpsim::model_bug);
    CHECK_THROWS_AS(fixed_format::for_range(63, 1.0, true), bumpsim::model_bug);
}

TEST_CASE("to_raw and to_bits give the two's-complement code", "[fixed_point]") {
    const fixed_format f{16, 14, true};
    CHECK(to_raw(1.0, f) == 16384);
    CHECK(to_raw(-f.lsb(), f) == -1);
    CHECK(to_bits(-1, f) == 0xffffu);
    CHECK(to_bits(to_raw(-2.0, f), f) == 0x8000u);
    CHECK(to_bits(to_raw(f.max_value(), f), f) == 0x7fffu);
}

TEST_CASE("to_word_in_unit: the words of to_word for inputs in [0, 1]", "[fixed_point]") {
    // the angle formats of every datapath width (the fast form), and formats that cannot hold 1
    // (u16.16, s32.40) or have no fraction bits to speak of (the general form)
    std::vector<fixed_format> formats;
    for (int bits = 16; bits <= 32; ++bits) formats.push_back({bits, bits - 3, true});
    formats.push_back({16, 16, false});
    formats.push_back({16, 15, false});
    formats.push_back({32, 40, true});
    formats.push_back({1, 0, false});
    testing::sample_generator g(29);
    int checked = 0, wrong = 0;
    for (const fixed_format& f : formats) {
        std::vector<double> xs{0.0, -0.0, 1.0, std::nextafter(1.0, 0.0), 0.5, 0.25, 1e-300, 4.9e-324};
        for (int i = 0; i < 20000; ++i) {
            xs.push_back(g.uniform01());
            xs.push_back(std::ldexp(g.uniform01(), -static_cast<int>(g.next_u64() % 60)));  // small values
            const double k = static_cast<double>(g.next_u64() % (uint64_t{1} << std::min(f.frac, 40)));
            const double tie = std::ldexp(k + 0.5, -f.frac);  // a tie: rounds up
            if (tie <= 1.0) {
                xs.push_back(tie);
                xs.push_back(std::nextafter(tie, 0.0));
                xs.push_back(std::nextafter(tie, 2.0));
            }
        }
        for (double x : xs) {
            const fixed_word a = to_word_in_unit(x, f), b = to_word(x, f);
            wrong += a.raw != b.raw || a.frac != b.frac;
            ++checked;
        }
    }
    CHECK(checked > 1000000);
    CHECK(wrong == 0);
}
