// Sampled frames (sim.sample): the tiles drawn and the stratified estimate on their own
// (model/render/tile_sample.h), a sampled pipeline against the whole frame in one simulation,
// and `bumpsim run` with the keys as a user sets them (child processes).
#include "model/errors.h"
#include "model/render/tile_sample.h"
#include "test_scenes.h"
#include "tests/support/child_process.h"
#include "tests/support/scratch_files.h"
#include "tlm/frame_sampler.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>
#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <set>
#include <string>
#include <utility>

using namespace bumpsim;

namespace {

// A synthetic frame total with a known answer: y over 500 tiles, smooth with a bump and noise.
double synthetic(int t) { return 100.0 + 80.0 * std::sin(t * 0.05) + (t * 7919 % 13) + (t > 300 && t < 340 ? 400 : 0); }

uint64_t stat(const pipeline& p, const std::string& path) { return p.stats().value(path).count; }

// The textbook variance of a stratified total of synthetic(), sum_h N_h^2 (1 - n_h / N_h) s_h^2 / n_h,
// and its degrees of freedom, sum_h (n_h - 1).
std::pair<double, int> classic_stratified_variance(const tile_sample& s) {
    double variance = 0;
    int df = 0;
    for (const tile_stratum& h : s.strata()) {
        const double n = static_cast<double>(h.chosen.size());
        double mean = 0, ss = 0;
        for (int t : h.chosen) mean += synthetic(t) / n;
        for (int t : h.chosen) ss += (synthetic(t) - mean) * (synthetic(t) - mean);
        variance += double(h.size) * h.size * (1 - n / h.size) / n * ss / (n - 1);
        df += static_cast<int>(n) - 1;
    }
    return {variance, df};
}

}  // namespace

TEST_CASE("the tiles drawn: stratified, distinct, 2 or 3 per stratum, the same for a seed", "[sample]") {
    const tile_sample a(1024, 0.1, 7), b(1024, 0.1, 7), c(1024, 0.1, 8);
    CHECK(a.chosen_count() == 102);
    CHECK(a.strata().size() == 51);
    int next = 0, chosen = 0;
    for (const tile_stratum& h : a.strata()) {
        CHECK(h.first == next);  // the strata cut the tiles in order, without gaps
        next = h.first + h.size;
        CHECK((h.chosen.size() == 2 || h.chosen.size() == 3));
        CHECK(std::set<int>(h.chosen.begin(), h.chosen.end()).size() == h.chosen.size());
        for (int t : h.chosen) {
            CHECK(t >= h.first);
            CHECK(t < h.first + h.size);
            CHECK(a.chosen(t));
        }
        chosen += static_cast<int>(h.chosen.size());
    }
    CHECK(next == 1024);
    CHECK(chosen == 102);
    bool same = true, other = false;
    for (size_t h = 0; h < a.strata().size(); ++h) {
        same = same && a.strata()[h].chosen == b.strata()[h].chosen;
        other = other || a.strata()[h].chosen != c.strata()[h].chosen;
    }
    CHECK(same);
    CHECK(other);
    // at least 2 tiles, at most all
    CHECK(tile_sample(1000, 1e-9, 1).chosen_count() == 2);
    CHECK(tile_sample(5, 0.99, 1).chosen_count() == 5);
}

TEST_CASE("certainty strata: the first and last tiles all drawn and booked whole, the fraction from the rest", "[sample]") {
    const tile_sample s(200, 0.1, 7, 30, 20);
    CHECK(s.certain_count() == 50);
    CHECK(s.chosen_count() == 50 + 15);  // round(0.1 x 150) from the 150 between
    for (int t = 0; t < 200; ++t)
        if (t < 30 || t >= 180) CHECK(s.chosen(t));
    REQUIRE(s.strata().size() >= 3);
    CHECK(s.strata().front().first == 0);
    CHECK(s.strata().front().chosen.size() == 30);
    CHECK(s.strata().back().first == 180);
    CHECK(s.strata().back().chosen.size() == 20);
    // y only in the certainty strata: the exact total, no width (they add no variance)
    const auto edges = [](int t) { return t < 30 || t >= 180 ? 10.0 + t : 0.0; };
    double truth = 0;
    for (int t = 0; t < 200; ++t) truth += edges(t);
    const interval_estimate e = estimate_total(s, edges);
    CHECK(e.estimate == Approx(truth));
    CHECK(e.low == Approx(truth));
    CHECK(e.high == Approx(truth));
    // the random part as without certainty strata: the same interval width for y there only
    const auto middle = [](int t) { return t >= 30 && t < 180 ? synthetic(t) : 0.0; };
    const interval_estimate m = estimate_total(s, middle);
    CHECK(m.high > m.estimate);
    // certainty strata covering everything: every tile, exact
    const tile_sample all(10, 0.1, 7, 6, 11);
    CHECK(all.chosen_count() == 10);
    CHECK(all.certain_count() == 10);
    const interval_estimate a = estimate_total(all, synthetic);
    double sum = 0;
    for (int t = 0; t < 10; ++t) sum += synthetic(t);
    CHECK(a.estimate == Approx(sum));
    CHECK(a.high == Approx(sum));
}

TEST_CASE("Student's t quantile", "[sample]") {
    CHECK(t_quantile_975(1) == Approx(12.706).epsilon(1e-4));
    CHECK(t_quantile_975(6) == Approx(2.447).margin(1e-3));
    CHECK(t_quantile_975(10) == Approx(2.228).margin(1e-3));
    CHECK(t_quantile_975(30) == Approx(2.042).margin(1e-3));
    CHECK(t_quantile_975(1000) == Approx(1.962).margin(1e-3));
}

