// ROM tables: contents, reading between grid points, addressing, counters, float mode.
#include "table_specs.h"
#include "model/errors.h"
#include "tables/table_set.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <utility>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <thread>
#include <vector>
#include <array>
#include <memory>

using namespace bumpsim;
using testing::spec_of;

namespace {

// Light tables with non-default parameters, so that the tests see them used.
const phong_params test_phong{1.0, 0.9, 0.15, 0.55, 0.3, 20.0};

numeric_config table_config(int index_bits, int entry_bits) {
    numeric_config c;
    c.index_bits = index_bits;
    c.entry_bits = entry_bits;
    return c;
}

// Half the distance between the grid point an input rounds to and its neighbour on the
// input's side: the farthest an input can be from the grid value it reads.
double half_cell(const index_map& m, double x) {
    switch (m.type) {
        case index_map::kind::periodic: return 0.5 / m.size();
        case index_map::kind::linear: return 0.5 * (m.hi - m.lo) / (m.size() - 1);
        case index_map::kind::minifloat: {
            const int mant_bits = m.bits - m.exp_bits;
            const double a = std::fabs(x);
            const int e = a < std::ldexp(1.0, m.emin) ? m.emin : std::ilogb(a);
            return 0.5 * std::ldexp(1.0, e - mant_bits);
        }
    }
    return 0.0;
}

// The input a minifloat map saturates above: its top grid value plus half its last step.
double minifloat_top(const index_map& m) {
    const double top = m.grid_value(m.size() - 1);
    return top + half_cell(m, top);
}

// Records a failed value check (see failure_log).
void note(testing::failure_log& log, const char* what, double x, double got, double want, double bound) {
    log.check(false, [&] {
        return testing::format("%s: x = %.17g got %.17g want %.17g (bound %.3g)", what, x, got, want, bound);
    });
}

const int index_widths[] = {6, 7, 8, 9, 10, 11, 12, 13, 14};

}  // namespace

TEST_CASE("table names and formats", "[tables]") {
    const table_set t(table_config(10, 16), test_phong);
    std::set<std::string> names;
    for (table_id id : testing::all_table_ids()) {
        CAPTURE(table_name(id));
        CHECK(t[id].name() == table_name(id));
        names.insert(t[id].name());
        CHECK(t[id].entry_format().bits == 16);
        CHECK(t[id].entry_format().is_signed == spec_of(id, 16, test_phong).is_signed);
        CHECK_FALSE(t[id].function().empty());
        CHECK_FALSE(t[id].domain().empty());
        CHECK_FALSE(t[id].index().describe().empty());
        CHECK(t[id].entries().size() == 1024u);
    }
    CHECK(names.size() == static_cast<std::size_t>(table_count));
    CHECK(testing::reciprocal_saturation(16) == 128.0);
    CHECK(testing::reciprocal_saturation(24) == 2048.0);
}

TEST_CASE("every entry is its function at the grid value, to half an LSB", "[tables]") {
    for (int entry_bits : {16, 24})
        for (int bits : index_widths) {
            const table_set t(table_config(bits, entry_bits), test_phong);
            for (table_id id : testing::all_table_ids()) {
                const lookup_table& table = t[id];
                const testing::table_spec s = spec_of(id, entry_bits, test_phong);
                const double half_lsb = table.entry_format().lsb() / 2;
                testing::failure_log bad;
                for (uint32_t a = 0; a < table.index().size(); ++a) {
                    const double g = table.index().grid_value(a);
                    const double want = s.f(g);
                    const double got = table.entries()[a];
                    if (s.saturates && std::fabs(want) >= s.limit) {
                        if (got != want) note(bad, "saturated entry", g, got, want, 0.0);  // exactly +-limit
                    } else {
                        const double bound = half_lsb + 1e-13 * std::max(1.0, std::fabs(want));
                        if (!(std::fabs(got - want) <= bound)) note(bad, "entry", g, got, want, bound);
                    }
                    if (quantize(got, table.entry_format()) != got) note(bad, "entry not in format", g, got, got, 0);
                }
                CAPTURE(table_name(id), bits, entry_bits, bad.first);
                CHECK(bad.count == 0);
            }
        }
}

