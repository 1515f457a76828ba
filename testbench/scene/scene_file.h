// Scene files (docs/scenes.md): a camera, 1 .. max_lights lights, materials and objects in TOML,
// parsed into a scene_description. The built-in scenes are the same descriptions, written as
// embedded TOML (testbench/scene/scene.cpp), so that one code path (testbench/scene/scene_builder.h) turns
// either into scene_data.
//
// The parser checks everything it can without opening other files: unknown keys, wrong types,
// values out of range, missing required keys, duplicate or undefined material names. Each error
// is a user_error "FILE:LINE:COL: KEY: what is wrong" (KEY as object[1].uv_repeat). Files the
// scene names (images, meshes) are resolved against the scene file's folder here and opened by
// the builder.
#pragma once

#include "model/surface/material.h"
#include "testbench/scene/scene.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace bumpsim {

// A texture or map: an image file (or bytes embedded in a model file), or one of the paper's
// procedural patterns (model/surface/procedural_textures.h).
struct map_source {
    texture_ref file;        // path resolved against the scene's (or model's) folder
    std::string procedural;  // "" (a file), "grid", "fence", "brick", "world"
    int size = 0;            // texels; 0: the pattern's default (grid 256, fence, brick, world 512)
    int cells = 8;                 // grid
    double line_fraction = 0.125;  // grid
    std::string world_image;       // world: the Earth image ("" = xplanet's, or the stand-in)
    std::string where;             // "FILE:LINE: material 'm' bump_map", for messages

    bool present() const { return file.present() || !procedural.empty(); }
};

struct material_description {
    std::string name;
    glm::dvec3 color{1.0, 1.0, 1.0};  // multiplies the colour texture
    double ka = 0.1, kd = 0.6, ks = 0.3, shininess = 16.0;  // the defaults of material.*
    map_source color_texture;
    bump_kind bump = bump_kind::none;  // height (bump_map) or normal (normal_map)
    map_source bump_map;
    double bump_scale = 1.0;
    std::string where;  // "FILE:LINE: material 'm'"

    bool needs_uv() const { return color_texture.present() || bump != bump_kind::none; }
};

struct object_description {
    enum class shape { plane, sphere, cube, mesh };
    shape type = shape::plane;
    std::string name;
    std::string material;  // "" = built-ins: the default material; meshes: the file's own
    // plane
    double plane_width = 2.0, plane_height = 2.0;
    int plane_nx = 1, plane_ny = 1;
    // sphere
    double radius = 1.0;
    int segments = 64, rings = 32;
    // cube
    double cube_size = 2.0;
    // built-ins: texture coordinates scaled by uv_repeat, then turned by uv_rotation_deg
    double uv_repeat = 1.0, uv_rotation_deg = 0.0;
    // mesh
    std::string file;                 // resolved against the scene's folder
    bool drop_degenerate = false;     // degenerate = "drop": dropped with a warning, else an error
    // world transform M = translate * rotate * scale
    glm::dvec3 translate{0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0, 1.0, 1.0};
    bool euler = false;               // rotation: euler_deg (x, then y, then z), or rotate_deg about axis
    glm::dvec3 euler_deg{0.0, 0.0, 0.0};
    double rotate_deg = 0.0;
    glm::dvec3 axis{0.0, 0.0, 1.0};
    std::string where;  // "FILE:LINE: object[i] 'name'"
};

struct scene_description {
    std::string name;
    std::string source;  // the file, or "built-in scene NAME"
    camera cam;
    int width = 512, height = 512;  // [camera] width, height: the frame size (see frame-size rule)
    glm::dvec3 background{0.0, 0.0, 0.0};
    std::vector<scene_light> lights;
    std::vector<material_description> materials;
    std::vector<object_description> objects;
};

// Reads and parses a scene file; relative paths in it are resolved against its folder.
scene_description load_scene_file(const std::string& path);

// Parses scene TOML text. `source` names it in messages (the file, or "built-in scene fig13");
// `folder` ("" or ending in '/') is where relative paths are resolved.
scene_description parse_scene(const std::string& text, const std::string& source, const std::string& folder);

}  // namespace bumpsim
