#include "model/surface/image.h"

#include "model/errors.h"

#include <algorithm>
#include <cmath>

namespace bumpsim {

float_image::float_image(int w, int h, int c, float fill)
    : width(w), height(h), channels(c), values(size_t(std::max(w, 0)) * std::max(h, 0) * std::max(c, 0), fill) {}

image8::image8(int w, int h, int c, uint8_t fill)
    : width(w), height(h), channels(c), values(size_t(std::max(w, 0)) * std::max(h, 0) * std::max(c, 0), fill) {}

double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

uint8_t to_unorm8(double v) {
    if (!(v > 0.0)) return 0;  // also NaN
    if (v >= 1.0) return 255;
    return static_cast<uint8_t>(std::floor(v * 255.0 + 0.5));
}

float_image height_channel(const float_image& image) {
    if (image.empty()) throw user_error("image has zero size");
    float_image h(image.width, image.height, 1);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            h.at(x, y) = image.channels < 3
                             ? image.at(x, y, 0)
                             : float(luminance(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)));
    return h;
}

image8 to_rgba8(const float_image& image) {
    if (image.empty()) throw user_error("image has zero size");
    image8 out(image.width, image.height, 4);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            double rgba[4];
            const int c = image.channels;
            if (c <= 2) {
                rgba[0] = rgba[1] = rgba[2] = image.at(x, y, 0);
                rgba[3] = c == 2 ? image.at(x, y, 1) : 1.0;
            } else {
                for (int k = 0; k < 3; ++k) rgba[k] = image.at(x, y, k);
                rgba[3] = c >= 4 ? image.at(x, y, 3) : 1.0;
            }
            for (int k = 0; k < 4; ++k) out.at(x, y, k) = to_unorm8(rgba[k]);
        }
    return out;
}

}  // namespace bumpsim
