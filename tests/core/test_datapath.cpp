// The datapath: counted, quantised arithmetic; the wiring helpers; algorithm factories.
#include "model/datapath.h"
#include "model/illumination.h"
#include "model/rotation.h"
#include "model/rotation_angular.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace bumpsim;

TEST_CASE("datapath formats of the paper's 32-bit datapath", "[datapath]") {
    const datapath_formats f = datapath_formats::for_width(32);
    CHECK(f.angle == fixed_format{32, 29, true});
    CHECK(f.value == fixed_format{32, 28, true});
    CHECK(f.ratio == fixed_format{32, 16, true});
}

TEST_CASE("datapath: bit-accurate operations are quantised, float ones exact, all counted", "[datapath]") {
    numeric_config c;
    const table_set tables(c);
    op_counts n;
    datapath dp(tables, n);
    REQUIRE_FALSE(dp.float_mode());
    const fixed_format q{16, 8, true};
    const double third = 1.0 / 3.0;
    CHECK(dp.input(third, q) == quantize(third, q));
    CHECK(dp.add(third, third, q) == quantize(2 * third, q));
    CHECK(dp.sub(third, 1.0, q) == quantize(third - 1.0, q));
    CHECK(dp.mul(third, 3.0, q) == quantize(1.0, q));
    CHECK(dp.mul(100.0, 100.0, q) == q.max_value());  // saturates
    CHECK(dp.div(1.0, 3.0, q) == quantize(third, q));
    CHECK(dp.div(1.0, 0.0, q) == q.max_value());       // a divider saturates on 0
    CHECK(dp.div(-1.0, 0.0, q) == -q.max_value());
    CHECK(dp.div(0.0, 0.0, q) == 0.0);
    CHECK(dp.sqrt(2.0, q) == quantize(std::sqrt(2.0), q));
    CHECK(dp.sqrt(-1.0, q) == 0.0);
    CHECK(dp.read(table_id::sin, 0.1) == tables[table_id::sin].entries()[tables[table_id::sin].index().address_of(0.1)]);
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
    datapath fdp(ft, m);
    REQUIRE(fdp.float_mode());
    CHECK(fdp.input(third, q) == third);
    CHECK(fdp.add(third, third, q) == 2 * third);
    CHECK(fdp.mul(third, 3.0, q) == third * 3.0);
    CHECK(fdp.div(1.0, 3.0, q) == third);
    CHECK(fdp.div(1.0, 0.0, q) == q.max_value());  // no infinity in float mode either
    CHECK(fdp.read(table_id::sin, 0.1) == std::sin(two_pi * 0.1));

    op_counts sum = n;
    sum += m;
    CHECK(sum.adds == n.adds + m.adds);
    CHECK(sum.table_accesses() == 2u);
    CHECK_FALSE(sum == n);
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

TEST_CASE("factories know their names and reject others", "[datapath]") {
    const numeric_config c;
    CHECK(rotation_algorithm_names() == std::vector<std::string>{"paper", "exact-angular", "cartesian", "reference"});
    for (const std::string& name : rotation_algorithm_names()) CHECK(make_rotation(name, c)->name() == name);
    CHECK_THROWS_AS(make_rotation("sgi", c), std::invalid_argument);
    CHECK(illumination_algorithm_names() == std::vector<std::string>{"paper", "kim", "cartesian", "reference"});
    for (const std::string& name : illumination_algorithm_names())
        CHECK(make_illumination(name, c, phong_params{})->name() == name);
    CHECK_THROWS_AS(make_illumination("gouraud", c, phong_params{}), std::invalid_argument);
    // the references always compute in double, whatever the configuration says
    CHECK(make_rotation("reference", c)->tables().config().float_mode);
    CHECK(make_illumination("reference", c, phong_params{})->tables().config().float_mode);
}
