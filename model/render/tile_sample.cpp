#include "model/render/tile_sample.h"

#include "model/errors.h"

#include <algorithm>
#include <cmath>

namespace bumpsim {

namespace {

// splitmix64: a small generator whose stream is the same on every platform (std's
// distributions are not).
struct splitmix64 {
    uint64_t state;
    uint64_t next() {
        uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, n) (multiply-shift; the bias is below 2^-32 for the counts used here).
    uint32_t below(uint32_t n) { return static_cast<uint32_t>(((next() >> 32) * n) >> 32); }
};

}  // namespace

tile_sample::tile_sample(int tile_count, double fraction, uint64_t seed, int certain_head, int certain_tail,
                         const std::vector<uint8_t>& edge)
    : tile_count_(tile_count), chosen_(static_cast<size_t>(std::max(tile_count, 0)), 0) {
    if (tile_count <= 0) return;
    if (!edge.empty() && edge.size() != static_cast<size_t>(tile_count)) throw model_bug("tile_sample: one edge flag per tile");
    const int head = std::clamp(certain_head, 0, tile_count), tail = std::clamp(certain_tail, 0, tile_count - head);
    const auto take_all = [&](int first, int size) {  // a certainty stratum: every tile, booked whole
        if (size <= 0) return;
        tile_stratum s;
        s.first = first;
        s.size = size;
        for (int t = first; t < first + size; ++t) {
            s.chosen.push_back(t);
            chosen_[static_cast<size_t>(t)] = 1;
        }
        chosen_count_ += size;
        certain_count_ += size;
        strata_.push_back(std::move(s));
    };
    take_all(0, head);
    const int rest = tile_count - head - tail;
    if (rest > 0) {
        std::vector<int> edges, steady, all;
        for (int t = head; t < head + rest; ++t) {
            all.push_back(t);
            (!edge.empty() && edge[static_cast<size_t>(t)] ? edges : steady).push_back(t);
        }
        const int n = std::min(rest, std::max(2, static_cast<int>(std::lround(fraction * rest))));
        uint64_t rng_state = seed;
        const double e = static_cast<double>(edges.size()), st = static_cast<double>(steady.size());
        if (edges.size() < 2 || steady.size() < 2 || n < 4) {
            draw(all, n, false, rng_state);
        } else {  // n shared out, at least 2 to each kind and no more than it has
            const int n_edges = std::clamp(static_cast<int>(std::lround(n * edge_rate * e / (edge_rate * e + st))),
                                           std::max(2, n - static_cast<int>(steady.size())),
                                           std::min(static_cast<int>(edges.size()), n - 2));
            draw(edges, n_edges, true, rng_state);
            draw(steady, n - n_edges, true, rng_state);
        }
    }
    take_all(tile_count - tail, tail);
}

void tile_sample::draw(const std::vector<int>& tiles, int n, bool listed, uint64_t& rng_state) {
    const int count = static_cast<int>(tiles.size());
    const int strata = std::max(1, n / 2);
    splitmix64 rng{rng_state};
    std::vector<int> pool;
    for (int h = 0; h < strata; ++h) {
        const int begin = static_cast<int>(int64_t(h) * count / strata), end = static_cast<int>(int64_t(h + 1) * count / strata);
        tile_stratum s;
        s.first = tiles[static_cast<size_t>(begin)];
        s.size = end - begin;
        if (listed) s.tiles.assign(tiles.begin() + begin, tiles.begin() + end);
        const int want = std::min(s.size, static_cast<int>(int64_t(h + 1) * n / strata - int64_t(h) * n / strata));
        pool.assign(tiles.begin() + begin, tiles.begin() + end);
        for (int i = 0; i < want; ++i) {  // partial Fisher-Yates: `want` distinct tiles
            const int j = i + static_cast<int>(rng.below(static_cast<uint32_t>(s.size - i)));
            std::swap(pool[static_cast<size_t>(i)], pool[static_cast<size_t>(j)]);
            s.chosen.push_back(pool[static_cast<size_t>(i)]);
            chosen_[static_cast<size_t>(pool[static_cast<size_t>(i)])] = 1;
        }
        std::sort(s.chosen.begin(), s.chosen.end());
        chosen_count_ += want;
        strata_.push_back(std::move(s));
    }
    rng_state = rng.state;
}

tile_grid::tile_grid(int height, int band_rows) : bands((height + band_rows - 1) / band_rows), rows(band_rows) {}

double t_quantile_975(int df) {
    if (df < 1) throw model_bug("t_quantile_975: df < 1");
    static const double exact[] = {12.706, 4.303, 3.182, 2.776, 2.571};
    if (df <= 5) return exact[df - 1];
    const double z = 1.959963984540054, v = df;
    const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z, z9 = z7 * z * z;
    return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
           (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v) +
           (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / (92160 * v * v * v * v);
}

namespace {

// The estimate of the total from the tiles `kept` (per stratum, a subset of its chosen tiles):
// sum_h N_h ybar_h + b (X - sum_h N_h xbar_h), b the auxiliary's known slope or, fitted, the
// combined ratio y_st / x_st of the stratified estimates (then the estimate is X y_st / x_st);
// b = 0 without an auxiliary. Also gives the sum of y over the kept tiles.
struct stratified_total {
    double total = 0, observed = 0;
};

stratified_total auxiliary_estimate(const std::vector<tile_stratum>& strata, const std::vector<std::vector<int>>& kept,
                                    const std::function<double(int)>& y, const std::function<double(int)>& x,
                                    const tile_auxiliary* auxiliary) {
    stratified_total r;
    double y_st = 0, x_st = 0;
    for (size_t h = 0; h < strata.size(); ++h) {
        const std::vector<int>& units = kept[h];
        const double n = static_cast<double>(units.size()), size = strata[h].size;
        if (n == 0) continue;
        double sum_x = 0, sum_y = 0;
        for (int t : units) {
            sum_x += x(t);
            sum_y += y(t);
        }
        r.observed += sum_y;
        y_st += size * sum_y / n;
        x_st += size * sum_x / n;
    }
    const double b = !auxiliary ? 0.0 : auxiliary->slope ? *auxiliary->slope : x_st > 0 ? y_st / x_st : 0.0;
    r.total = auxiliary ? y_st + b * (auxiliary->total - x_st) : y_st;
    return r;
}

}  // namespace

interval_estimate estimate_total(const tile_sample& s, const std::function<double(int tile)>& y, double fixed,
                                 const tile_auxiliary* auxiliary, double non_sampling) {
    if (!(non_sampling >= 0)) throw model_bug("estimate_total: a negative non-sampling bound");
    const auto x = [&](int t) { return auxiliary ? auxiliary->x(t) : 0.0; };
    const std::vector<tile_stratum>& strata = s.strata();
    std::vector<std::vector<int>> kept;
    for (const tile_stratum& h : strata) kept.push_back(h.chosen);
    const stratified_total full = auxiliary_estimate(strata, kept, y, x, auxiliary);

    // The stratified delete-one jackknife: each chosen tile left out in turn (its stratum's
    // others standing for it) and the estimate made again, slope and all;
    // v = sum_h (1 - n_h / N_h) (n_h - 1) / n_h sum_j (Y_(hj) - mean_j Y_(hj))^2.
    double variance = 0;
    int df = 0;
    for (size_t h = 0; h < strata.size(); ++h) {
        const std::vector<int>& chosen = strata[h].chosen;
        const double n = static_cast<double>(chosen.size()), size = strata[h].size;
        if (n < 2 || n == size) continue;  // n == size: a certainty stratum, no sampling error
        df += static_cast<int>(n) - 1;
        std::vector<double> left_out;
        for (size_t j = 0; j < chosen.size(); ++j) {
            kept[h] = chosen;
            kept[h].erase(kept[h].begin() + static_cast<std::ptrdiff_t>(j));
            left_out.push_back(auxiliary_estimate(strata, kept, y, x, auxiliary).total);
        }
        kept[h] = chosen;
        double mean = 0, ss = 0;
        for (double v : left_out) mean += v / n;
        for (double v : left_out) ss += (v - mean) * (v - mean);
        variance += (1.0 - n / size) * (n - 1) / n * ss;
    }
    if (auxiliary && !auxiliary->slope && df > 1) --df;  // the fitted ratio
    const double half = df > 0 ? t_quantile_975(df) * std::sqrt(variance) : 0.0;
    const double total = full.total, observed = full.observed;
    return {fixed + total, fixed + std::max(observed, total - half) - non_sampling,
            fixed + std::max(observed, total + half) + non_sampling};
}

}  // namespace bumpsim
