// Images as the surface core sees them: plain row-major, channel-interleaved buffers.
// Texel (x, y) is row y from the top of the image (the first row a file stores), column x from
// the left; texture coordinates map u = (x + 0.5) / width, v = (y + 0.5) / height (v grows
// downward, as in glTF; docs/scenes.md).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bumpsim {

using rgba8 = std::array<uint8_t, 4>;  // same alias as model/render/fragment.h

// Any channel count; 8- and 16-bit files are normalised to [0, 1], float files as stored.
struct float_image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> values;  // [(y * width + x) * channels + c]

    float_image() = default;
    float_image(int w, int h, int c, float fill = 0.0f);
    float at(int x, int y, int c = 0) const { return values[(size_t(y) * width + x) * channels + c]; }
    float& at(int x, int y, int c = 0) { return values[(size_t(y) * width + x) * channels + c]; }
    bool empty() const { return width <= 0 || height <= 0 || channels <= 0; }
};

// 8-bit image, 1..4 channels (colour textures and rendered frames use 3 or 4).
struct image8 {
    int width = 0, height = 0, channels = 0;
    std::vector<uint8_t> values;  // [(y * width + x) * channels + c]

    image8() = default;
    image8(int w, int h, int c, uint8_t fill = 0);
    uint8_t at(int x, int y, int c) const { return values[(size_t(y) * width + x) * channels + c]; }
    uint8_t& at(int x, int y, int c) { return values[(size_t(y) * width + x) * channels + c]; }
    bool empty() const { return width <= 0 || height <= 0 || channels <= 0; }
};

// Rec. 709 luminance weights, applied to the stored values (no sRGB decoding: maps are data).
double luminance(double r, double g, double b);

// The height of each texel: the first channel of a 1- or 2-channel image (grey, grey + alpha),
// the luminance of the first three channels otherwise. One channel out. Throws user_error for
// an empty image.
float_image height_channel(const float_image& image);

// A colour texture as RGBA8: grey -> (g, g, g, 255), grey + alpha, RGB -> alpha 255, RGBA, more
// channels -> the first four. Values are clamped to [0, 1] and rounded to 8 bits.
image8 to_rgba8(const float_image& image);

// 8-bit value of a [0, 1] intensity: clamp, round to nearest.
uint8_t to_unorm8(double v);

}  // namespace bumpsim
