// Operation counts per call: the same for every input, and those of sections 5.1 and 5.2.
#include "model/illumination.h"
#include "model/rotation.h"
#include "rotation_support.h"

#include <catch2/catch.hpp>

using namespace bumpsim;
using namespace bumpsim::testing;

namespace {

op_counts expected(uint64_t mul, uint64_t add, std::initializer_list<std::pair<table_id, uint64_t>> reads,
                   uint64_t div = 0, uint64_t sqrt = 0) {
    op_counts c;
    c.multiplies = mul;
    c.adds = add;
    c.divides = div;
    c.square_roots = sqrt;
    for (auto [id, n] : reads) c.table_reads[static_cast<int>(id)] = n;
    return c;
}

std::string describe(const op_counts& c) {
    std::string s = std::to_string(c.multiplies) + " mul, " + std::to_string(c.adds) + " add, " +
                    std::to_string(c.divides) + " div, " + std::to_string(c.square_roots) + " sqrt, reads";
    for (int i = 0; i < table_count; ++i)
        if (c.table_reads[i]) s += std::string(" ") + table_name(static_cast<table_id>(i)) + " " + std::to_string(c.table_reads[i]);
    return s;
}

op_counts difference(const op_counts& after, const op_counts& before) {
    op_counts d;
    d.multiplies = after.multiplies - before.multiplies;
    d.adds = after.adds - before.adds;
    d.divides = after.divides - before.divides;
    d.square_roots = after.square_roots - before.square_roots;
    for (int i = 0; i < table_count; ++i) d.table_reads[i] = after.table_reads[i] - before.table_reads[i];
    return d;
}

// Inputs for the count checks: random ones and every edge case.
std::vector<rotation_input> count_inputs() {
    auto v = random_rotation_inputs(20000, 41);
    const auto edges = adversarial_rotation_inputs();
    v.insert(v.end(), edges.begin(), edges.end());
    return v;
}

// The counts of one call, checked equal for every input; also checks that the tables' own
// access counters agree with the op counts. Returns the per-call counts.
op_counts per_call_counts(rotation_algorithm& r) {
    const auto inputs = count_inputs();
    r.reset_counts();
    op_counts first;
    bool constant = true;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const op_counts before = r.counts();
        (void)r.rotate(inputs[i].a, inputs[i].n);
        const op_counts d = difference(r.counts(), before);
        if (i == 0) first = d;
        if (!(d == first)) {
            constant = false;
            UNSCOPED_INFO("input " << i << ": " << describe(d) << " vs first " << describe(first));
            break;
        }
    }
    CHECK(constant);
    for (int i = 0; i < table_count; ++i)
        CHECK(r.tables().accesses(static_cast<table_id>(i)) == r.counts().table_reads[i]);
    return first;
}

}  // namespace

TEST_CASE("rotation op counts per call (section 5.1)", "[counts]") {
    for (const numeric_config& c : {float_config(), table_config(6), table_config(10), table_config(14)}) {
        CAPTURE(c.describe());
        {
            auto r = make_rotation("paper", c);
            const op_counts want = expected(3, 8, {{table_id::sin, 2}, {table_id::cos, 2}, {table_id::asin, 1},
                                                   {table_id::rsin, 1}, {table_id::rcos, 1}, {table_id::atan, 1},
                                                   {table_id::tprop, 1}});
            const op_counts got = per_call_counts(*r);
            CAPTURE(describe(got));
            CHECK(got == want);
            CHECK(got.table_accesses() == 9u);
        }
        {
            auto r = make_rotation("cartesian", c);
            const op_counts got = per_call_counts(*r);
            CAPTURE(describe(got));
            CHECK(got == expected(12, 8, {}, 3, 1));
        }
        {
            auto r = make_rotation("reference", c);
            CHECK(per_call_counts(*r) == op_counts{});
        }
        {
            // exact-angular: its own counts, whatever they are, the same for every input
            auto r = make_rotation("exact-angular", c);
            const op_counts got = per_call_counts(*r);
            CAPTURE(describe(got));
            CHECK(got.table_accesses() > 0u);
            CHECK(got.divides == 0u);
            CHECK(got.square_roots == 0u);
        }
    }
    // reset_counts clears the op counts and the tables' counters
    auto r = make_rotation("paper", table_config(10));
    (void)r->rotate({1, 1}, {2, 2});
    r->reset_counts();
    CHECK(r->counts() == op_counts{});
    CHECK(r->tables().accesses(table_id::sin) == 0u);
}

