// A material as a model file describes it: Phong coefficients, a colour texture, a bump map
// (heights or a tangent-space normal map) and its scale. Textures are references (a file or
// embedded bytes), decoded later by the testbench (testbench/scene/surface_maps.h).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim {

struct texture_ref {
    std::string path;               // file on disk, resolved against the model file's folder
    std::vector<uint8_t> encoded;   // or the image file's bytes, embedded in the model (glTF)
    std::string mime_type;          // of `encoded` ("image/png", "image/jpeg")
    std::string description;        // for messages: the path, or "scene.glb image 2"

    bool present() const { return !path.empty() || !encoded.empty(); }
};

enum class bump_kind {
    none,
    height,  // a height map: tangent_normals_from_heights with bump_scale
    normal,  // a tangent-space RGB normal map: tangent_normals_from_rgb, bump_scale scaling x, y
};

struct material {
    std::string name = "default";
    glm::dvec3 base_color{1.0, 1.0, 1.0};  // multiplies the colour texture (OBJ Kd, glTF base colour)
    double ka = 0.1, kd = 1.0, ks = 0.0, shininess = 16.0;
    texture_ref color_map;
    bump_kind bump = bump_kind::none;
    texture_ref bump_map;
    double bump_scale = 1.0;  // height: OBJ -bm; normal map: glTF normalTexture.scale

    bool needs_uv() const { return color_map.present() || bump != bump_kind::none; }
};

}  // namespace bumpsim