TEST_CASE("the stratified estimate is unbiased on a synthetic frame with a known answer", "[sample]") {
    const int n_tiles = 500;
    double truth = 0;
    for (int t = 0; t < n_tiles; ++t) truth += synthetic(t);
    // The exact variance of the estimate (the strata's population variances), for the bound.
    const tile_sample shape(n_tiles, 0.1, 1);
    double variance = 0;
    for (const tile_stratum& h : shape.strata()) {
        double mean = 0, ss = 0;
        for (int t = h.first; t < h.first + h.size; ++t) mean += synthetic(t) / h.size;
        for (int t = h.first; t < h.first + h.size; ++t) ss += (synthetic(t) - mean) * (synthetic(t) - mean);
        const double n = static_cast<double>(h.chosen.size());
        variance += double(h.size) * h.size * (1 - n / h.size) * (ss / (h.size - 1)) / n;
    }
    const int seeds = 4000;
    double sum = 0;
    int covered = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
        const tile_sample s(n_tiles, 0.1, static_cast<uint64_t>(seed));
        const interval_estimate e = estimate_total(s, synthetic);
        sum += e.estimate;
        covered += e.low <= truth && truth <= e.high ? 1 : 0;
        REQUIRE(e.low <= e.estimate);
        REQUIRE(e.estimate <= e.high);
    }
    const double mean = sum / seeds, standard_error = std::sqrt(variance / seeds);
    INFO("truth " << truth << ", mean of the estimates " << mean << ", standard error " << standard_error);
    CHECK(std::abs(mean - truth) < 4 * standard_error);
    CHECK(std::sqrt(variance) > 0.005 * truth);  // the case is not trivially exact
    INFO("covered " << covered << " of " << seeds);
    CHECK(covered >= 0.92 * seeds);
    CHECK(covered <= 0.99 * seeds);
    // A part known whole is added as it is; y constant within every stratum: exact, no width.
    const tile_sample s(n_tiles, 0.1, 3);
    const interval_estimate flat = estimate_total(s, [](int) { return 5.0; }, 11.0);
    CHECK(flat.estimate == Approx(5.0 * n_tiles + 11.0));
    CHECK(flat.low == Approx(flat.estimate));
    CHECK(flat.high == Approx(flat.estimate));
}

TEST_CASE("the jackknife interval: the classic variance when plain, exact at f = 1, the fitted ratio's own uncertainty", "[sample]") {
    const int n_tiles = 500;
    const auto sum_over = [&](const std::function<double(int)>& f) {
        double total = 0;
        for (int t = 0; t < n_tiles; ++t) total += f(t);
        return total;
    };
    // Without an auxiliary the jackknife is the linearised variance sum_h w_h s_h^2 exactly.
    const tile_sample s(n_tiles, 0.1, 3);
    const auto [variance, df] = classic_stratified_variance(s);
    const interval_estimate plain = estimate_total(s, synthetic);
    REQUIRE(variance > 0);
    CHECK(plain.high - plain.estimate == Approx(t_quantile_975(df) * std::sqrt(variance)).epsilon(1e-9));
    // The same seed, the same figures; another seed, others.
    const interval_estimate again = estimate_total(tile_sample(n_tiles, 0.1, 3), synthetic);
    CHECK(again.estimate == plain.estimate);
    CHECK(again.high == plain.high);
    CHECK(estimate_total(tile_sample(n_tiles, 0.1, 4), synthetic).estimate != plain.estimate);

    // f = 1: every tile simulated; the exact total with no width, with or without an auxiliary.
    const tile_auxiliary index{[](int t) { return static_cast<double>(t % 17); }, sum_over([](int t) { return t % 17; })};
    const double truth = sum_over(synthetic);
    for (const tile_auxiliary* aux : {static_cast<const tile_auxiliary*>(nullptr), &index}) {
        const interval_estimate all = estimate_total(tile_sample(n_tiles, 1.0, 9), synthetic, 7.0, aux);
        CHECK(all.estimate == Approx(truth + 7.0));
        CHECK(all.low == Approx(all.estimate));
        CHECK(all.high == Approx(all.estimate));
    }
    // y proportional to the auxiliary (a count per visible fragment): the fitted ratio is exact
    // with no width at any fraction; with an intercept the ratio does not know, it is not.
    const auto proportional = [](int t) { return 3.0 * (t % 17); };
    const interval_estimate exact = estimate_total(s, proportional, 0.0, &index);
    CHECK(exact.estimate == Approx(sum_over(proportional)));
    CHECK(exact.high - exact.low == Approx(0).margin(1e-6 * exact.estimate));
    const auto with_intercept = [](int t) { return 3.0 * (t % 17) + 2.0; };
    const interval_estimate off = estimate_total(s, with_intercept, 0.0, &index);
    CHECK(off.high - off.low > 0);
    CHECK(off.low <= sum_over(with_intercept));
    CHECK(sum_over(with_intercept) <= off.high);

    // A ratio fitted where y is not proportional to x: the auxiliary ramps up over tiles 200 ..
    // 259 and is flat elsewhere, y follows it but saturates (as frame cycles do where another
    // unit becomes the bottleneck), with a scatter of +-12 % that x does not explain. The jackknife leaves each drawn
    // tile out in turn and sees the ratio move; over 2000 seeds its interval holds the truth on
    // 93 % (1864; docs/pipeline.md, "Sampled frames").
    const auto ramp = [](int t) { return t < 200 ? 0.0 : t < 260 ? 10.0 * (t - 200) : 600.0; };
    const auto saturating = [&](int t) { return std::min(ramp(t), 400.0) * (1.0 + 0.02 * (t * 7919 % 13 - 6)); };
    const tile_auxiliary ramp_known{ramp, sum_over(ramp)};
    const double saturating_truth = sum_over(saturating);
    const int seeds = 2000;
    int covered = 0;
    double worst = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
        const interval_estimate e = estimate_total(tile_sample(n_tiles, 0.1, static_cast<uint64_t>(seed)), saturating, 0.0, &ramp_known);
        covered += e.low <= saturating_truth && saturating_truth <= e.high ? 1 : 0;
        worst = std::max(worst, std::abs(e.estimate - saturating_truth) / saturating_truth);
    }
    INFO("covered " << covered << " of " << seeds << ", worst error " << worst);
    CHECK(worst > 0.01);  // the case is not trivially exact
    CHECK(covered >= 0.9 * seeds);
}