namespace {

// Per-shade counts, equal for every input; with or without H.
op_counts per_shade_counts(illumination_algorithm& u, bool with_h) {
    auto inputs = random_shade_inputs(20000, 42);
    const auto edges = adversarial_shade_inputs();
    inputs.insert(inputs.end(), edges.begin(), edges.end());
    u.reset_counts();
    op_counts first;
    bool constant = true;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const op_counts before = u.counts();
        (void)u.shade(inputs[i].l, with_h ? &inputs[i].h : nullptr, inputs[i].n);
        const op_counts d = difference(u.counts(), before);
        if (i == 0) first = d;
        if (!(d == first)) {
            constant = false;
            UNSCOPED_INFO("input " << i << ": " << describe(d) << " vs first " << describe(first));
            break;
        }
    }
    CHECK(constant);
    for (int i = 0; i < table_count; ++i)
        CHECK(u.tables().accesses(static_cast<table_id>(i)) == u.counts().table_reads[i]);
    return first;
}

}  // namespace

// Section 5.2 / E6: the text's 13 adders are reproduced (3 angle adders and 3 value adders
// per dot product, and the final diffuse + specular adder), not Table 1's 11.
TEST_CASE("illumination op counts per shade (section 5.2, E6)", "[counts]") {
    const phong_params ph;
    for (const numeric_config& c : {float_config(), table_config(8), table_config(12)}) {
        CAPTURE(c.describe());
        for (bool printed : {false, true}) {
            illumination_options o;
            o.printed_e8_sign = printed;
            auto u = make_illumination("paper", c, ph, o);
            const op_counts with_h = per_shade_counts(*u, true);
            CAPTURE(describe(with_h));
            CHECK(with_h == expected(2, 13, {{table_id::cos, 6}, {table_id::diffuse, 1}, {table_id::specular, 1}}));
            const op_counts no_h = per_shade_counts(*u, false);
            CAPTURE(describe(no_h));
            CHECK(no_h == expected(1, 6, {{table_id::cos, 3}, {table_id::diffuse, 1}}));
        }
        {
            auto u = make_illumination("kim", c, ph);
            const op_counts got = per_shade_counts(*u, true);
            CAPTURE(describe(got));
            CHECK(got == expected(6, 5, {{table_id::cos, 6}, {table_id::sin, 4}, {table_id::diffuse, 1},
                                         {table_id::specular, 1}}));
        }
        {
            auto u = make_illumination("cartesian", c, ph);
            const op_counts got = per_shade_counts(*u, true);
            CAPTURE(describe(got));
            CHECK(got == expected(6, 5, {{table_id::diffuse, 1}, {table_id::specular, 1}}));
        }
        {
            auto u = make_illumination("reference", c, ph);
            CHECK(per_shade_counts(*u, true) == op_counts{});
        }
    }
}

// Counting costs nothing per operation: each call adds its algorithm's path table. Here the
// table is checked against the operations really performed (the count_each_op policy), call by
// call, on every input, in both modes, and the results are checked to be the same either way.
TEST_CASE("path tables equal the per-operation counts on every input", "[counts]") {
    const auto inputs = count_inputs();
    for (const numeric_config& c : {float_config(), table_config(6), table_config(10), table_config(14)}) {
        CAPTURE(c.describe());
        for (const std::string& name : rotation_algorithm_names()) {
            CAPTURE(name);
            auto r = make_rotation(name, c);
            int wrong_counts = 0, wrong_results = 0;
            for (const auto& in : inputs) {
                op_counts each;
                const polar counted = r->rotate_counting_each_op(in.a, in.n, nullptr, each);
                const polar plain = r->rotate(in.a, in.n);
                if (!(each == r->path_counts())) ++wrong_counts;
                if (!(counted.phi == plain.phi && counted.theta == plain.theta)) ++wrong_results;
            }
            CHECK(wrong_counts == 0);
            CHECK(wrong_results == 0);
        }
        const phong_params ph;
        auto shade_inputs = random_shade_inputs(5000, 43);
        const auto edges = adversarial_shade_inputs();
        shade_inputs.insert(shade_inputs.end(), edges.begin(), edges.end());
        for (const std::string& name : illumination_algorithm_names()) {
            CAPTURE(name);
            auto u = make_illumination(name, c, ph);
            int wrong_counts = 0, wrong_results = 0;
            for (const auto& in : shade_inputs)
                for (bool with_h : {false, true}) {
                    op_counts each;
                    const polar* h = with_h ? &in.h : nullptr;
                    const shade_result counted = u->shade_counting_each_op(in.l, h, in.n, each);
                    const shade_result plain = u->shade(in.l, h, in.n);
                    if (!(each == u->shade_path_counts(with_h))) ++wrong_counts;
                    if (counted.intensity != plain.intensity || counted.n_dot_l != plain.n_dot_l) ++wrong_results;
                    op_counts acc;
                    const double sum = u->accumulate_light_counting_each_op(plain.intensity, plain.intensity, acc);
                    if (!(acc == u->accumulate_path_counts())) ++wrong_counts;
                    if (sum != u->accumulate_light(plain.intensity, plain.intensity)) ++wrong_results;
                }
            CHECK(wrong_counts == 0);
            CHECK(wrong_results == 0);
        }
    }
}

