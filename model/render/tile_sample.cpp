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

tile_sample::tile_sample(int tile_count, double fraction, uint64_t seed)
    : tile_count_(tile_count), chosen_(static_cast<size_t>(std::max(tile_count, 0)), 0) {
    if (tile_count <= 0) return;
    const int n = std::min(tile_count, std::max(2, static_cast<int>(std::lround(fraction * tile_count))));
    const int strata = std::max(1, n / 2);
    splitmix64 rng{seed};
    std::vector<int> pool;
    for (int h = 0; h < strata; ++h) {
        tile_stratum s;
        s.first = static_cast<int>(int64_t(h) * tile_count / strata);
        s.size = static_cast<int>(int64_t(h + 1) * tile_count / strata) - s.first;
        const int want = std::min(s.size, static_cast<int>(int64_t(h + 1) * n / strata - int64_t(h) * n / strata));
        pool.resize(static_cast<size_t>(s.size));
        for (int i = 0; i < s.size; ++i) pool[static_cast<size_t>(i)] = s.first + i;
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

interval_estimate estimate_total(const tile_sample& s, const std::function<double(int tile)>& y, double fixed,
                                 const tile_auxiliary* auxiliary) {
    const auto x = [&](int t) { return auxiliary ? auxiliary->x(t) : 0.0; };
    struct stratum_sums {
        double n, weight, mean_x, mean_y, sxx, sxy;
    };
    std::vector<stratum_sums> sums;
    double y_st = 0, x_st = 0, observed = 0, pooled_xx = 0, pooled_xy = 0;
    int df = 0;
    for (const tile_stratum& h : s.strata()) {
        const double n = static_cast<double>(h.chosen.size());
        if (n == 0) continue;
        stratum_sums m{n, h.size * double(h.size) * (1.0 - n / h.size) / n, 0, 0, 0, 0};
        for (int t : h.chosen) {
            m.mean_x += x(t) / n;
            m.mean_y += y(t) / n;
            observed += y(t);
        }
        for (int t : h.chosen) {
            m.sxx += (x(t) - m.mean_x) * (x(t) - m.mean_x);
            m.sxy += (x(t) - m.mean_x) * (y(t) - m.mean_y);
        }
        y_st += h.size * m.mean_y;
        x_st += h.size * m.mean_x;
        if (n > 1) {
            pooled_xx += m.weight * m.sxx / (n - 1);
            pooled_xy += m.weight * m.sxy / (n - 1);
            df += static_cast<int>(n) - 1;
        }
        sums.push_back(m);
    }
    const double b = auxiliary && pooled_xx > 0 ? pooled_xy / pooled_xx : 0.0;
    if (auxiliary && pooled_xx > 0) --df;
    const double total = auxiliary ? y_st + b * (auxiliary->total - x_st) : y_st;
    double variance = 0;
    size_t k = 0;
    for (const tile_stratum& h : s.strata()) {
        if (h.chosen.empty()) continue;
        const stratum_sums& m = sums[k++];
        if (m.n < 2) continue;
        double ss = 0;
        for (int t : h.chosen) {
            const double e = y(t) - m.mean_y - b * (x(t) - m.mean_x);
            ss += e * e;
        }
        variance += m.weight * ss / (m.n - 1);
    }
    const double half = df > 0 ? t_quantile_975(df) * std::sqrt(variance) : 0.0;
    return {fixed + total, fixed + std::max(observed, total - half), fixed + std::max(observed, total + half)};
}

}  // namespace bumpsim