// Reading x returns the entry of the nearest grid value g, so the error is at most half an
// LSB (the entry) plus max|f'| on [x, g] times |x - g|, and |x - g| is at most half a cell.
// The slope bound of each table is stated in table_specs.cpp. Where [x, g] holds a singular
// point of f' (asin at +-1, T_prop at 1, a pole of 1/sin or 1/cos) only the
// half-cell distance is checked: there the value jumps or is infinitely steep by nature.
TEST_CASE("reading between grid points: half an LSB plus slope times half a cell", "[tables]") {
    testing::sample_generator g(7);
    for (int entry_bits : {16, 24})
        for (int bits : index_widths) {
            const table_set t(table_config(bits, entry_bits), test_phong);
            for (table_id id : testing::all_table_ids()) {
                const lookup_table& table = t[id];
                const index_map& m = table.index();
                const testing::table_spec s = spec_of(id, entry_bits, test_phong);
                const double half_lsb = table.entry_format().lsb() / 2;
                testing::failure_log bad;
                int singular = 0;
                double worst_ratio = 0.0;
                const int samples = 20000;
                for (int i = 0; i < samples; ++i) {
                    // minifloat domains are sampled log-uniformly in magnitude, the others uniformly
                    double x = g.uniform(s.lo, s.hi);
                    if (m.type == index_map::kind::minifloat)
                        x = std::copysign(m.hi * std::exp2(g.uniform(-24.0, 0.0)), x);
                    const uint32_t a = m.address_of(x);
                    double gv = m.grid_value(a);
                    double xv = x;  // the input as the map sees it
                    if (m.type == index_map::kind::periodic) gv += std::round(x - gv);
                    if (m.type == index_map::kind::minifloat) xv = std::fabs(x);
                    const double dist = std::fabs(xv - gv);
                    const bool top_saturated = m.type == index_map::kind::minifloat && xv >= minifloat_top(m);
                    if (top_saturated) {
                        if (a != m.size() - 1) note(bad, "top saturation", x, a, m.size() - 1, 0);
                    } else if (!(dist <= half_cell(m, xv) * (1 + 1e-12))) {
                        note(bad, "distance to grid", x, gv, xv, half_cell(m, xv));
                    }
                    const double slope = s.max_slope(std::min(xv, gv), std::max(xv, gv));
                    if (std::isinf(slope)) {
                        ++singular;
                        continue;
                    }
                    const double got = table.read(x), want = s.f(x);
                    const double bound = half_lsb + slope * dist + 1e-13 * std::max(1.0, std::fabs(want));
                    worst_ratio = std::max(worst_ratio, std::fabs(got - want) / bound);
                    if (!(std::fabs(got - want) <= bound)) note(bad, "value", x, got, want, bound);
                }
                CAPTURE(table_name(id), bits, entry_bits, bad.first, singular);
                CHECK(bad.count == 0);
                CHECK(singular < samples / 20);  // the singular cells are few
                if (testing::verbose() && bits == 10 && entry_bits == 16)
                    std::printf("table %-8s 10-bit: worst error / bound = %.3f, singular samples %d\n",
                                table_name(id), worst_ratio, singular);
            }
        }
}

TEST_CASE("inputs outside a table's domain read its end entries", "[tables]") {
    const table_set t(table_config(10, 16), test_phong);
    auto front = [&](table_id id) { return t[id].entries().front(); };
    auto back = [&](table_id id) { return t[id].entries().back(); };
    CHECK(t[table_id::asin].read(1.5) == back(table_id::asin));
    CHECK(t[table_id::asin].read(-1.5) == front(table_id::asin));
    CHECK(t[table_id::tprop].read(3.0) == back(table_id::tprop));
    CHECK(t[table_id::atan].read(1e9) == back(table_id::atan));
    CHECK(t[table_id::atan].read(std::numeric_limits<double>::infinity()) == back(table_id::atan));
    CHECK(t[table_id::atan].read(std::numeric_limits<double>::quiet_NaN()) == back(table_id::atan));
    CHECK(t[table_id::atan].read(-3.0) == t[table_id::atan].read(3.0));  // atan of |x|
    CHECK(t[table_id::recip].read(0.5) == front(table_id::recip));       // 1 / m, m clamped to [1, 2]
    CHECK(t[table_id::recip].read(9.0) == back(table_id::recip));
    CHECK(t[table_id::atan_octant].read(-1.0) == 0.0);
    CHECK(t[table_id::atan_octant].read(5.0) == back(table_id::atan_octant));
    CHECK(t[table_id::rsin].read(0.0) == 128.0);                         // saturated, not infinite
    CHECK(t[table_id::rcos].read(0.25) == 128.0);
    CHECK(t[table_id::rcos].read(0.75) == -128.0);
    CHECK(t[table_id::diffuse].read(-7.0) == front(table_id::diffuse));
    CHECK(t[table_id::specular].read(7.0) == back(table_id::specular));
    // periodic tables wrap: one turn further reads the same entry
    for (double x : {0.1, 0.3, 0.77})
        for (table_id id : {table_id::sin, table_id::cos, table_id::rsin, table_id::rcos}) {
            CHECK(t[id].read(x + 1.0) == t[id].read(x));
            CHECK(t[id].read(x - 3.0) == t[id].read(x));
        }
}

