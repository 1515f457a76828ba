#include "model/surface/bump_vector_map.h"

#include "model/errors.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace bumpsim {
namespace {

// dh along one axis at index i of n samples, per texel; `h(k)` reads sample k in [0, n).
template <typename Read>
double derivative(int i, int n, border_mode border, Read h) {
    if (n < 2) return 0.0;
    // wrap: (i + 1) mod n and (i - 1) mod n, without a division per texel
    if (border == border_mode::wrap) return 0.5 * (h(i + 1 < n ? i + 1 : 0) - h(i > 0 ? i - 1 : n - 1));
    if (i == 0) return h(1) - h(0);
    if (i == n - 1) return h(n - 1) - h(n - 2);
    return 0.5 * (h(i + 1) - h(i - 1));
}

}  // namespace

tangent_normal_map tangent_normals_from_heights(const float_image& heights, const height_to_normal_options& o) {
    if (heights.empty()) throw user_error("height map has zero size");
    if (!std::isfinite(o.bump_scale)) throw user_error("bump scale is not a finite number");
    for (size_t i = 0; i < heights.values.size(); ++i)
        if (!std::isfinite(heights.values[i]))
            throw user_error("height map texel " + std::to_string(i / heights.channels % heights.width) + ", " +
                              std::to_string(i / heights.channels / heights.width) + " is not a finite number");
    tangent_normal_map out;
    out.width = heights.width;
    out.height = heights.height;
    out.normals.resize(size_t(out.width) * out.height);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            const double du = derivative(x, out.width, o.border, [&](int k) { return double(heights.at(k, y)); });
            const double dv = derivative(y, out.height, o.border, [&](int k) { return double(heights.at(x, k)); });
            out.normals[size_t(y) * out.width + x] = glm::normalize(glm::dvec3(-o.bump_scale * du, -o.bump_scale * dv, 1.0));
        }
    return out;
}

tangent_normal_map tangent_normals_from_rgb(const float_image& rgb, const normal_map_options& o, size_t* zero_texels) {
    if (rgb.empty()) throw user_error("normal map has zero size");
    if (!std::isfinite(o.xy_scale)) throw user_error("normal map scale is not a finite number");
    if (rgb.channels < 3)
        throw user_error("normal map has " + std::to_string(rgb.channels) + " channel(s); it needs RGB");
    tangent_normal_map out;
    out.width = rgb.width;
    out.height = rgb.height;
    out.normals.resize(size_t(out.width) * out.height);
    size_t zeros = 0;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            for (int c = 0; c < 3; ++c)
                if (!std::isfinite(rgb.at(x, y, c)))
                    throw user_error("normal map texel " + std::to_string(x) + ", " + std::to_string(y) +
                                     " is not a finite number");
            const double g = 2.0 * rgb.at(x, y, 1) - 1.0;
            glm::dvec3 n(o.xy_scale * (2.0 * rgb.at(x, y, 0) - 1.0), o.xy_scale * (o.green_up ? -g : g),
                         2.0 * rgb.at(x, y, 2) - 1.0);
            const double len = glm::length(n);
            if (!(len > 1e-6) || !std::isfinite(len)) {
                n = {0.0, 0.0, 1.0};
                ++zeros;
            } else {
                n /= len;
            }
            out.normals[size_t(y) * out.width + x] = n;
        }
    if (zero_texels) *zero_texels = zeros;
    return out;
}

std::vector<polar> polar_bump_map::decoded() const {
    std::vector<polar> out;
    out.reserve(codes.size());
    for (const auto& c : codes) out.push_back(encoding.decode(c));
    return out;
}

polar_bump_map encode_bump_map(const tangent_normal_map& normals, const polar_encoding& encoding) {
    auto check = [](int bits, const char* what) {
        if (bits < 1 || bits > 16)
            throw user_error(std::string(what) + " bits must be in 1..16, not " + std::to_string(bits));
    };
    check(encoding.phi_bits, "phi");
    check(encoding.theta_bits, "theta");
    polar_bump_map out;
    out.width = normals.width;
    out.height = normals.height;
    out.encoding = encoding;
    out.codes.reserve(normals.normals.size());
    for (const auto& n : normals.normals) out.codes.push_back(encoding.encode(to_polar(n)));
    return out;
}

}  // namespace bumpsim
