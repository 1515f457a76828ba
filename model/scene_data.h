// What a frame is made of, as the pipeline sees it: triangles in clip space with per-vertex
// object-space vectors, objects with their maps, and the maps' contents. Built by the testbench
// (testbench/scene.h); plain data, no camera or file format here.
#pragma once

#include "model/fragment.h"
#include "tables/table_set.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim {

struct scene_vertex {
    glm::dvec4 clip{0.0, 0.0, 0.0, 1.0};  // clip-space position (OpenGL: x, y, z in [-w, w])
    glm::dvec2 uv{0.0, 0.0};              // texture coordinates, repeat addressing
    glm::dvec3 normal{0.0, 0.0, 1.0};     // unit surface normal, object space
    glm::dvec3 light{0.0, 0.0, 1.0};      // unit vector toward the light, object space
    glm::dvec3 half{0.0, 0.0, 1.0};       // unit half vector normalize(L + V), object space
};

struct scene_triangle {
    std::array<uint32_t, 3> v{};  // vertex indices; front faces are counter-clockwise in NDC
    int object = 0;
};

// A bump vector map: the perturbed normal of each texel in the reference frame of the surface
// (x' = e_theta(N), y' = e_phi(N), z' = N), row-major, texel (x, y) at [y * width + x].
// Texture u runs along x (and along e_phi on the surface), v along y (and along e_theta).
struct normal_map {
    std::string name;
    int width = 0, height = 0;
    std::vector<polar> texels;
};

// A color texture, RGBA8, row-major.
struct color_map {
    std::string name;
    int width = 0, height = 0;
    std::vector<rgba8> texels;
};

struct scene_object {
    std::string name;
    int bump_map = -1;       // index into scene_data::bump_maps, -1 = none (no BVF fetch)
    int color_texture = -1;  // index into scene_data::color_maps, -1 = none (constant color)
    rgba8 color{255, 255, 255, 255};
};

struct scene_data {
    std::string name;
    int width = 512, height = 512;
    std::vector<scene_vertex> vertices;
    std::vector<scene_triangle> triangles;
    std::vector<scene_object> objects;
    std::vector<normal_map> bump_maps;
    std::vector<color_map> color_maps;
    phong_params phong;
    rgba8 background{0, 0, 0, 255};
};

}  // namespace bumpsim
