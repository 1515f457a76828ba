// Sampled frames (sim.sample): which screen tiles a sampled run simulates, and the estimate of
// a whole-frame total, with its 95 % confidence interval, from the tiles it simulated. Plain
// C++; the pipeline's side (per-tile figures, the report's `sample` section) is
// tlm/frame_sampler.h, the estimator is stated in docs/pipeline.md ("Sampled frames").
//
// The screen is cut into tiles: bands of whole rows (tile_grid below), numbered top down. The
// tiles, in that order, are cut into strata of about 2 / fraction consecutive tiles (a band of the
// screen each), and each stratum gives its share of the round(fraction x tiles) tiles (2 or
// 3), drawn without replacement with a seeded generator (with load-edge tiles flagged, each kind,
// edge and steady, is cut into strata of its own and drawn at its own rate: the constructor
// below). A stratified sample: every region of
// the screen is represented, and the variance can be estimated within each stratum. Optionally
// the first tiles are a certainty stratum: all simulated and booked whole (n_h = N_h, no
// variance), and the fraction is drawn from the tiles after them (a sampled frame puts the
// pipeline's start-up there: tlm/frame_sampler.h).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace bumpsim {

struct tile_sample_options {
    double fraction = 1.0;  // of the screen tiles; 1 = off (every tile, no estimate)
    uint64_t seed = 1;
    int rows = 0;           // pixel rows per tile (a band the screen's width); 0 = the batch's height
    int warm_up = 0;        // tiles simulated, uncounted, before each drawn tile (tlm/frame_sampler.h)
    bool enabled() const { return fraction < 1.0; }
};

struct tile_stratum {
    int first = 0, size = 0;   // its tiles: [first, first + size) in row-major order, or `tiles` when set
    std::vector<int> tiles;    // a stratum of load-edge or steady tiles only (not consecutive), ascending; else empty
    std::vector<int> chosen;   // the drawn tiles, ascending
};

class tile_sample {
public:
    // Of a tile_count-tile screen: the first certain_head and the last certain_tail tiles all
    // chosen, each run a stratum of its own; round(fraction x the tiles between) drawn from
    // those (at least 2, at most all). `edge` (one flag per tile, or empty): the load-edge
    // tiles, drawn at edge_rate times the rate of the others (steady tiles): each kind is cut
    // into strata of its own, in order, and the draw's n is shared out between the kinds in
    // proportion to edge_rate x edge tiles and steady tiles (at least 2 each, n in all). Where
    // fewer than 2 tiles of either kind lie between the certainty strata, or n < 4, no split.
    tile_sample(int tile_count, double fraction, uint64_t seed, int certain_head = 0, int certain_tail = 0,
                const std::vector<uint8_t>& edge = {});
    static constexpr double edge_rate = 8.0;

    int tile_count() const { return tile_count_; }
    int certain_count() const { return certain_count_; }  // tiles of the certainty strata
    int chosen_count() const { return chosen_count_; }
    bool chosen(int tile) const { return chosen_[static_cast<size_t>(tile)] != 0; }
    const std::vector<tile_stratum>& strata() const { return strata_; }

private:
    // n tiles drawn from `tiles` (ascending), in strata of consecutive entries, 2 or 3 from each.
    void draw(const std::vector<int>& tiles, int n, bool listed, uint64_t& rng_state);
    int tile_count_ = 0, certain_count_ = 0, chosen_count_ = 0;
    std::vector<tile_stratum> strata_;
    std::vector<uint8_t> chosen_;
};

// The screen's tiles: bands the width of the screen, `rows` pixel rows each, numbered top down,
// and which tile a block (the rasterizer's batch) belongs to: the band of its top row. The
// rasterizer walks the blocks row by row, so a band's blocks go through the pipeline one after
// the other and the cycles they add are their own; square tiles side by side would take turns
// by block row, and one's cycles would be booked to its neighbour.
struct tile_grid {
    tile_grid(int height, int rows);
    int bands = 0, rows = 1;
    int count() const { return bands; }
    int tile_at(int y) const { return y / rows; }
};

struct interval_estimate {
    double estimate = 0, low = 0, high = 0;
};

// A figure known for every tile before sampling (a sampled frame's depth pass: each tile's
// depth tests and visible fragments), that the quantity to estimate roughly follows.
// `slope`: what y costs per unit of x when the model knows it (frame cycles: the rasterizer's
// cycles per depth test); set, the estimate is the difference estimator with that slope;
// unset, the ratio of y to x is fitted from the drawn tiles (y taken as proportional to x).
struct tile_auxiliary {
    std::function<double(int tile)> x;
    double total = 0;  // over every tile
    std::optional<double> slope{};
};

// The estimate of a frame total sum_i y(i) over every tile, from y of the chosen tiles only.
// Without an auxiliary, the stratified estimate: sum over strata h of N_h ybar_h (N_h tiles,
// n_h chosen, ybar_h their mean), unbiased. With one, that plus b (X - sum_h N_h xbar_h), X
// the auxiliary's known total. With a known slope b (tile_auxiliary::slope) it is the
// difference estimator: the stratified estimate of sum (y - b x) plus b X, unbiased, with the
// classic variance of y - b x, and exact wherever y = b x + a constant per stratum. Otherwise
// the combined ratio estimate X y_st / x_st (y_st, x_st the stratified estimates of y's and x's
// totals; nearly unbiased: O(1/n)), exact wherever y is proportional to x (a count per visible
// fragment), whether or not any stratum's drawn tiles differ in x.
// The variance is the stratified delete-one jackknife: each chosen tile left out in turn, the
// estimate made again (ratio included) from the rest, v = sum_h (1 - n_h / N_h) (n_h - 1) / n_h
// sum_j (Y_(hj) - mean_j Y_(hj))^2; for the plain estimate it is exactly sum_h w_h s_h^2, and
// with a fitted ratio it also holds the ratio's own uncertainty. A certainty stratum
// (n_h = N_h) adds its sum and nothing to v or df. The interval is the estimate
// +- t(0.975, df) sqrt(v), df = sum (n_h - 1) over the other strata, one less with a fitted
// ratio; its low end no lower than the sum over the chosen tiles (y >= 0: the
// other tiles add nothing negative). `fixed`, a part known whole (not extrapolated), is added
// to all three. `non_sampling`: a bound on an error that is not sampling error (a sampled frame's
// cycles: the pipeline's backlog, tlm/frame_sampler.h), added to both ends (the low end's floor
// included): the interval holds the truth with at least 95 % whenever the bound holds.
// docs/pipeline.md, "Sampled frames", says why it is valid and what it misses.
interval_estimate estimate_total(const tile_sample& s, const std::function<double(int tile)>& y, double fixed = 0,
                                 const tile_auxiliary* auxiliary = nullptr, double non_sampling = 0);

// The 0.975 quantile of Student's t with `df` degrees of freedom (df >= 1; exact to 3
// decimals for df <= 5, the Cornish-Fisher expansion beyond, within 1e-3).
double t_quantile_975(int df);

}  // namespace bumpsim
