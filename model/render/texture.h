// Texture maps as bytes in memory, and how a fetch unit samples them: texel formats (the
// paper's polar bump vector, a Cartesian one, RGBA8 color), memory layouts (linear, tiled,
// Morton) and sampling (nearest, bilinear). Plain C++: the bump vector fetch module reads the
// same bytes through its memory socket and filters them with these same functions.
#pragma once

#include "model/render/scene_data.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim {

enum class texel_format {
    polar,      // phi and theta codes (model/numeric/polar.h polar_encoding), packed little-endian
    cartesian,  // x, y, z as signed 8-bit (code = round(127 c)), 3 bytes
    rgba8,      // color textures
};
enum class texel_layout {
    linear,  // row-major
    tiled,   // square tiles of tile_size texels, row-major tiles, row-major inside a tile
    morton,  // Z-order: x and y bits interleaved (dimensions padded to powers of two)
};
enum class sampling_mode {
    nearest,   // one texel
    bilinear,  // four texels, weights with 8 fraction bits each (16-bit products)
};

texel_format parse_normal_format(const std::string& name);  // "polar" | "cartesian"
texel_layout parse_texel_layout(const std::string& name);
sampling_mode parse_sampling_mode(const std::string& name);
const char* texel_format_name(texel_format f);
const char* texel_layout_name(texel_layout l);
const char* sampling_mode_name(sampling_mode s);

struct texture_options {
    texel_format normal_format = texel_format::polar;
    int phi_bits = 8, theta_bits = 8;  // polar texels
    texel_layout layout = texel_layout::linear;
    int tile_size = 4;  // texels, tiled layout (a power of two)
    sampling_mode sampling = sampling_mode::nearest;
    bool twist_correction = true;  // E7: turn each bump vector by the fragment's twist
};

// Where texel (x, y) lies, in texels from the map's base. index() is inline: every fragment's
// fetch calls it.
class texel_addressing {
public:
    texel_addressing() = default;
    texel_addressing(texel_layout layout, int width, int height, int tile_size);
    uint64_t index(int x, int y) const {
        switch (layout_) {
            case texel_layout::linear:
                return static_cast<uint64_t>(y) * width_ + x;
            case texel_layout::tiled: {
                const uint64_t tile = static_cast<uint64_t>(y / tile_) * tiles_per_row_ + x / tile_;
                return tile * tile_ * tile_ + static_cast<uint64_t>(y % tile_) * tile_ + x % tile_;
            }
            case texel_layout::morton: {
                const uint32_t mask = (1u << low_bits_) - 1u;
                const uint64_t low = spread_bits(x & mask) | (spread_bits(y & mask) << 1);
                const uint64_t high = x_is_wider_ ? (x >> low_bits_) : (y >> low_bits_);
                return (high << (2 * low_bits_)) | low;
            }
        }
        return 0;
    }
    uint64_t texel_count() const { return count_; }  // padded size of the map

private:
    // Bits of v spread to the even positions.
    static uint64_t spread_bits(uint32_t v) {
        uint64_t x = v;
        x = (x | (x << 16)) & 0x0000ffff0000ffffull;
        x = (x | (x << 8)) & 0x00ff00ff00ff00ffull;
        x = (x | (x << 4)) & 0x0f0f0f0f0f0f0f0full;
        x = (x | (x << 2)) & 0x3333333333333333ull;
        x = (x | (x << 1)) & 0x5555555555555555ull;
        return x;
    }

    texel_layout layout_ = texel_layout::linear;
    int width_ = 0, height_ = 0, tile_ = 1;
    int tiles_per_row_ = 0;
    int low_bits_ = 0;      // morton: bits interleaved
    bool x_is_wider_ = true; // morton: which coordinate supplies the bits above
    uint64_t count_ = 0;
};

// A map encoded into memory bytes.
struct encoded_texture {
    std::string name;
    int width = 0, height = 0;
    texel_format format = texel_format::polar;
    polar_encoding encoding;  // polar texels
    // The encoding's code masks and radians per LSB, formed once for every texel's decode (the
    // same doubles as polar_encoding::decode's).
    uint64_t phi_mask = 0, theta_mask = 0;
    double phi_step = 0.0, theta_step = 0.0;
    int texel_bytes = 2;
    texel_addressing addressing;
    std::vector<uint8_t> bytes;

    uint64_t offset(int x, int y) const { return addressing.index(x, y) * texel_bytes; }
};

int texel_bytes_of(texel_format format, const polar_encoding& encoding);
encoded_texture encode_normal_map(const normal_map& map, const texture_options& options);
encoded_texture encode_color_map(const color_map& map, const texture_options& options);

// The texels one sample reads and their weights (sum 65536).
struct sample_taps {
    int count = 0;
    int x[4] = {}, y[4] = {};
    uint32_t weight[4] = {};
};
sample_taps taps_for(int width, int height, double u, double v, sampling_mode mode);

polar decode_normal(const encoded_texture& t, const uint8_t* texel);
// Nearest: the texel's vector. Bilinear: the weighted sum of the four unit vectors,
// renormalised (filtering the angles themselves would break at phi's wrap and at the pole).
polar filter_normal(const encoded_texture& t, const uint8_t* const* texels, const sample_taps& taps);
rgba8 filter_color(const uint8_t* const* texels, const sample_taps& taps);

// Sampling straight from the map's bytes (the plain loop; no memory model).
polar sample_normal(const encoded_texture& t, double u, double v, sampling_mode mode);
rgba8 sample_color(const encoded_texture& t, double u, double v, sampling_mode mode);

}  // namespace bumpsim
