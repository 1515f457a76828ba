// A material's maps, from their files to what the pipeline stores: the bump map (heights or an
// RGB normal map) as a polar bump vector map, the colour texture as RGBA8.
#pragma once

#include "model/surface/bump_vector_map.h"
#include "model/surface/material.h"

namespace bumpsim {

struct bump_map_options {
    polar_encoding encoding;                // phi and theta bits, 8 + 8 by default
    border_mode border = border_mode::wrap; // height gradients at the map's edges
    bool green_up = true;                   // normal maps: glTF / OpenGL convention
};

// The material's bump map (m.bump must not be none): read through OpenImageIO; heights are the
// first channel or the luminance (height_channel) and go through tangent_normals_from_heights
// with m.bump_scale; normal maps through tangent_normals_from_rgb (scale on x, y). Throws
// user_error naming the texture when it is missing, unreadable, of zero size, has NaN texels,
// or is a normal map of fewer than 3 channels.
polar_bump_map load_bump_map(const material& m, const bump_map_options& options = {});

// The same from heights already in memory (procedural maps); errors name `what`.
polar_bump_map bump_map_from_heights(const float_image& heights, double bump_scale, const bump_map_options& options,
                                     const std::string& what);

// The material's colour texture as RGBA8 (to_rgba8). Same errors as load_bump_map.
image8 load_color_texture(const texture_ref& t);

}  // namespace bumpsim