TEST_CASE("the difference estimator: a known slope, exact where y follows it, right where no drawn tiles differ in x", "[sample]") {
    const int n_tiles = 500;
    const auto sum_over = [&](const std::function<double(int)>& f) {
        double total = 0;
        for (int t = 0; t < n_tiles; ++t) total += f(t);
        return total;
    };
    // The auxiliary ramps over the first 12 tiles (of the first stratum's 20) and saturates (a
    // band the screen's width full of depth tests: fig11b's shape). Where both tiles drawn there
    // lie on the flat part, no stratum's tiles differ in x and no within-stratum slope can be
    // fitted (the pooled regression used before took 0 and booked the ramp as full bands: fig11b's
    // table accesses 2.9 % off with an interval 0 wide). For y proportional to x the fitted ratio
    // and the known slope are both exact with no width; with a cost per tile that x does not
    // explain (y = x + 40: the ratio takes it as a cost per unit of x), the fitted ratio is off on
    // some seeds and the known slope stays exact.
    const auto ramp = [](int t) { return t < 12 ? 80.0 * t : 1000.0; };
    const auto ramp_and_fixed = [&](int t) { return ramp(t) + 40.0; };
    tile_auxiliary known{ramp, sum_over(ramp), 1.0};
    tile_auxiliary fitted{ramp, sum_over(ramp)};
    const double truth = sum_over(ramp), truth_fixed = sum_over(ramp_and_fixed);
    double worst_fitted = 0;
    int flat_draws = 0;
    for (int seed = 1; seed <= 500; ++seed) {
        const tile_sample s(n_tiles, 0.1, static_cast<uint64_t>(seed));
        for (const tile_auxiliary* aux : {&known, &fitted}) {
            const interval_estimate e = estimate_total(s, ramp, 0.0, aux);
            REQUIRE(e.estimate == Approx(truth).epsilon(1e-12));
            REQUIRE(e.high - e.low == Approx(0).margin(1e-9 * truth));
        }
        const interval_estimate k = estimate_total(s, ramp_and_fixed, 0.0, &known);
        REQUIRE(k.estimate == Approx(truth_fixed).epsilon(1e-12));
        worst_fitted = std::max(worst_fitted,
                                std::abs(estimate_total(s, ramp_and_fixed, 0.0, &fitted).estimate - truth_fixed) / truth_fixed);
        flat_draws += std::all_of(s.strata()[0].chosen.begin(), s.strata()[0].chosen.end(), [](int t) { return t >= 12; });
    }
    INFO("worst error with a fitted ratio " << worst_fitted << ", seeds drawing only the flat part " << flat_draws);
    CHECK(flat_draws > 0);  // the case is drawn
    CHECK(worst_fitted > 0.0001);  // the case the known slope is for

    // y = 2 x + a figure x does not explain: unbiased over many seeds, and the interval's
    // half-width is t(0.975, df) times the classic stratified deviation of y - 2 x (no degree of
    // freedom spent on a slope).
    const auto y = [&](int t) { return 2.0 * ramp(t) + synthetic(t); };
    known.slope = 2.0;
    const double y_truth = sum_over(y);
    const tile_sample s(n_tiles, 0.1, 3);
    const auto [variance, df] = classic_stratified_variance(s);
    const interval_estimate one = estimate_total(s, y, 0.0, &known);
    REQUIRE(variance > 0);
    CHECK(one.high - one.estimate == Approx(t_quantile_975(df) * std::sqrt(variance)).epsilon(1e-9));
    const int seeds = 2000;
    double sum = 0, sum_sq = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
        const double e = estimate_total(tile_sample(n_tiles, 0.1, static_cast<uint64_t>(seed)), y, 0.0, &known).estimate;
        sum += e;
        sum_sq += e * e;
    }
    const double mean = sum / seeds, spread = std::sqrt(std::max(0.0, sum_sq / seeds - mean * mean));
    INFO("truth " << y_truth << ", mean " << mean << ", spread " << spread);
    REQUIRE(spread > 0);
    CHECK(std::abs(mean - y_truth) < 4 * spread / std::sqrt(double(seeds)));
}