TEST_CASE("index maps: address_of(grid_value(a)) == a for every address", "[tables]") {
    std::vector<index_map> maps;
    for (int bits = 4; bits <= 16; ++bits) {
        maps.push_back(index_map::periodic(bits));
        maps.push_back(index_map::linear(bits, -1.0, 1.0));
        maps.push_back(index_map::linear(bits, 0.0, 1.0));
        maps.push_back(index_map::minifloat(bits, 2.0));
        maps.push_back(index_map::minifloat(bits, 512.0));
    }
    for (int bits : index_widths) {  // and the maps the tables actually use
        const table_set t(table_config(bits, 16), test_phong);
        for (table_id id : testing::all_table_ids()) maps.push_back(t[id].index());
    }
    for (const index_map& m : maps) {
        CAPTURE(m.describe());
        int wrong = 0, not_increasing = 0;
        for (uint32_t a = 0; a < m.size(); ++a) {
            if (m.address_of(m.grid_value(a)) != a) ++wrong;
            if (a > 0 && !(m.grid_value(a) > m.grid_value(a - 1))) ++not_increasing;
        }
        CHECK(wrong == 0);
        CHECK(not_increasing == 0);
        CHECK(m.grid_value(0) == (m.type == index_map::kind::linear ? m.lo : 0.0));
        if (m.type == index_map::kind::linear) CHECK(m.grid_value(m.size() - 1) == Approx(m.hi));
        if (m.type == index_map::kind::minifloat) {
            CHECK(m.grid_value(m.size() - 1) < m.hi);
            CHECK(m.grid_value(m.size() - 1) > m.hi / 2);  // the top octave is used
        }
    }
}

TEST_CASE("access counters are each table set's own, kept without building the table, and reset", "[tables]") {
    const numeric_config c = table_config(8, 16);
    table_set t(c, test_phong), other(c, test_phong);
    t.record_accesses(table_id::sin, 37);
    t.record_accesses(table_id::sin, 5);
    CHECK(t.accesses(table_id::sin) == 42u);
    CHECK_FALSE(t.built(table_id::sin));  // counting builds nothing
    CHECK(t.accesses(table_id::cos) == 0u);
    (void)t[table_id::sin].read(0.3);  // reading the ROM is not what counts: the units record their reads
    (void)t[table_id::sin].exact(0.3);
    CHECK(t.accesses(table_id::sin) == 42u);
    // a set of the same widths reads the same table and keeps its own counts
    CHECK(&other[table_id::sin] == &t[table_id::sin]);
    CHECK(other.accesses(table_id::sin) == 0u);
    other.record_accesses(table_id::sin, 3);
    CHECK(t.accesses(table_id::sin) == 42u);
    t.reset_accesses();
    CHECK(t.accesses(table_id::sin) == 0u);
    CHECK(other.accesses(table_id::sin) == 3u);
}

TEST_CASE("a table is built when first read, with the same entries in any order", "[tables]") {
    const numeric_config c = table_config(10, 16);
    std::vector<std::vector<int64_t>> codes(table_count);
    std::vector<std::vector<double>> entries(table_count);
    {
        const table_set early(c, test_phong);  // built in id order
        for (int i = 0; i < table_count; ++i) {
            codes[i] = early[static_cast<table_id>(i)].codes();
            entries[i] = early[static_cast<table_id>(i)].entries();
        }
    }
    // no set holds them now: `late` builds them anew, in reverse order, cos read before the others exist
    table_set late(c, test_phong);
    for (int i = 0; i < table_count; ++i) CHECK_FALSE(late.built(static_cast<table_id>(i)));
    late.reset_accesses();  // builds nothing
    CHECK_FALSE(late.built(table_id::cos));
    (void)late[table_id::cos];
    CHECK(late.built(table_id::cos));
    CHECK_FALSE(late.built(table_id::sin));
    for (int i = table_count - 1; i >= 0; --i) {
        const table_id id = static_cast<table_id>(i);
        INFO(table_name(id));
        CHECK(late[id].codes() == codes[i]);
        CHECK(late[id].entries() == entries[i]);
        CHECK(late.built(id));
    }
}

