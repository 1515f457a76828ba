// The datapath: counted, quantised arithmetic; the wiring helpers; algorithm factories.
#include "model/datapath.h"
#include "model/errors.h"
#include "model/illumination.h"
#include "model/rotation.h"
#include "model/rotation_angular.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

using namespace bumpsim;

TEST_CASE("datapath formats of the paper's 32-bit datapath", "[datapath]") {
    const datapath_formats f = datapath_formats::for_width(32);
    CHECK(f.angle == fixed_format{32, 29, true});
    CHECK(f.value == fixed_format{32, 28, true});
    CHECK(f.ratio == fixed_format{32, 16, true});
}

TEST_CASE("datapath: bit-accurate operations are quantised, float ones exact, counted when asked", "[datapath]") {
    numeric_config c;
    const table_set tables(c);
    op_counts n;
    basic_datapath<fixed_arith, count_each_op> dp(tables, {&n});
    const fixed_format q{16, 8, true};
    const double third = 1.0 / 3.0;
    const fixed_word t = dp.input(third, q);
    CHECK(value_of(t) == quantize(third, q));
    CHECK(value_of(dp.add(t, t, q)) == quantize(2 * value_of(t), q));
    CHECK(value_of(dp.sub(t, dp.constant(1.0, q), q)) == quantize(value_of(t) - 1.0, q));
    CHECK(value_of(dp.mul(t, dp.constant(3.0, q), q)) == quantize(3 * value_of(t), q));
    CHECK(value_of(dp.mul(dp.constant(100.0, {16, 0, true}), dp.constant(100.0, {16, 0, true}), q)) ==
          q.max_value());  // saturates
    CHECK(value_of(dp.div(dp.constant(1.0, q), dp.constant(3.0, q), q)) == quantize(third, q));
    CHECK(value_of(dp.div(dp.constant(1.0, q), dp.constant(0.0, q), q)) == q.max_value());  // a divider saturates on 0
    CHECK(value_of(dp.div(dp.constant(-1.0, q), dp.constant(0.0, q), q)) == -q.max_value());
    CHECK(value_of(dp.div(dp.constant(0.0, q), dp.constant(0.0, q), q)) == 0.0);
    CHECK(value_of(dp.sqrt(dp.constant(2.0, q), q)) == quantize(std::sqrt(2.0), q));
    CHECK(value_of(dp.sqrt(dp.constant(-1.0, q), q)) == 0.0);
    const fixed_word x = dp.input(0.1, dp.formats().angle);
    CHECK(value_of(dp.read(table_id::sin, x)) ==
          tables[table_id::sin].entries()[tables[table_id::sin].index().address_of(value_of(x))]);
    CHECK(value_of(dp.exactly(0.375)) == 0.375);
    CHECK(n.adds == 2u);
    CHECK(n.multiplies == 2u);
    CHECK(n.divides == 4u);
    CHECK(n.square_roots == 2u);
    CHECK(n.table_reads[static_cast<int>(table_id::sin)] == 1u);
    CHECK(n.table_accesses() == 1u);

    numeric_config fc;
    fc.float_mode = true;
    const table_set ft(fc);
    op_counts m;
    basic_datapath<float_arith, count_each_op> fdp(ft, {&m});
    CHECK(fdp.input(third, q) == third);
    CHECK(fdp.add(third, third, q) == 2 * third);
    CHECK(fdp.mul(third, 3.0, q) == third * 3.0);
    CHECK(fdp.div(1.0, 3.0, q) == third);
    CHECK(fdp.div(1.0, 0.0, q) == q.max_value());  // no infinity in float mode either
    CHECK(fdp.read(table_id::sin, 0.1) == std::sin(two_pi * 0.1));

    // the uncounted policy computes the same and counts nothing
    basic_datapath<fixed_arith> quiet(tables);
    CHECK(value_of(quiet.mul(t, t, q)) == value_of(dp.mul(t, t, q)));

    op_counts sum = n;
    sum += m;
    CHECK(sum.adds == n.adds + m.adds);
    CHECK(sum.table_accesses() == 2u);
    CHECK_FALSE(sum == n);
}