TEST_CASE("load-edge tiles: drawn at edge_rate times the others' rate, in strata of their own, their excess held", "[sample]") {
    // A frame of 200 tiles: 5 certain at the top and 5 at the bottom; an object whose load ramps
    // up over tiles 20 .. 39 and down over 160 .. 179 (the load edges), flat between.
    const int n_tiles = 200, head = 5, tail = 5;
    const auto tests = [](int t) {
        return t < 20 || t >= 180 ? 0.0 : t < 40 ? 35.0 * (t - 19) : t >= 160 ? 35.0 * (180 - t) : 700.0 + (t % 3);
    };
    std::vector<double> depth_tests;
    for (int t = 0; t < n_tiles; ++t) depth_tests.push_back(tests(t));
    const std::vector<uint8_t> edge = frame_sampler::load_edges(depth_tests);
    for (int t = 0; t < n_tiles; ++t) {
        INFO("tile " << t);
        // the ramps and the empty tile beside each are edges; the flat part, whose 0 to 2
        // depth tests of difference are under 1 % of the busiest tile's, and the empty rows are not
        CHECK(edge[static_cast<size_t>(t)] == ((t >= 19 && t <= 39) || (t >= 160 && t <= 180)));
    }
    const int edges_between = 42, between = n_tiles - head - tail;
    const int n = static_cast<int>(std::lround(0.1 * between));
    const int n_edges = static_cast<int>(std::lround(n * tile_sample::edge_rate * edges_between /
                                                     (tile_sample::edge_rate * edges_between + (between - edges_between))));
    for (int seed = 1; seed <= 50; ++seed) {
        const tile_sample s(n_tiles, 0.1, static_cast<uint64_t>(seed), head, tail, edge);
        REQUIRE(s.chosen_count() == head + tail + n);
        std::vector<int> covered(static_cast<size_t>(n_tiles), 0);
        int edges_drawn = 0;
        for (const tile_stratum& h : s.strata()) {
            if (static_cast<int>(h.chosen.size()) == h.size && h.tiles.empty()) {  // a certainty stratum
                for (int t : h.chosen) ++covered[static_cast<size_t>(t)];
                continue;
            }
            REQUIRE(static_cast<int>(h.tiles.size()) == h.size);
            const bool kind = edge[static_cast<size_t>(h.tiles.front())];
            for (int t : h.tiles) {
                CHECK(edge[static_cast<size_t>(t)] == kind);  // one kind per stratum
                ++covered[static_cast<size_t>(t)];
            }
            CHECK((h.chosen.size() == 2 || h.chosen.size() == 3));
            for (int t : h.chosen) CHECK(std::find(h.tiles.begin(), h.tiles.end(), t) != h.tiles.end());
            if (kind) edges_drawn += static_cast<int>(h.chosen.size());
        }
        CHECK(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));  // every tile in one stratum
        CHECK(edges_drawn == n_edges);
    }
    // 13 of 42 edge tiles drawn and 6 of 148 steady ones: a rate about edge_rate times higher
    CHECK(n_edges == 13);

    // Cycles: the depth tests (the known slope, 1 cycle each) plus an excess only on the load
    // edges (the units' queueing at an object's top and bottom rows), growing along them and
    // alternating from tile to tile. Drawn at one rate, few edge tiles are drawn and a seed that
    // draws the low ones is short with a narrow interval; drawn as edges, the estimate is unbiased
    // and several times closer, and the interval holds the truth far more often.
    const auto excess = [&](int t) {
        if (!edge[static_cast<size_t>(t)]) return 0.0;
        return (t < 100 ? 6.0 * (t - 19) : 6.0 * (181 - t)) + (t % 2 ? 20.0 : 0.0);
    };
    const auto cycles = [&](int t) { return tests(t) + excess(t); };
    double truth = 0, known_total = 0;
    for (int t = 0; t < n_tiles; ++t) truth += cycles(t), known_total += tests(t);
    const tile_auxiliary known{tests, known_total, 1.0};
    const int seeds = 2000;
    struct figures {
        double sum = 0, sum_sq = 0, worst = 0;
        int held = 0;
    } one_rate, edges;
    for (int seed = 1; seed <= seeds; ++seed) {
        for (figures* f : {&one_rate, &edges}) {
            const tile_sample s = f == &edges ? tile_sample(n_tiles, 0.1, static_cast<uint64_t>(seed), head, tail, edge)
                                              : tile_sample(n_tiles, 0.1, static_cast<uint64_t>(seed), head, tail);
            const interval_estimate e = estimate_total(s, cycles, 0.0, &known);
            f->sum += e.estimate;
            f->sum_sq += e.estimate * e.estimate;
            f->worst = std::max(f->worst, std::abs(e.estimate - truth));
            f->held += e.low <= truth && truth <= e.high;
        }
    }
    const double mean = edges.sum / seeds, spread = std::sqrt(std::max(0.0, edges.sum_sq / seeds - mean * mean));
    INFO("truth " << truth << "; edges: mean " << mean << ", spread " << spread << ", worst " << edges.worst << ", held "
                  << edges.held << "; one rate: worst " << one_rate.worst << ", held " << one_rate.held);
    REQUIRE(spread > 0);
    CHECK(std::abs(mean - truth) < 4 * spread / std::sqrt(double(seeds)));  // unbiased
    CHECK(edges.worst * 3 < one_rate.worst);
    CHECK(edges.held >= 0.92 * seeds);  // 1,876 of 2,000
    CHECK(one_rate.held < 0.9 * seeds);  // 1,723
}