TEST_CASE("table sets share the tables whose entries are the same, and only those", "[tables]") {
    const numeric_config c10 = table_config(10, 16), c12 = table_config(12, 16);
    numeric_config float_mode = c10;
    float_mode.float_mode = true;
    phong_params shinier = test_phong;
    shinier.shininess = 40.0;
    // Ia ka is what the diffuse table depends on, not Ia and ka apart: swapped, the same product
    phong_params swapped = test_phong;
    std::swap(swapped.ambient_intensity, swapped.ka);
    const table_set a(c10, test_phong), b(c10, test_phong), wider(c12, test_phong), f(float_mode, test_phong),
        other_material(c10, shinier), positive(c10, test_phong, light_table_range::positive),
        narrower_entries(table_config(10, 12), test_phong), same_product(c10, swapped);
    for (int i = 0; i < table_count; ++i) {
        const table_id id = static_cast<table_id>(i);
        INFO(table_name(id));
        CHECK(&a[id] == &b[id]);
        CHECK(&a[id] == &f[id]);  // the same ROM: float mode reads its exact function
        CHECK(&a[id] != &wider[id]);
        CHECK(wider[id].codes().size() == 4 * a[id].codes().size());
        const bool light = id == table_id::diffuse || id == table_id::specular;
        CHECK((&a[id] == &positive[id]) == !light);
        // the diffuse table does not depend on the shininess; the specular one does
        CHECK((&a[id] == &other_material[id]) == (id != table_id::specular));
        CHECK(&a[id] != &narrower_entries[id]);  // the entry format is part of the key
        CHECK(&a[id] == &same_product[id]);
    }
    CHECK(other_material[table_id::specular].codes() != a[table_id::specular].codes());
}

TEST_CASE("threads reading the same tables at once get one table each, built once", "[tables]") {
    const numeric_config c = table_config(12, 16);
    constexpr int threads = 4;
    std::vector<std::unique_ptr<table_set>> sets;
    for (int t = 0; t < threads; ++t) sets.push_back(std::make_unique<table_set>(c, test_phong));
    std::vector<std::array<const lookup_table*, table_count>> seen(threads);
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t)
        workers.emplace_back([&, t] {
            for (int k = 0; k < table_count; ++k) {
                const int i = (k + 3 * t) % table_count;  // each thread in another order
                seen[t][i] = &(*sets[t])[static_cast<table_id>(i)];
            }
        });
    for (std::thread& w : workers) w.join();
    const table_set alone(table_config(12, 16), test_phong);
    for (int i = 0; i < table_count; ++i) {
        INFO(table_name(static_cast<table_id>(i)));
        for (int t = 1; t < threads; ++t) CHECK(seen[t][i] == seen[0][i]);
        CHECK(seen[0][i] == &alone[static_cast<table_id>(i)]);
    }
}

TEST_CASE("float mode: exact is the exact function", "[tables]") {
    numeric_config c;
    c.float_mode = true;
    const table_set t(c, test_phong);
    testing::sample_generator g(8);
    for (table_id id : testing::all_table_ids()) {
        const testing::table_spec s = spec_of(id, c.entry_bits, test_phong);
        testing::failure_log bad;
        for (int i = 0; i < 20000; ++i) {
            const double x = g.uniform(s.lo, s.hi);
            const double got = t[id].exact(x), want = s.exact(x);
            const double bound = 1e-14 * std::max(1.0, std::fabs(want));
            if (!(std::fabs(got - want) <= bound)) note(bad, "exact", x, got, want, bound);
        }
        CAPTURE(table_name(id), bad.first);
        CHECK(bad.count == 0);
    }
    // exact reciprocals stay finite on their poles (float mode never divides by zero)
    for (double x : {0.0, 0.25, 0.5, 0.75}) {
        CHECK(std::isfinite(t[table_id::rsin].exact(x)));
        CHECK(std::isfinite(t[table_id::rcos].exact(x)));
    }
    CHECK(t[table_id::rsin].exact(0.0) == 1e15);
    CHECK(t[table_id::rsin].exact(1e-6) == Approx(1.0 / std::sin(two_pi * 1e-6)).epsilon(1e-14));
}