TEST_CASE("constant formats: the paper's datapath gives the words of the run-time one", "[datapath]") {
    // fixed_arith_paper_formats takes the formats as constants; every operation and read must
    // give the word fixed_arith gives, on every format the algorithms combine (whole
    // algorithms: tests/core/test_counts.cpp compares results with the counting path, which
    // runs fixed_arith).
    for (int index_bits : {6, 10, 14}) {
        numeric_config c;
        c.index_bits = index_bits;
        CAPTURE(index_bits);
        const table_set tables(c);
        REQUIRE(fixed_arith_paper_formats::fits(tables));
        basic_datapath<fixed_arith> runtime(tables);
        basic_datapath<fixed_arith_paper_formats> constant(tables);
        const datapath_formats& f = runtime.formats();
        CHECK(constant.formats().angle == f.angle);
        CHECK(constant.formats().value == f.value);
        CHECK(constant.formats().ratio == f.ratio);
        const fixed_format formats[] = {f.angle, f.value, f.ratio};
        testing::sample_generator g(23 + index_bits);
        int wrong = 0, checked = 0;
        auto same = [&](fixed_word a, fixed_word b) {
            ++checked;
            if (a.raw != b.raw || a.frac != b.frac) ++wrong;
        };
        for (int i = 0; i < 20000; ++i) {
            const fixed_format& fa = formats[i % 3];
            const fixed_format& fb = formats[(i / 3) % 3];
            const fixed_format& fr = formats[(i / 9) % 3];
            const double range = i % 7 == 0 ? 40000.0 : 4.5;  // saturating operands too
            const fixed_word a = runtime.input(g.uniform(-range, range), fa);
            const fixed_word b = runtime.input(g.uniform(-range, range), fb);
            same(constant.add(a, b, fr), runtime.add(a, b, fr));
            same(constant.sub(a, b, fr), runtime.sub(a, b, fr));
            same(constant.mul(a, b, fr), runtime.mul(a, b, fr));
            same(constant.input(value_of(a), fr), runtime.input(value_of(a), fr));
            for (int t = 0; t < table_count; ++t) {
                const auto id = static_cast<table_id>(t);
                same(constant.read(id, a), runtime.read(id, a));
                same(constant.read(id, b), runtime.read(id, b));
            }
            const auto [s1, c1] = constant.read_pair(table_id::sin, table_id::cos, a);
            const auto [s2, c2] = runtime.read_pair(table_id::sin, table_id::cos, a);
            same(s1, s2);
            same(c1, c2);
        }
        CHECK(checked > 20000 * 28);
        CHECK(wrong == 0);
    }
    numeric_config narrow;
    narrow.datapath_bits = 24;
    CHECK_FALSE(fixed_arith_paper_formats::fits(table_set(narrow)));
    numeric_config wide_entries;
    wide_entries.entry_bits = 20;
    CHECK_FALSE(fixed_arith_paper_formats::fits(table_set(wide_entries)));
    // the light tables' entries at the constant point only while the material's maxima are below 2
    phong_params bright;
    bright.light_intensity = 1.9;  // diffuse maximum 0.1 + 1.9 * 0.6 = 1.24: still u16.15
    const table_set still(numeric_config{}, bright);
    CHECK(fixed_arith_paper_formats::fits(still));
    CHECK(still.entry_format(table_id::diffuse) == still[table_id::diffuse].entry_format());
    bright.light_intensity = 4.0;  // diffuse maximum 2.5: u16.14
    const table_set brighter(numeric_config{}, bright);
    CHECK(brighter.entry_format(table_id::diffuse).frac == 14);
    CHECK(brighter.entry_format(table_id::diffuse) == brighter[table_id::diffuse].entry_format());
    CHECK_FALSE(fixed_arith_paper_formats::fits(brighter));
}

TEST_CASE("paired reads: two reads at one address, the same values and counts", "[datapath]") {
    // Bit-accurate: the two ROM words at the word's address.
    numeric_config c;
    const table_set tables(c);
    op_counts n;
    basic_datapath<fixed_arith, count_each_op> dp(tables, {&n});
    testing::sample_generator g(21);
    for (int i = 0; i < 2000; ++i) {
        const fixed_word x = dp.input(g.uniform(-4.0, 4.0), dp.formats().angle);
        const auto [s, co] = dp.read_pair(table_id::sin, table_id::cos, x);
        CHECK(s.raw == tables[table_id::sin].read_word(x).raw);
        CHECK(co.raw == tables[table_id::cos].read_word(x).raw);
    }
    CHECK(n.table_reads[static_cast<int>(table_id::sin)] == 2000u);
    CHECK(n.table_reads[static_cast<int>(table_id::cos)] == 2000u);
    CHECK(n.table_accesses() == 4000u);

    // Float mode: sin and cos (either order) and 1/sin and 1/cos come from one sincos; they
    // must be the very doubles of the single reads (glibc's sincos and sin, cos agree), on
    // every angle the datapath can hold (+-4 turns), small ones and the reciprocals' poles.
    numeric_config fc;
    fc.float_mode = true;
    const table_set ft(fc);
    op_counts m;
    basic_datapath<float_arith, count_each_op> fdp(ft, {&m});
    const std::pair<table_id, table_id> pairs[] = {{table_id::sin, table_id::cos},
                                                   {table_id::cos, table_id::sin},
                                                   {table_id::rsin, table_id::rcos},
                                                   {table_id::asin, table_id::tprop}};  // no identity: two reads
    uint64_t differ = 0, reads = 0;
    auto check_at = [&](double x) {
        for (const auto& [a, b] : pairs) {
            const auto [va, vb] = fdp.read_pair(a, b, x);
            const double wa = ft[a].exact(x), wb = ft[b].exact(x);
            if (std::memcmp(&va, &wa, sizeof va) != 0 || std::memcmp(&vb, &wb, sizeof vb) != 0) ++differ;
            reads += 2;
        }
    };
    for (int i = 0; i < 1000000; ++i) check_at(g.uniform(-4.0, 4.0));
    for (int e = 1; e < 60; ++e) {
        check_at(std::ldexp(1.0, -e));
        check_at(-std::ldexp(3.0, -e));
    }
    for (double x : {0.0, 0.25, 0.5, 0.75, 1.0, -0.25}) check_at(x);
    CHECK(differ == 0u);
    CHECK(m.table_accesses() == reads);
    CHECK(m.table_reads[static_cast<int>(table_id::rcos)] == reads / 8);
}