TEST_CASE("a sampled frame draws only its tiles and extrapolates to the whole frame", "[sample][frame]") {
    scene_data quad = test::full_screen_quad({64, 64});
    test::add_occluder(quad);
    pipeline_config whole_config = test::small_config();
    pipeline_config sampled_config = whole_config;
    sampled_config.sample = {0.25, 5, 4, 1};  // of 16 bands of 4 rows, a warm-up tile before each drawn one
    auto whole = std::make_unique<pipeline>("whole", quad, whole_config);
    auto sampled = std::make_unique<pipeline>("sampled", quad, sampled_config);
    simulate();
    REQUIRE(whole->finished());
    REQUIRE(sampled->finished());
    REQUIRE(whole->sampler() == nullptr);
    frame_sampler& s = *sampled->sampler();
    const tile_grid grid(64, 4);
    // the certainty strata (every tile has work: tiles 0 .. 2 and 15) and round(0.25 x 12) drawn
    REQUIRE(s.sample().certain_count() == 4);
    REQUIRE(s.sample().chosen_count() == 4 + 3);
    CHECK(s.sample().chosen(0));
    CHECK(s.sample().chosen(2));
    CHECK(s.sample().chosen(15));
    int simulated = 0;
    for (int t = 0; t < grid.count(); ++t) {
        simulated += s.simulated(t) ? 1 : 0;
        if (t > 0 && s.sample().chosen(t)) CHECK(s.simulated(t - 1));  // the warm-up before a drawn tile
    }

    // Only the drawn tiles are rasterized and drawn, and as the whole frame draws them.
    const std::vector<uint8_t>& a = whole->image();
    const std::vector<uint8_t>& b = sampled->image();
    size_t drawn_same = 0, undrawn_clear = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const size_t i = (static_cast<size_t>(y) * 64 + x) * 4;
            const bool equal = std::equal(&a[i], &a[i] + 4, &b[i]);
            if (s.simulated(grid.tile_at(y)))
                drawn_same += equal ? 1 : 0;
            else
                undrawn_clear += !equal ? 1 : 0;
        }
    CHECK(drawn_same == static_cast<size_t>(simulated) * 4 * 64);
    CHECK(undrawn_clear == static_cast<size_t>(16 - simulated) * 4 * 64);
    CHECK(stat(*sampled, "fragments.shaded") == static_cast<uint64_t>(simulated) * 4 * 64);  // bands of 4 x 64 pixels
    CHECK(stat(*whole, "fragments.shaded") == 64 * 64);

    // The drawn tiles' contributions add up to the sampled run's own totals less the warm-ups'.
    const char* counted[] = {"fragments.generated", "fragments.shaded", "ops.table_accesses",
                             "bandwidth.total_bytes", "memory.bvf.bytes_read"};
    const std::vector<interval_estimate>& e = s.estimates();
    for (size_t q = 1; q < 6; ++q) {
        double sum = 0;
        for (int t = 0; t < grid.count(); ++t) sum += s.tile_value(q, t);
        INFO(counted[q - 1]);
        if (q == 2) CHECK(sum == Approx(7 * 4 * 64));  // fragments.shaded of the drawn tiles
        CHECK(sum <= static_cast<double>(stat(*sampled, counted[q - 1])));
        // known before sampling (the depth pass): the shaded total is exact, without width
        const double truth = static_cast<double>(stat(*whole, counted[q - 1]));
        CHECK(e[q].low <= truth + 0.5);
        CHECK(truth <= e[q].high + 0.5);
    }
    CHECK(e[2].estimate == Approx(64 * 64));
    CHECK(e[2].high - e[2].low == Approx(0).margin(1e-6));
    // frame cycles: the whole frame's within 2 %, inside the interval
    const double cycles = static_cast<double>(whole->frame_cycles());
    double tiles_sum = 0;
    for (int t = 0; t < grid.count(); ++t) tiles_sum += s.tile_value(0, t);
    INFO("sampled run " << sampled->frame_cycles() << ", its tiles " << tiles_sum << ", tests " << stat(*sampled, "fragments.generated"));
    INFO("whole " << cycles << ", estimate " << e[0].estimate << " [" << e[0].low << ", " << e[0].high << "]");
    CHECK(std::abs(e[0].estimate - cycles) < 0.02 * cycles);
    CHECK(e[0].low <= cycles);
    CHECK(cycles <= e[0].high);
    CHECK(sampled->frame_cycles() < (simulated + 1) * cycles / 16);
    // the report's section
    CHECK(stat(*sampled, "sample.tiles") == 7);
    CHECK(stat(*sampled, "sample.tiles_total") == 16);
    CHECK(stat(*sampled, "sample.fragments_shaded.estimate") == 64 * 64);
    CHECK(sampled->stats().value("sample.fraction").real == 0.25);
}

TEST_CASE("a non-sampling bound widens both ends of the interval by itself and moves nothing else", "[sample]") {
    const tile_sample s(500, 0.1, 4);
    const tile_auxiliary known{[](int t) { return 10.0 + t % 7; }, 0.0, 1.0};
    tile_auxiliary with_total = known;
    for (int t = 0; t < 500; ++t) with_total.total += known.x(t);
    const interval_estimate plain = estimate_total(s, synthetic, 3.0, &with_total);
    const interval_estimate wide = estimate_total(s, synthetic, 3.0, &with_total, 25.0);
    CHECK(wide.estimate == plain.estimate);
    CHECK(wide.low == Approx(plain.low - 25.0).epsilon(1e-12));
    CHECK(wide.high == Approx(plain.high + 25.0).epsilon(1e-12));
    CHECK_THROWS_AS(estimate_total(s, synthetic, 0.0, nullptr, -1.0), model_bug);
}

namespace {

// The sampled frame's frame-cycle interval without its backlog bound: the estimate made again
// from the sampler's per-tile figures (model/render/tile_sample.h estimate_total).
interval_estimate cycles_without_bound(frame_sampler& s, double cycles_per_test) {
    const frame_sampler::known_tiles& k = s.known_figures();
    tile_auxiliary tests{[&](int t) { return k.depth_tests[static_cast<size_t>(t)]; },
                         std::accumulate(k.depth_tests.begin(), k.depth_tests.end(), 0.0), cycles_per_test};
    return estimate_total(s.sample(), [&](int t) { return s.tile_value(0, t); }, s.booked_whole(0), &tests);
}

// The backlog the three input FIFOs hold: each depth at its unit's cycles per fragment (busy and
// waiting for memory), from the run's own statistics.
double fifo_backlog(const pipeline& p) {
    double cycles = 0;
    for (const std::string u : {"bvf", "vru", "iu"}) {
        const auto v = [&](const std::string& k) { return p.stats().value("units." + u + "." + k).as_double(); };
        cycles += v("input_fifo.depth") * (v("busy_cycles") + v("stalls.waiting_for_memory")) / v("fragments");
    }
    return cycles;
}

}  // namespace

