// PNG output through libpng, in this process: writing frame.png does not load OpenImageIO's
// shared libraries (testbench/scene/image_codec.h), which cost a `bumpsim run` most of its
// start-up. The bytes are those OpenImageIO 2.4 writes for the same image (8-bit gray, gray +
// alpha, RGB or RGBA, zlib level 6 with the default strategy, libpng's default filters, an oFFs
// chunk of 0, 0 pixels), so
// that an image is the same file whichever writer made it (tests/regression holds its hash).
#pragma once

#include "model/surface/image.h"

#include <cstdint>
#include <string>

namespace bumpsim {

// 8-bit pixels in memory, row after row: the first `channels` of each pixel's `pixel_bytes`
// bytes are the image (an RGBA framebuffer written as RGB: channels 3, pixel_bytes 4).
struct image8_view {
    int width = 0, height = 0, channels = 0, pixel_bytes = 0;
    const uint8_t* data = nullptr;

    image8_view(int w, int h, int c, int bytes_per_pixel, const uint8_t* pixels)
        : width(w), height(h), channels(c), pixel_bytes(bytes_per_pixel), data(pixels) {}
    image8_view(const image8& image)  // NOLINT: an image is a view of itself
        : image8_view(image.width, image.height, image.channels, image.channels, image.values.data()) {}

    // Row y's pixels packed, the first `channels` bytes of each, into `out` (width x channels bytes).
    void pack_row(int y, uint8_t* out) const;
};

// The view's pixels as an image of their own.
image8 packed(const image8_view& view);

// "" on success, the reason otherwise (without the file's name).
std::string write_png(const std::string& path, const image8_view& image);

}  // namespace bumpsim
