#include "model/render/texture.h"
#include "model/errors.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace bumpsim {

texel_format parse_normal_format(const std::string& name) {
    if (name == "polar") return texel_format::polar;
    if (name == "cartesian") return texel_format::cartesian;
    throw user_error("unknown bump vector format '" + name + "' (one of: polar, cartesian)");
}

texel_layout parse_texel_layout(const std::string& name) {
    if (name == "linear") return texel_layout::linear;
    if (name == "tiled") return texel_layout::tiled;
    if (name == "morton") return texel_layout::morton;
    throw user_error("unknown texel layout '" + name + "' (one of: linear, tiled, morton)");
}

sampling_mode parse_sampling_mode(const std::string& name) {
    if (name == "nearest") return sampling_mode::nearest;
    if (name == "bilinear") return sampling_mode::bilinear;
    throw user_error("unknown sampling mode '" + name + "' (one of: nearest, bilinear)");
}

const char* texel_format_name(texel_format f) {
    switch (f) {
        case texel_format::polar: return "polar";
        case texel_format::cartesian: return "cartesian";
        case texel_format::rgba8: return "rgba8";
    }
    return "?";
}

const char* texel_layout_name(texel_layout l) {
    switch (l) {
        case texel_layout::linear: return "linear";
        case texel_layout::tiled: return "tiled";
        case texel_layout::morton: return "morton";
    }
    return "?";
}

const char* sampling_mode_name(sampling_mode s) {
    return s == sampling_mode::nearest ? "nearest" : "bilinear";
}

namespace {

int ceil_log2(int n) {
    int b = 0;
    while ((1 << b) < n) ++b;
    return b;
}

int wrap_texel(int i, int n) {
    i %= n;
    return i < 0 ? i + n : i;
}

}  // namespace

texel_addressing::texel_addressing(texel_layout layout, int width, int height, int tile_size)
    : layout_(layout), width_(width), height_(height), tile_(std::max(1, tile_size)) {
    switch (layout) {
        case texel_layout::linear:
            count_ = static_cast<uint64_t>(width) * height;
            break;
        case texel_layout::tiled: {
            tiles_per_row_ = (width + tile_ - 1) / tile_;
            const int tile_rows = (height + tile_ - 1) / tile_;
            count_ = static_cast<uint64_t>(tiles_per_row_) * tile_rows * tile_ * tile_;
            break;
        }
        case texel_layout::morton: {
            const int bx = ceil_log2(width), by = ceil_log2(height);
            low_bits_ = std::min(bx, by);
            x_is_wider_ = bx >= by;
            count_ = uint64_t{1} << (bx + by);
            break;
        }
    }
}

int texel_bytes_of(texel_format format, const polar_encoding& encoding) {
    switch (format) {
        case texel_format::polar: return (encoding.phi_bits + encoding.theta_bits + 7) / 8;
        case texel_format::cartesian: return 3;
        case texel_format::rgba8: return 4;
    }
    return 0;
}

namespace {

encoded_texture empty_texture(const std::string& name, int w, int h, texel_format format,
                              const texture_options& o) {
    encoded_texture t;
    t.name = name;
    t.width = w;
    t.height = h;
    t.format = format;
    t.encoding.phi_bits = o.phi_bits;
    t.encoding.theta_bits = o.theta_bits;
    t.phi_mask = (uint64_t{1} << t.encoding.phi_bits) - 1;
    t.theta_mask = (uint64_t{1} << t.encoding.theta_bits) - 1;
    t.phi_step = t.encoding.phi_step();
    t.theta_step = t.encoding.theta_step();
    t.texel_bytes = texel_bytes_of(format, t.encoding);
    t.addressing = texel_addressing(o.layout, w, h, o.tile_size);
    t.bytes.assign(t.addressing.texel_count() * t.texel_bytes, 0);
    return t;
}

void put_le(uint8_t* p, uint64_t value, int bytes) {
    for (int i = 0; i < bytes; ++i) p[i] = static_cast<uint8_t>(value >> (8 * i));
}

uint64_t get_le(const uint8_t* p, int bytes) {
    if (bytes == 2) return p[0] | static_cast<uint64_t>(p[1]) << 8;  // the paper's 16-bit texel
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
    return v;
}

int8_t snorm8(double c) {
    return static_cast<int8_t>(std::clamp(std::floor(c * 127.0 + 0.5), -127.0, 127.0));
}

}  // namespace

