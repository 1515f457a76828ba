#include "model/surface/procedural_textures.h"

#include "model/errors.h"
#include "model/numeric/polar.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace bumpsim {
namespace {

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

double mix(double a, double b, double t) { return a + (b - a) * t; }

// i modulo n in [0, n) for n > 0 (one division).
int64_t wrap_index(int64_t i, int64_t n) {
    const int64_t r = i % n;
    return r < 0 ? r + n : r;
}

// Value noise on a lattice of `px` x `py` cells, periodic in both (x, y in lattice units).
double value_noise(double x, double y, int64_t px, int64_t py, uint64_t seed) {
    const double fx = std::floor(x), fy = std::floor(y);
    const int64_t x0 = wrap_index(int64_t(fx), px), y0 = wrap_index(int64_t(fy), py);
    const int64_t x1 = x0 + 1 == px ? 0 : x0 + 1, y1 = y0 + 1 == py ? 0 : y0 + 1;  // the next lattice lines, wrapped
    const double tx = smoothstep(0.0, 1.0, x - fx), ty = smoothstep(0.0, 1.0, y - fy);
    return mix(mix(lattice_hash(x0, y0, seed), lattice_hash(x1, y0, seed), tx),
               mix(lattice_hash(x0, y1, seed), lattice_hash(x1, y1, seed), tx), ty);
}

// Fractal sum of `octaves` value-noise octaves, periodic over [0, 1)^2, about [0, 1].
double fbm(double u, double v, int base_cells_x, int base_cells_y, int octaves, uint64_t seed) {
    double sum = 0.0, amplitude = 0.5, norm = 0.0;
    for (int o = 0; o < octaves; ++o) {
        const int64_t cx = int64_t(base_cells_x) << o, cy = int64_t(base_cells_y) << o;
        sum += amplitude * value_noise(u * cx, v * cy, cx, cy, seed + 977 * o);
        norm += amplitude;
        amplitude *= 0.5;
    }
    return sum / norm;
}

void put(image8& img, int x, int y, double r, double g, double b) {
    img.at(x, y, 0) = to_unorm8(r);
    img.at(x, y, 1) = to_unorm8(g);
    img.at(x, y, 2) = to_unorm8(b);
    img.at(x, y, 3) = 255;
}

void check_size(int w, int h, const char* what) {
    if (w < 8 || h < 8 || w > 16384 || h > 16384)
        throw user_error(std::string(what) + ": size must be 8..16384 texels");
}

// Distance from x to the nearest multiple of `pitch`.
double distance_to_line(double x, double pitch) {
    const double m = std::fmod(x, pitch);
    return std::min(m, pitch - m);
}

}  // namespace

double lattice_hash(int64_t x, int64_t y, uint64_t seed) {
    uint64_t z = seed ^ (uint64_t(x) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(y) * 0xC2B2AE3D27D4EB4Full);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1.0p-53;
}

float_image grid_height_map(int size, int cells, double line_fraction) {
    check_size(size, size, "grid bump map");
    if (cells < 1 || !(line_fraction > 0.0 && line_fraction < 1.0))
        throw user_error("grid bump map: needs cells >= 1 and 0 < line_fraction < 1");
    const double pitch = double(size) / cells, half_width = 0.5 * line_fraction * pitch;
    auto ridge = [&](double c) {
        const double d = distance_to_line(c, pitch);
        return d < half_width ? 0.5 * (1.0 + std::cos(pi * d / half_width)) : 0.0;
    };
    // The ridge across x = c and the one across y = c are the same function of c: computed once
    // per column and row, not per texel.
    std::vector<double> ridges(static_cast<size_t>(size));
    for (int c = 0; c < size; ++c) ridges[size_t(c)] = ridge(c);
    float_image h(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) h.at(x, y) = float(std::max(ridges[size_t(x)], ridges[size_t(y)]));
    return h;
}

procedural_surface wooden_fence(int size) {
    check_size(size, size, "wooden fence");
    procedural_surface s{image8(size, size, 4), float_image(size, size, 1)};
    const double pitch = size / 6.0, gap = 0.06 * pitch, bevel = std::max(1.5, 0.02 * pitch);
    const double rails[2][2] = {{0.18, 0.28}, {0.72, 0.82}};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double px = x + 0.5, py = y + 0.5, u = px / size, v = py / size;
            const int plank = int(px / pitch);
            const double edge = distance_to_line(px, pitch) - 0.5 * gap;  // to the gap's edge
            const double plank_in = smoothstep(0.0, bevel, edge);
            double rail_in = 0.0;
            for (const auto& r : rails)
                rail_in = std::max(rail_in, smoothstep(0.0, bevel, std::min(py - r[0] * size, r[1] * size - py)));
            // grain runs along the board: vertical on planks, horizontal on rails
            const bool on_rail = rail_in > 0.0;
            const double along = on_rail ? u : v, across = on_rail ? v : u;
            const double n = fbm(u, v, 4, 16, 4, 11 + (on_rail ? 100 : plank));
            const double grain = 0.5 + 0.5 * std::sin(two_pi * (across * 48.0 + 3.0 * n) + 2.0 * along);
            const double board = std::max(plank_in * 0.7, rail_in);
            s.height.at(x, y) = float(std::clamp(board + (board > 0.0 ? 0.03 * (grain - 0.5) * 2.0 : 0.0), 0.0, 1.0));
            const double shade = (0.75 + 0.25 * grain) * (0.9 + 0.1 * lattice_hash(plank, on_rail, 5));
            const double lit = std::max(std::max(plank_in, rail_in), 0.15);  // dark in the gaps
            put(s.color, x, y, 0.62 * shade * lit, 0.42 * shade * lit, 0.24 * shade * lit);
        }
    return s;
}