TEST_CASE("light tables can have their own width, configs are validated", "[tables]") {
    numeric_config c = table_config(12, 16);
    c.light_index_bits = 8;
    const table_set t(c, test_phong);
    CHECK(t[table_id::sin].index().size() == 4096u);
    CHECK(t[table_id::diffuse].index().size() == 256u);
    CHECK(t[table_id::specular].index().size() == 256u);
    const std::pair<int, int> bad_values[] = {{0, 3}, {0, 17}, {1, 7}, {1, 33}, {2, 2}, {3, 15}, {3, 33}};
    for (auto [field, value] : bad_values) {
        numeric_config bad;
        (field == 0 ? bad.index_bits : field == 1 ? bad.entry_bits : field == 2 ? bad.light_index_bits : bad.datapath_bits) = value;
        CAPTURE(field, value);
        CHECK_THROWS_AS(bad.validate(), bumpsim::model_bug);
        CHECK_THROWS_AS(table_set(bad), bumpsim::model_bug);
    }
    CHECK(numeric_config{}.describe() == "10-bit tables, 16-bit entries, 32-bit datapath");
    numeric_config f;
    f.float_mode = true;
    CHECK(f.describe() == "float");
}

// Bit-accurate reads address the ROM from the word's bits (integer operations); the double
// address_of is the specification. Both must agree on every word: random words of the binary
// points the datapath produces (and a few far outside the tables' domains), every table.
TEST_CASE("index maps: the integer address of a word equals the address of its value", "[tables]") {
    testing::sample_generator g(17);
    for (int bits : {4, 6, 8, 10, 12, 14, 16}) {
        const table_set t(table_config(bits, 16), test_phong);
        for (table_id id : testing::all_table_ids()) {
            const index_map& m = t[id].index();
            CAPTURE(m.describe());
            int wrong = 0;
            for (int frac : {7, 14, 16, 17, 18, 28, 29, 30, 40}) {
                for (int i = 0; i < 4000; ++i) {
                    // words of up to 32 bits (the datapath's), magnitudes from far below one
                    // address LSB to far above the domain
                    const int width = static_cast<int>(g.uniform(0.0, 31.99));
                    const fixed_word w{static_cast<int64_t>(std::ldexp(g.uniform(-1.0, 1.0), width)), frac};
                    if (m.address_of(w) != m.address_of(value_of(w))) ++wrong;
                }
                for (int64_t raw : {int64_t{0}, int64_t{1}, int64_t{-1}, int64_t{1} << 20, -(int64_t{1} << 20)}) {
                    const fixed_word w{raw, frac};
                    if (m.address_of(w) != m.address_of(value_of(w))) ++wrong;
                }
            }
            // every grid point and the midpoints between grid points (the ties), as words, where
            // the grid is dyadic (periodic, minifloat)
            for (uint32_t a = 0; m.type != index_map::kind::linear && a + 1 < m.size(); ++a) {
                const double mid = 0.5 * (m.grid_value(a) + m.grid_value(a + 1));
                for (double x : {m.grid_value(a), mid, -mid}) {
                    const fixed_word w = exact_word(x);
                    if (w.frac >= 0 && w.frac <= 60 && m.address_of(w) != m.address_of(x)) ++wrong;
                }
            }
            CHECK(wrong == 0);
        }
    }
}

TEST_CASE("light tables over [0, 1]: half the step, every negative dot product reads the entry at 0",
          "[tables][light]") {
    const numeric_config c = table_config(10, 16);
    const table_set whole(c, test_phong), positive(c, test_phong, light_table_range::positive);
    for (table_id id : {table_id::diffuse, table_id::specular}) {
        INFO(table_name(id));
        const lookup_table& w = whole[id];
        const lookup_table& p = positive[id];
        CHECK(p.entries().size() == w.entries().size());  // the same ROM
        const size_t n = p.entries().size();
        // Below 0 max(0, x) is constant: the saturating address gives the entry at 0.
        for (double x : {-1.0, -0.5, -1e-9})
            CHECK(p.entries()[p.index().address_of(x)] == p.entries()[p.index().address_of(0.0)]);
        CHECK(p.entries()[p.index().address_of(-0.7)] == w.entries()[w.index().address_of(-0.7)]);
        // On [0, 1] the grid is twice as fine: the worst error against the function halves (or better).
        double worst_whole = 0, worst_positive = 0;
        for (int k = 0; k <= 20000; ++k) {
            const double x = k / 20000.0;
            const double exact = w.evaluate(x);
            worst_whole = std::max(worst_whole, std::fabs(w.entries()[w.index().address_of(x)] - exact));
            worst_positive = std::max(worst_positive, std::fabs(p.entries()[p.index().address_of(x)] - exact));
        }
        CHECK(worst_positive < 0.6 * worst_whole);
        CHECK(n == 1024);
    }
}