TEST_CASE("frame cycles' interval carries the input FIFOs' backlog, none when they are unbounded", "[sample][frame]") {
    scene_data quad = test::full_screen_quad({64, 64});
    test::add_occluder(quad);
    pipeline_config bounded = test::small_config();
    bounded.sample = {0.25, 5, 4};  // 16 bands of 4 rows: tiles with work left out
    pipeline_config unbounded = bounded;
    unbounded.raster_bvf.depth = unbounded.bvf_vru.depth = unbounded.vru_iu.depth = 0;
    auto whole = std::make_unique<pipeline>("whole", quad, test::small_config());
    auto a = std::make_unique<pipeline>("bounded", quad, bounded);
    auto b = std::make_unique<pipeline>("unbounded", quad, unbounded);
    simulate();
    REQUIRE(a->finished());
    REQUIRE(b->finished());
    const double per_test = double(bounded.raster.interval) / bounded.raster.lanes;
    const double backlog = fifo_backlog(*a);
    INFO("backlog bound " << backlog);
    REQUIRE(backlog >= 3 * 32 * 0.5);  // 32 fragments in each FIFO, each unit at least half a cycle per fragment
    const interval_estimate with = a->sampler()->estimates()[0], without = cycles_without_bound(*a->sampler(), per_test);
    CHECK(with.estimate == without.estimate);
    CHECK(with.low == Approx(without.low - backlog).epsilon(1e-12));
    CHECK(with.high == Approx(without.high + backlog).epsilon(1e-12));
    const double truth = static_cast<double>(whole->frame_cycles());
    CHECK(with.low <= truth);
    CHECK(truth <= with.high);
    // unbounded FIFOs: no bound can be derived, none is added
    const interval_estimate u = b->sampler()->estimates()[0], u_without = cycles_without_bound(*b->sampler(), per_test);
    CHECK(u.low == u_without.low);
    CHECK(u.high == u_without.high);
}

TEST_CASE("the depth memory's bytes of every tile are known from the depth pass", "[sample][frame]") {
    // A block with a triangle is read whole and, with a depth update, written back whole; the
    // depth pass gives every band's bytes as the rasterizer moves them, here with the occluder
    // in front of half the quad (tests that fail on the far quad).
    scene_data quad = test::full_screen_quad({64, 64});
    test::add_occluder(quad);
    pipeline_config config = test::small_config();
    auto whole = std::make_unique<pipeline>("whole", quad, config);
    simulate();
    REQUIRE(whole->finished());
    const tile_sample_options o{0.25, 5, 4};
    const frame_sampler::sample_plan plan = frame_sampler::plan(o, quad, config.frame.raster);
    const std::vector<double>& bytes = plan.known.depth_bytes;
    const double known = std::accumulate(bytes.begin(), bytes.end(), 0.0);
    const double moved = static_cast<double>(stat(*whole, "memory.depth.bytes_read") + stat(*whole, "memory.depth.bytes_written"));
    CHECK(known == moved);
    CHECK(known > 0);
    // per band: 16 blocks of 2 x 2 pixels per row of blocks, 2 rows of blocks, each read and written (4 bytes a word)
    CHECK(bytes[5] == 2 * 32 * 2 * 2 * 4 * 2);
}

TEST_CASE("sim.sample_warm_up: the tiles simulated before each drawn tile, none at 0", "[sample]") {
    scene_data quad = test::full_screen_quad({64, 64});
    const pipeline_config config = test::small_config();
    for (int warm_up : {0, 1, 2}) {
        const tile_sample_options o{0.25, 5, 4, warm_up};  // 16 bands of 4 rows
        const frame_sampler::sample_plan p = frame_sampler::plan(o, quad, config.frame.raster);
        const auto kept = frame_sampler::kept_blocks(p, 64, 64, config.frame.raster);
        const int blocks_x = 64 / config.frame.raster.block_width;
        std::vector<bool> expected(16, false);  // drawn, or one of the warm_up tiles above a drawn one
        for (int t = 0; t < 16; ++t)
            for (int k = 0; k <= warm_up && t + k < 16; ++k)
                if (p.sample.chosen(t + k)) expected[static_cast<size_t>(t)] = true;
        int simulated = 0;
        for (size_t b = 0; b < kept->size(); ++b) {
            const int tile = p.grid.tile_at(static_cast<int>(b) / blocks_x * config.frame.raster.block_height);
            REQUIRE((*kept)[b] == expected[static_cast<size_t>(tile)]);
        }
        for (bool e : expected) simulated += e ? 1 : 0;
        INFO("warm_up " << warm_up);
        if (warm_up == 0) CHECK(simulated == p.sample.chosen_count());
        if (warm_up > 0) CHECK(simulated > p.sample.chosen_count());
    }
}