encoded_texture encode_normal_map(const normal_map& map, const texture_options& o) {
    if (o.normal_format == texel_format::rgba8)
        throw model_bug("a bump vector map is polar or cartesian");
    encoded_texture t = empty_texture(map.name, map.width, map.height, o.normal_format, o);
    const polar* previous = nullptr;  // a texel whose bits equal the one before it has its code
    polar_encoding::code c;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const polar& n = map.texels[static_cast<size_t>(y) * map.width + x];
            uint8_t* p = &t.bytes[t.offset(x, y)];
            if (t.format == texel_format::polar) {
                if (!previous || std::memcmp(&n, previous, sizeof n) != 0) c = t.encoding.encode(n);
                previous = &n;
                put_le(p, c.phi | (static_cast<uint64_t>(c.theta) << t.encoding.phi_bits),
                       t.texel_bytes);
            } else {
                const glm::dvec3 v = to_cartesian(n);
                p[0] = static_cast<uint8_t>(snorm8(v.x));
                p[1] = static_cast<uint8_t>(snorm8(v.y));
                p[2] = static_cast<uint8_t>(snorm8(v.z));
            }
        }
    return t;
}

encoded_texture encode_color_map(const color_map& map, const texture_options& o) {
    encoded_texture t = empty_texture(map.name, map.width, map.height, texel_format::rgba8, o);
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const rgba8& c = map.texels[static_cast<size_t>(y) * map.width + x];
            std::copy(c.begin(), c.end(), &t.bytes[t.offset(x, y)]);
        }
    return t;
}

namespace {

// u - floor(u), exactly; a u in (0, 2^31) (the common case) by truncation, without floor's tests.
double fraction(double u) {
    if (u > 0.0 && u < 2147483648.0) return u - static_cast<double>(static_cast<int32_t>(u));
    return u - std::floor(u);
}

// The texel nearest sampling reads at (u, v), repeat addressing.
void nearest_texel(int width, int height, double u, double v, int& x, int& y) {
    const double fu = fraction(u), fv = fraction(v);
    x = std::min(width - 1, static_cast<int>(fu * width));
    y = std::min(height - 1, static_cast<int>(fv * height));
}

}  // namespace

sample_taps taps_for(int width, int height, double u, double v, sampling_mode mode) {
    sample_taps s;
    if (mode == sampling_mode::nearest) {
        s.count = 1;
        nearest_texel(width, height, u, v, s.x[0], s.y[0]);
        s.weight[0] = 65536;
        return s;
    }
    const double fu = fraction(u), fv = fraction(v);  // repeat
    const double px = fu * width - 0.5, py = fv * height - 0.5;
    const double x0 = std::floor(px), y0 = std::floor(py);
    const uint32_t wx = static_cast<uint32_t>(std::floor((px - x0) * 256.0 + 0.5));
    const uint32_t wy = static_cast<uint32_t>(std::floor((py - y0) * 256.0 + 0.5));
    const int xa = wrap_texel(static_cast<int>(x0), width), xb = wrap_texel(xa + 1, width);
    const int ya = wrap_texel(static_cast<int>(y0), height), yb = wrap_texel(ya + 1, height);
    s.count = 4;
    s.x[0] = xa; s.y[0] = ya; s.weight[0] = (256 - wx) * (256 - wy);
    s.x[1] = xb; s.y[1] = ya; s.weight[1] = wx * (256 - wy);
    s.x[2] = xa; s.y[2] = yb; s.weight[2] = (256 - wx) * wy;
    s.x[3] = xb; s.y[3] = yb; s.weight[3] = wx * wy;
    return s;
}