procedural_surface brick_wall(int size) {
    check_size(size, size, "brick wall");
    procedural_surface s{image8(size, size, 4), float_image(size, size, 1)};
    const double row_h = size / 16.0, brick_w = 2.0 * row_h, mortar = std::max(1.0, size / 128.0);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            const int row = int(py / row_h);
            const double sx = px + (row % 2 ? 0.5 * brick_w : 0.0);
            const int col = int(std::floor(sx / brick_w)) % int(size / brick_w);
            // distance to the mortar joint's edge (joints centred on the lattice lines)
            const double d = std::min(distance_to_line(sx, brick_w), distance_to_line(py, row_h)) - 0.5 * mortar;
            const double face = smoothstep(0.0, mortar, d);
            const double rough = fbm(px / size, py / size, 32, 32, 3, 23) - 0.5;
            s.height.at(x, y) = float(std::clamp(0.1 + 0.9 * face + 0.04 * rough * face, 0.0, 1.0));
            const double tone = 0.8 + 0.3 * lattice_hash(col, row, 7) + 0.15 * rough;
            if (face > 0.0)
                put(s.color, x, y, mix(0.7, 0.62 * tone, face), mix(0.68, 0.25 * tone, face), mix(0.64, 0.18 * tone, face));
            else
                put(s.color, x, y, 0.7 + 0.1 * rough, 0.68 + 0.1 * rough, 0.64 + 0.1 * rough);
        }
    return s;
}

procedural_surface world_stand_in(int width, int height) {
    check_size(width, height, "world map stand-in");
    procedural_surface s{image8(width, height, 4), float_image(width, height, 1)};
    std::vector<double> noise(size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) noise[size_t(y) * width + x] = fbm((x + 0.5) / width, (y + 0.5) / height, 8, 4, 6, 31);
    // sea level at the 65th percentile: 65 % of the map is sea, whatever the noise's spread
    std::vector<double> sorted = noise;
    const size_t k = sorted.size() * 65 / 100;
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    const double sea_level = sorted[k];
    const double top = *std::max_element(noise.begin(), noise.end());
    const double bottom = *std::min_element(noise.begin(), noise.end());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double n = noise[size_t(y) * width + x];
            const double latitude = std::abs(0.5 - (y + 0.5) / height) * 180.0;  // degrees from the equator
            if (n < sea_level) {
                const double depth = (sea_level - n) / std::max(sea_level - bottom, 1e-12);
                s.height.at(x, y) = 0.0f;
                put(s.color, x, y, 0.05, mix(0.32, 0.14, depth), mix(0.62, 0.42, depth));
            } else {
                const double t = (n - sea_level) / std::max(top - sea_level, 1e-12);
                s.height.at(x, y) = float(0.2 + 0.8 * t);
                if (t > 0.6)
                    put(s.color, x, y, mix(0.5, 0.95, (t - 0.6) / 0.4), mix(0.4, 0.95, (t - 0.6) / 0.4), mix(0.25, 0.95, (t - 0.6) / 0.4));
                else
                    put(s.color, x, y, mix(0.2, 0.5, t / 0.6), mix(0.5, 0.4, t / 0.6), mix(0.15, 0.25, t / 0.6));
            }
            if (latitude > 75.0) put(s.color, x, y, 0.92, 0.94, 0.97);
        }
    return s;
}

float_image height_from_earth_colour(const image8& earth) {
    if (earth.empty()) throw user_error("Earth image has zero size");
    if (earth.channels < 3) throw user_error("Earth image needs RGB channels");
    const int w = earth.width, h = earth.height;
    float_image raw(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double r = earth.at(x, y, 0) / 255.0, g = earth.at(x, y, 1) / 255.0, b = earth.at(x, y, 2) / 255.0;
            const bool sea = b > r + 0.04 && b > g;
            raw.at(x, y) = sea ? 0.0f : float(0.2 + 0.8 * luminance(r, g, b));
        }
    float_image out(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double sum = 0.0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    sum += raw.at(int(wrap_index(x + dx, w)), std::clamp(y + dy, 0, h - 1));
            out.at(x, y) = float(sum / 9.0);
        }
    return out;
}

}  // namespace bumpsim