TEST_CASE("a frame with work only in the certainty strata is estimated exactly, without width", "[sample][frame]") {
    // Two quads, each within one band of 4 rows (bands 2 and 13 of 16): the first and the last
    // tile with work, booked whole; of the empty bands between, some are drawn.
    scene_data bands = test::full_screen_quad({64, 64});
    const auto squeeze = [&](size_t first_vertex, double low, double high) {
        for (size_t v = first_vertex; v < first_vertex + 4; ++v)
            bands.vertices[v].clip.y = bands.vertices[v].clip.y < 0 ? low : high;
    };
    bands.vertices.insert(bands.vertices.end(), bands.vertices.begin(), bands.vertices.begin() + 4);
    bands.triangles.push_back({{4, 5, 6}, 0});
    bands.triangles.push_back({{4, 6, 7}, 0});
    squeeze(0, 0.64, 0.74);
    squeeze(4, -0.74, -0.64);
    pipeline_config sampled_config = test::small_config();
    sampled_config.sample = {0.25, 3, 4};  // 16 bands of 4 rows
    auto whole = std::make_unique<pipeline>("whole", bands, test::small_config());
    auto sampled = std::make_unique<pipeline>("sampled", bands, sampled_config);
    simulate();
    REQUIRE(whole->finished());
    REQUIRE(sampled->finished());
    const frame_sampler& s = *sampled->sampler();
    REQUIRE(stat(*whole, "fragments.shaded") > 0);
    CHECK(s.sample().certain_count() == 8);  // bands 0 .. 4 (the first with work and two more) and 13 .. 15
    CHECK(s.sample().chosen_count() == 10);  // and 2 of the 8 between
    const double truth = static_cast<double>(whole->frame_cycles());
    const interval_estimate e = sampled->sampler()->estimates()[0];
    INFO("whole " << truth << ", estimate " << e.estimate << " [" << e.low << ", " << e.high << "]");
    CHECK(e.estimate == truth);
    CHECK(e.low == truth);
    CHECK(e.high == truth);
    CHECK(sampled->frame_cycles() == whole->frame_cycles());
    CHECK(stat(*sampled, "sample.fragments_shaded.estimate") == stat(*whole, "fragments.shaded"));
}

namespace {

struct cli {
    test::scratch_dir dir;
    test::command_result run(const std::string& args) {
        return test::run_command_line(std::string(BUMPSIM_EXE) + " run --scene fig13 --set frame.width=96 "
                                      "--set frame.height=64 --set scene.map_size=64 " + args, dir.path());
    }
    nlohmann::json report(const std::string& out) {
        nlohmann::json j = nlohmann::json::parse(test::read_text(dir / (out + "/report.json")));
        j.erase("host");
        for (auto it = j["legend"].begin(); it != j["legend"].end();)
            it = it.key().rfind("host.", 0) == 0 ? j["legend"].erase(it) : std::next(it);
        return j;
    }
};

}  // namespace

TEST_CASE("sim.sample = 1 is the report of the whole frame, and a sampled run is the same for a seed", "[sample][cli]") {
    cli c;
    REQUIRE(c.run("--out " + c.dir / "plain").status == 0);
    REQUIRE(c.run("--set sim.sample=1 --set sim.sample_seed=9 --out " + c.dir / "one").status == 0);
    const nlohmann::json plain = c.report("plain");
    CHECK(plain == c.report("one"));
    CHECK_FALSE(plain.contains("sample"));
    CHECK_FALSE(plain["configuration"]["sim"].contains("sample"));
    CHECK(test::read_text(c.dir / "plain/frame.png") == test::read_text(c.dir / "one/frame.png"));

    const test::command_result s1 = c.run("--set sim.sample=0.3 --set sim.sample_seed=4 --out " + c.dir / "s1");
    REQUIRE(s1.status == 0);
    REQUIRE(c.run("--set sim.sample=0.3 --set sim.sample_seed=4 --out " + c.dir / "s2").status == 0);
    REQUIRE(c.run("--set sim.sample=0.3 --set sim.sample_seed=5 --out " + c.dir / "s3").status == 0);
    const nlohmann::json a = c.report("s1"), b = c.report("s2"), other = c.report("s3");
    CHECK(a == b);
    CHECK(test::read_text(c.dir / "s1/frame.png") == test::read_text(c.dir / "s2/frame.png"));
    CHECK(a["sample"]["seed"] == 4);
    CHECK(a["configuration"]["sim"]["sample"] == 0.3);
    // the certainty strata and round(0.3 x the others) of 32 bands of 2 rows
    const int certain = a["sample"]["tiles_certain"];
    CHECK(certain >= 2);
    CHECK(a["sample"]["tiles"] == certain + std::lround(0.3 * (32 - certain)));
    CHECK(a["sample"]["tiles_simulated"] == a["sample"]["tiles"]);  // no warm-up tiles by default
    REQUIRE(c.run("--set sim.sample=0.3 --set sim.sample_seed=4 --set sim.sample_warm_up=1 --out " + c.dir / "w1").status == 0);
    const nlohmann::json warm = c.report("w1");
    CHECK(warm["configuration"]["sim"]["sample_warm_up"] == 1);
    CHECK(warm["sample"]["tiles"] == a["sample"]["tiles"]);                // the same draw
    CHECK(warm["sample"]["tiles_simulated"] > warm["sample"]["tiles"]);   // and the warm-ups
    CHECK(warm["fragments"]["shaded"] > a["fragments"]["shaded"]);
    CHECK(a["legend"]["sample.frame_cycles.estimate"]["unit"] == "cycles");
    CHECK(a["sample"] != other["sample"]);
    CHECK(a["fragments"]["shaded"] < plain["fragments"]["shaded"]);
    // the summary shows the estimates
    CHECK(s1.out.find("sample.frame_cycles.estimate") != std::string::npos);
    // the whole frame's cycles within the interval (a deterministic case)
    const uint64_t truth = plain["frame"]["cycles"];
    CHECK(a["sample"]["frame_cycles"]["low"] <= truth);
    CHECK(truth <= a["sample"]["frame_cycles"]["high"]);
}

TEST_CASE("bad sim.sample values are refused naming the key, exit 2, no output", "[sample][cli]") {
    cli c;
    for (const char* bad : {"sim.sample=0", "sim.sample=-0.1", "sim.sample=1.5", "sim.sample=half",
                            "sim.sample_rows=-1", "sim.sample_seed=-1",
                            "sim.sample_warm_up=17"}) {
        INFO(bad);
        const test::command_result r = c.run(std::string("--set ") + bad + " --out " + c.dir / "bad");
        CHECK(r.status == 2);
        CHECK(r.err.find(std::string(bad).substr(0, std::string(bad).find('='))) != std::string::npos);
        CHECK_FALSE(std::filesystem::exists(c.dir / "bad/report.json"));
    }
    const test::command_result r = c.run("--set sim.sample=0.5 --set sim.timing=cycle --out " + c.dir / "bad");
    CHECK(r.status == 2);
    CHECK(r.err.find("sim.sample") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(c.dir / "bad/report.json"));
}