TEST_CASE("wiring on words equals wiring on their values", "[datapath]") {
    for (int64_t raw : {-5000000000LL, -536870912LL, -1LL, 0LL, 1LL, 268435456LL, 536870911LL, 536870912LL, 4000000000LL}) {
        const fixed_word w{raw, 29};
        CAPTURE(raw);
        CHECK(value_of(wrap_signed_turns(w)) == wrap_signed_turns(value_of(w)));
        CHECK(value_of(wrap_unsigned_turns(w)) == wrap_unsigned_turns(value_of(w)));
        CHECK(value_of(half(w)) == half(value_of(w)));
        CHECK(value_of(negate_if(true, w)) == -value_of(w));
        CHECK(value_of(magnitude(w)) == std::fabs(value_of(w)));
        CHECK(value_of(offset(w, 0.5)) == value_of(w) + 0.5);
        if (raw > 0) {
            const auto words = normalise(w, fixed_word{raw / 3, 29});
            const auto values = normalise(value_of(w), value_of(fixed_word{raw / 3, 29}));
            CHECK(value_of(words.m) == values.m);
            CHECK(value_of(words.shifted) == values.shifted);
        }
    }
}

TEST_CASE("input_angles: the words of wrap, clamp and to_word, in range or not", "[datapath]") {
    // the general form every angle took before the in-range one (fixed_arith, the datapath of
    // constant formats, and float mode)
    numeric_config c;
    const table_set tables(c);
    numeric_config fc;
    fc.float_mode = true;
    const table_set float_tables(fc);
    basic_datapath<fixed_arith> runtime(tables);
    basic_datapath<fixed_arith_paper_formats> constant(tables);
    basic_datapath<float_arith> exact(float_tables);
    const fixed_format& f = runtime.formats().angle;
    auto general = [&](const polar& p) {
        return std::pair<fixed_word, fixed_word>{to_word(radians_to_turns(wrap_phi(p.phi)), f),
                                                 to_word(radians_to_turns(std::clamp(p.theta, 0.0, pi)), f)};
    };
    testing::sample_generator g(31);
    std::vector<polar> ps{{0.0, 0.0}, {-0.0, -0.0}, {testing::phi_just_below_two_pi(), pi}, {two_pi, pi + 1e-15},
                          {-1e-300, -1e-300}, {7.0, 4.0}, {-7.0, -4.0}, {1e-320, 1e-320}};
    for (int i = 0; i < 100000; ++i) {
        const polar q = g.sphere_point();
        ps.push_back(q);
        ps.push_back({g.uniform(-20.0, 20.0), g.uniform(-1.0, 4.5)});  // out of range too
        // a unit's output: a word's turns times 2 pi
        const fixed_word w{static_cast<int64_t>(g.next_u64() % (uint64_t{1} << f.frac)), f.frac};
        ps.push_back({turns_to_radians(value_of(w)), turns_to_radians(value_of(w)) / 2.0});
    }
    int wrong = 0;
    for (const polar& p : ps) {
        const auto [phi, theta] = general(p);
        const polar_words<fixed_word> a = input_angles(runtime, p), b = input_angles(constant, p);
        wrong += a.phi.raw != phi.raw || a.phi.frac != phi.frac || a.theta.raw != theta.raw || a.theta.frac != theta.frac;
        wrong += b.phi.raw != phi.raw || b.phi.frac != phi.frac || b.theta.raw != theta.raw || b.theta.frac != theta.frac;
        const polar_words<double> e = input_angles(exact, p);
        const double phi_turns = radians_to_turns(wrap_phi(p.phi)), theta_turns = radians_to_turns(std::clamp(p.theta, 0.0, pi));
        wrong += std::memcmp(&e.phi, &phi_turns, sizeof phi_turns) != 0 || std::memcmp(&e.theta, &theta_turns, sizeof theta_turns) != 0;
    }
    CHECK(ps.size() > 300000);
    CHECK(wrong == 0);
    // a NaN reaching the datapath is a model bug, in range test or not
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(input_angles(runtime, polar{nan, 0.5}), model_bug);
    CHECK_THROWS_AS(input_angles(constant, polar{0.5, nan}), model_bug);
}

