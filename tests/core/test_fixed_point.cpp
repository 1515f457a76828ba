// Fixed-point formats: rounding, saturation, range selection, raw codes.
#include "model/numeric/fixed_point.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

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

TEST_CASE("quantize saturates and never returns NaN", "[fixed_point]") {
    const fixed_format s{16, 14, true};
    CHECK(quantize(10.0, s) == s.max_value());
    CHECK(quantize(-10.0, s) == s.min_value());
    CHECK(quantize(std::numeric_limits<double>::infinity(), s) == s.max_value());
    CHECK(quantize(-std::numeric_limits<double>::infinity(), s) == s.min_value());
    CHECK(quantize(std::numeric_limits<double>::quiet_NaN(), s) == 0.0);
    const fixed_format u{16, 16, false};
    CHECK(quantize(-0.25, u) == 0.0);
    CHECK(quantize(1.0, u) == u.max_value());
    // a 32-bit word: sums of 32-bit operands are exact before rounding (long double)
    const fixed_format w{32, 29, true};
    const long double sum = static_cast<long double>(0.125) + std::ldexp(1.0, -29);
    CHECK(quantize(sum, w) == 0.125 + std::ldexp(1.0, -29));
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
    CHECK_THROWS_AS(fixed_format::for_range(1, 1.0, true), std::invalid_argument);
    CHECK_THROWS_AS(fixed_format::for_range(63, 1.0, true), std::invalid_argument);
}

TEST_CASE("to_raw and to_bits give the two's-complement code", "[fixed_point]") {
    const fixed_format f{16, 14, true};
    CHECK(to_raw(1.0, f) == 16384);
    CHECK(to_raw(-f.lsb(), f) == -1);
    CHECK(to_bits(-1, f) == 0xffffu);
    CHECK(to_bits(to_raw(-2.0, f), f) == 0x8000u);
    CHECK(to_bits(to_raw(f.max_value(), f), f) == 0x7fffu);
}