namespace {

// A polar texel's vector: phi's code in the low bits of the little-endian word, theta's above;
// t.encoding.decode of the codes, with the steps formed once (encoded_texture::phi_step).
inline polar decode_polar(const encoded_texture& t, const uint8_t* texel) {
    const uint64_t raw = get_le(texel, t.texel_bytes);
    const uint32_t phi = static_cast<uint32_t>(raw & t.phi_mask);
    const uint32_t theta = static_cast<uint32_t>((raw >> t.encoding.phi_bits) & t.theta_mask);
    return {phi * t.phi_step, theta * t.theta_step};
}

polar decode_cartesian(const uint8_t* texel) {
    const glm::dvec3 v{static_cast<int8_t>(texel[0]) / 127.0, static_cast<int8_t>(texel[1]) / 127.0,
                       static_cast<int8_t>(texel[2]) / 127.0};
    return to_polar(v);
}

// decode_normal, inline: every fetch's.
inline polar decode_texel(const encoded_texture& t, const uint8_t* texel) {
    return t.format == texel_format::polar ? decode_polar(t, texel) : decode_cartesian(texel);
}

}  // namespace

polar decode_normal(const encoded_texture& t, const uint8_t* texel) { return decode_texel(t, texel); }

polar filter_normal(const encoded_texture& t, const uint8_t* const* texels, const sample_taps& taps) {
    if (taps.count == 1) return decode_texel(t, texels[0]);
    glm::dvec3 sum{0.0};
    for (int i = 0; i < taps.count; ++i)
        sum += static_cast<double>(taps.weight[i]) * to_cartesian(decode_texel(t, texels[i]));
    return to_polar(sum);
}

rgba8 filter_color(const uint8_t* const* texels, const sample_taps& taps) {
    rgba8 c{};
    for (int ch = 0; ch < 4; ++ch) {
        uint64_t acc = 32768;
        for (int i = 0; i < taps.count; ++i) acc += static_cast<uint64_t>(taps.weight[i]) * texels[i][ch];
        c[ch] = static_cast<uint8_t>(std::min<uint64_t>(255, acc >> 16));
    }
    return c;
}

namespace {

// The bytes of the one texel nearest sampling reads (the texel taps_for names).
const uint8_t* nearest_texel_bytes(const encoded_texture& t, double u, double v) {
    int x, y;
    nearest_texel(t.width, t.height, u, v, x, y);
    return &t.bytes[t.offset(x, y)];
}

// Bilinear: the four taps, filtered.
template <class Filter>
auto sample_bilinear(const encoded_texture& t, double u, double v, Filter f) {
    const sample_taps taps = taps_for(t.width, t.height, u, v, sampling_mode::bilinear);
    const uint8_t* texels[4];
    for (int i = 0; i < taps.count; ++i) texels[i] = &t.bytes[t.offset(taps.x[i], taps.y[i])];
    return f(texels, taps);
}

// Bilinear bump vectors. Not inlined: sample_normal's nearest path (every fragment's, with the
// paper's maps) then saves no registers for it.
[[gnu::noinline]] polar sample_bilinear_normal(const encoded_texture& t, double u, double v) {
    return sample_bilinear(t, u, v, [&](const uint8_t* const* p, const sample_taps& s) {
        return filter_normal(t, p, s);
    });
}

}  // namespace

// Nearest sampling takes its one texel without forming taps: what filter_normal and
// filter_color give for one tap of weight 65536 (the texel's vector; its bytes).
polar sample_normal(const encoded_texture& t, double u, double v, sampling_mode mode) {
    if (mode == sampling_mode::nearest) {
        return decode_texel(t, nearest_texel_bytes(t, u, v));
    }
    return sample_bilinear_normal(t, u, v);
}

rgba8 sample_color(const encoded_texture& t, double u, double v, sampling_mode mode) {
    if (mode == sampling_mode::nearest) {
        rgba8 c;
        std::memcpy(c.data(), nearest_texel_bytes(t, u, v), c.size());
        return c;
    }
    return sample_bilinear(t, u, v, filter_color);
}

}  // namespace bumpsim