TEST_CASE("turn wrapping", "[datapath]") {
    CHECK(wrap_signed_turns(0.5) == -0.5);
    CHECK(wrap_signed_turns(-0.5) == -0.5);
    CHECK(wrap_signed_turns(0.75) == -0.25);
    CHECK(wrap_signed_turns(-1.25) == -0.25);
    CHECK(wrap_unsigned_turns(-0.25) == 0.75);
    CHECK(wrap_unsigned_turns(1.0) == 0.0);
    CHECK(wrap_unsigned_turns(3.5) == 0.5);
    const double w = wrap_unsigned_turns(-1e-300);  // rounds to 1.0 in double: must be 0
    CHECK(w >= 0.0);
    CHECK(w < 1.0);
}

TEST_CASE("quadrant_phi is atan2 from |atan| and two sign bits", "[datapath]") {
    for (double y : {-2.0, -0.5, 0.5, 2.0})
        for (double x : {-3.0, -0.25, 0.25, 3.0}) {
            const double mag = std::atan(std::fabs(y / x)) / two_pi;
            const double want = radians_to_turns(wrap_phi(std::atan2(y, x)));
            CAPTURE(y, x);
            CHECK(quadrant_phi(mag, y < 0, x < 0) == Approx(want).margin(1e-15));
        }
    CHECK(quadrant_phi(0.0, false, false) == 0.0);
    CHECK(quadrant_phi(0.0, false, true) == 0.5);
    CHECK(quadrant_phi(0.25, true, false) == 0.75);
}

TEST_CASE("to_8bit rounds and clamps", "[illumination]") {
    CHECK(to_8bit(0.0) == 0);
    CHECK(to_8bit(1.0) == 255);
    CHECK(to_8bit(0.5) == 128);  // 127.5 rounds up
    CHECK(to_8bit(2.0) == 255);
    CHECK(to_8bit(-0.1) == 0);
    CHECK(to_8bit(std::numeric_limits<double>::quiet_NaN()) == 0);
    CHECK(to_8bit(1.0 / 255.0 * 0.49) == 0);
    CHECK(to_8bit(1.0 / 255.0 * 0.51) == 1);
}

TEST_CASE("to_8bit is floor(clamp(I, 0, 1) * 255 + 0.5), at every level's tie and its neighbours", "[illumination]") {
    const auto by_floor = [](double intensity) {
        if (!(intensity > 0.0)) return 0;
        return static_cast<int>(std::floor((intensity < 1.0 ? intensity : 1.0) * 255.0 + 0.5));
    };
    std::vector<double> inputs = {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                                  std::numeric_limits<double>::infinity(), 1e300};
    for (int k = 0; k <= 256; ++k) {
        double x = (k - 0.5) / 255.0;  // a tie
        for (int step = 0; step < 4; ++step) x = std::nextafter(x, 0.0);
        for (int step = 0; step < 9; ++step, x = std::nextafter(x, 2.0)) inputs.push_back(x);
        inputs.push_back(k / 255.0);
    }
    for (int i = 0; i <= 100000; ++i) inputs.push_back(i / 100000.0);
    for (const double x : inputs) REQUIRE(to_8bit(x) == by_floor(x));
}

TEST_CASE("factories know their names and reject others", "[datapath]") {
    const numeric_config c;
    CHECK(rotation_algorithm_names() ==
          std::vector<std::string>{"paper", "exact-angular", "cartesian", "blinn", "texram", "angular-xyz", "reference"});
    for (const std::string& name : rotation_algorithm_names()) CHECK(make_rotation(name, c)->name() == name);
    CHECK_THROWS_AS(make_rotation("sgi", c), bumpsim::model_bug);
    CHECK(illumination_algorithm_names() == std::vector<std::string>{"paper", "kim", "cartesian", "ernst", "truga001",
                                                                     "imem", "visa", "cartesian-positive", "reference"});
    for (const std::string& name : illumination_algorithm_names())
        CHECK(make_illumination(name, c, phong_params{})->name() == name);
    CHECK_THROWS_AS(make_illumination("gouraud", c, phong_params{}), bumpsim::model_bug);
    // the references always compute in double, whatever the configuration says
    CHECK(make_rotation("reference", c)->tables().config().float_mode);
    CHECK(make_illumination("reference", c, phong_params{})->tables().config().float_mode);
}