namespace {

// raster_core::coverage against depth_pass over every block from a cleared buffer: per row of
// blocks the depth tests and the visible pixels, per block whether a word is updated.
void check_coverage_is_the_depth_pass(const scene_data& scene, const raster_options& options) {
    const raster_core core(scene, options);
    const raster_core::frame_coverage c = core.coverage();
    const int rows = options.block_height, block_rows = (scene.height + rows - 1) / rows;
    std::vector<uint64_t> tests(static_cast<size_t>(block_rows)), visible(static_cast<size_t>(block_rows));
    for (int y = 0; y < scene.height; ++y) {
        tests[static_cast<size_t>(y / rows)] += c.depth_tests[static_cast<size_t>(y)];
        visible[static_cast<size_t>(y / rows)] += c.visible[static_cast<size_t>(y)];
    }
    std::vector<uint64_t> pass_tests(tests.size()), pass_visible(tests.size());
    std::vector<uint32_t> depth;
    std::vector<int32_t> winner;
    raster_counts counts;
    uint64_t all_tests = 0;
    for (int b = 0; b < core.block_count(); ++b) {
        const raster_block blk = core.block(b);
        uint8_t updated = 0;
        if (core.block_has_triangles(b)) {
            depth.assign(static_cast<size_t>(blk.width) * blk.height, depth_clear);
            const block_result r = core.depth_pass(b, depth.data(), winner, counts);
            pass_tests[static_cast<size_t>(blk.y0 / rows)] += r.depth_tests;
            pass_visible[static_cast<size_t>(blk.y0 / rows)] +=
                static_cast<uint64_t>(std::count_if(winner.begin(), winner.end(), [](int32_t w) { return w >= 0; }));
            updated = r.depth_updates > 0;
            all_tests += r.depth_tests;
        }
        INFO("block " << b);
        REQUIRE(c.block_visible[static_cast<size_t>(b)] == updated);
    }
    CHECK(tests == pass_tests);
    CHECK(visible == pass_visible);
    CHECK(all_tests > 0);
}

}  // namespace

TEST_CASE("the coverage pass gives the depth pass's figures without the depth buffer", "[sample]") {
    // Occluded, partly beyond the far plane (tested sample by sample, some clipped) and at the
    // near plane's depth 0, in each batch shape; tests that fail on a sample counted twice, a
    // clipped sample counted, or a pixel taken as visible where no test passed.
    scene_data quad = test::full_screen_quad({64, 48});
    test::add_occluder(quad);
    scene_data far = quad;
    far.vertices[0].clip.z = 1.6;  // depth 1.3 at a corner of the far quad: beyond the far plane there
    scene_data near = quad;
    for (scene_vertex& v : near.vertices) v.clip.z = -v.clip.w;  // depth 0 everywhere
    for (const auto& shape : {std::pair{2, 2}, std::pair{8, 1}, std::pair{16, 16}, std::pair{5, 3}})
        for (const scene_data* s : {&quad, &far, &near}) {
            raster_options o;
            o.block_width = shape.first;
            o.block_height = shape.second;
            INFO("block " << shape.first << " x " << shape.second);
            check_coverage_is_the_depth_pass(*s, o);
        }
    raster_options hierarchical;
    hierarchical.hierarchical_depth = true;
    CHECK_THROWS_AS(raster_core(quad, hierarchical).coverage(), model_bug);
}

TEST_CASE("a sampled frame is the same with threads that shade ahead in ranges of its kept blocks only", "[sample][frame]") {
    // The threads take the raster core the draw was made on and range over the blocks kept with
    // triangles: every figure and the image as with one thread, and as many ranges as those
    // blocks fill (tests that fail on a range of the screen's blocks or a core without the draw).
    scene_data quad = test::full_screen_quad({256, 64});
    test::add_occluder(quad);
    std::vector<std::unique_ptr<pipeline>> runs;
    for (int threads : {1, 2, 3}) {
        pipeline_config c = test::small_config();
        c.sample = {0.25, 5, 4};  // 16 bands of 4 rows, 128 blocks of 2 x 2 each
        c.threads = threads;
        runs.push_back(std::make_unique<pipeline>(("threads" + std::to_string(threads)).c_str(), quad, c));
    }
    simulate();
    std::vector<std::pair<std::string, double>> one;
    runs[0]->stats().walk([&](const std::string& path, const stat_group::entry& e) { one.emplace_back(path, e.value().as_double()); });
    const frame_sampler& s = *runs[0]->sampler();
    int kept_tiles = 0;
    for (int t = 0; t < s.sample().tile_count(); ++t) kept_tiles += s.simulated(t) ? 1 : 0;
    for (size_t k = 0; k < runs.size(); ++k) {
        const pipeline& p = *runs[k];
        REQUIRE(p.finished());
        std::vector<std::pair<std::string, double>> figures;
        p.stats().walk([&](const std::string& path, const stat_group::entry& e) { figures.emplace_back(path, e.value().as_double()); });
        INFO(k + 1 << " threads");
        CHECK(figures == one);
        CHECK(p.image() == runs[0]->image());
        if (k == 0) continue;
        const thread_waits w = p.raster.source_waits();
        // each band of the quad: 2 rows of 128 blocks, all with triangles, so 2 ranges of 128 (the
        // screen's 4,096 blocks would be 32)
        CHECK(w.consumer_ranges + w.worker_ranges == static_cast<uint64_t>(kept_tiles * 2));
        CHECK(kept_tiles < 16);
    }
}
