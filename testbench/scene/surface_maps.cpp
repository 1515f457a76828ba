#include "testbench/scene/surface_maps.h"

#include "model/errors.h"
#include "testbench/scene/image_files.h"

namespace bumpsim {

polar_bump_map bump_map_from_heights(const float_image& heights, double bump_scale, const bump_map_options& options,
                                     const std::string& what) {
    try {
        height_to_normal_options h;
        h.bump_scale = bump_scale;
        h.border = options.border;
        return encode_bump_map(tangent_normals_from_heights(height_channel(heights), h), options.encoding);
    } catch (const user_error& e) {
        throw user_error(what + ": " + e.what());
    }
}

polar_bump_map load_bump_map(const material& m, const bump_map_options& options) {
    const texture_ref& t = m.bump_map;
    const std::string what = t.description.empty() ? t.path : t.description;
    if (m.bump == bump_kind::none) throw user_error("material '" + m.name + "' has no bump map");
    const float_image image = read_texture(t);
    if (m.bump == bump_kind::height) return bump_map_from_heights(image, m.bump_scale, options, what);
    try {
        normal_map_options n;
        n.green_up = options.green_up;
        n.xy_scale = m.bump_scale;
        return encode_bump_map(tangent_normals_from_rgb(image, n), options.encoding);
    } catch (const user_error& e) {
        throw user_error(what + ": " + e.what());
    }
}

image8 load_color_texture(const texture_ref& t) {
    const float_image image = read_texture(t);
    return to_rgba8(image);  // read_texture has rejected empty images
}

}  // namespace bumpsim