// Calls are tallied per path and folded into the counts when they are read: a batch of calls
// read once counts the same as calls read one by one, and reading again adds nothing.
TEST_CASE("op counts of a batch of calls, read once", "[counts]") {
    const numeric_config c = table_config(10);
    const auto inputs = random_rotation_inputs(300, 44);
    auto r = make_rotation("exact-angular", c);
    for (const auto& in : inputs) (void)r->rotate(in.a, in.n);
    r->count_calls(7);  // rotations computed elsewhere on its behalf
    const op_counts want_rotations = r->path_counts().times(inputs.size() + 7);
    CHECK(r->tables().accesses(table_id::sin) == want_rotations.table_reads[static_cast<int>(table_id::sin)]);
    CHECK(r->counts() == want_rotations);
    CHECK(r->counts() == want_rotations);  // folded once
    for (int i = 0; i < table_count; ++i)
        CHECK(r->tables().accesses(static_cast<table_id>(i)) == want_rotations.table_reads[i]);
    (void)r->rotate(inputs[0].a, inputs[0].n);
    r->reset_counts();  // drops the calls not yet folded too
    CHECK(r->counts() == op_counts{});

    const phong_params ph;
    auto u = make_illumination("paper", c, ph);
    const auto shades = random_shade_inputs(200, 45);
    for (const auto& in : shades) {
        (void)u->shade(in.l, &in.h, in.n);
        (void)u->shade(in.l, nullptr, in.n);
        (void)u->accumulate_light(0.5, 0.25);
    }
    u->count_calls(true, 3, 2);
    op_counts want = u->shade_path_counts(true).times(shades.size() + 3);
    want += u->shade_path_counts(false).times(shades.size());
    want += u->accumulate_path_counts().times(shades.size() + 2);
    CHECK(want.table_accesses() > 0u);
    for (int i = 0; i < table_count; ++i)
        CHECK(u->tables().accesses(static_cast<table_id>(i)) == want.table_reads[i]);
    CHECK(u->counts() == want);
    CHECK(u->counts() == want);
}

// A fragment's L and H rotated about its normal in one call: the results of two rotate() calls
// bit for bit and their counts, for every algorithm and option, in both modes.
TEST_CASE("rotate_pair gives two rotate calls' results and counts", "[counts]") {
    const auto inputs = count_inputs();
    for (const numeric_config& c : {float_config(), table_config(6), table_config(10), table_config(14)}) {
        CAPTURE(c.describe());
        for (const std::string& name : rotation_algorithm_names())
            for (bool printed_e1 : {false, true}) {
                if (printed_e1 && name != "paper") continue;
                CAPTURE(name, printed_e1);
                rotation_options options;
                options.printed_e1_halves = printed_e1;
                auto single = make_rotation(name, c, options), paired = make_rotation(name, c, options);
                int wrong = 0;
                for (size_t i = 0; i < inputs.size(); ++i) {
                    const polar& l = inputs[i].a;
                    const polar& h = inputs[(i * 7 + 3) % inputs.size()].a;
                    const polar& n = inputs[i].n;
                    const polar want_l = single->rotate(l, n), want_h = single->rotate(h, n);
                    const auto [got_l, got_h] = paired->rotate_pair(l, h, n);
                    if (got_l.phi != want_l.phi || got_l.theta != want_l.theta || got_h.phi != want_h.phi ||
                        got_h.theta != want_h.theta)
                        ++wrong;
                }
                CHECK(wrong == 0);
                CHECK(paired->counts() == single->counts());
                CHECK(paired->counts() == single->path_counts().times(2 * inputs.size()));
                for (int t = 0; t < table_count; ++t)
                    CHECK(paired->tables().accesses(static_cast<table_id>(t)) ==
                          single->tables().accesses(static_cast<table_id>(t)));
            }
    }
}
