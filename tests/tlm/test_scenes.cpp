#include "test_scenes.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace bumpsim::test {

namespace {

scene_vertex corner(double x, double y, double z, double u, double v, const glm::dvec3& n) {
    scene_vertex s;
    s.clip = {x, y, z, 1.0};
    s.uv = {u, v};
    s.normal = glm::normalize(n);
    s.light[0] = glm::normalize(glm::dvec3{0.3, -0.4, 0.85});
    s.half[0] = glm::normalize(s.light[0] + glm::normalize(glm::dvec3{-0.2 * x, -0.2 * y, 1.0}));
    s.light[1] = glm::normalize(glm::dvec3{-0.5, 0.2, 0.7});
    s.half[1] = glm::normalize(s.light[1] + glm::normalize(glm::dvec3{-0.2 * x, -0.2 * y, 1.0}));
    return s;
}

}  // namespace

scene_data full_screen_quad(const quad_options& o) {
    scene_data s;
    s.name = "quad";
    s.width = o.width;
    s.height = o.height;
    s.vertices = {corner(-1, -1, 0.0, 0, 2, {-0.3, -0.2, 1.0}), corner(1, -1, 0.0, 2, 2, {0.4, -0.3, 1.0}),
                  corner(1, 1, 0.0, 2, 0, {0.3, 0.4, 1.0}), corner(-1, 1, 0.0, 0, 0, {-0.2, 0.3, 1.0})};
    s.triangles = {{{0, 1, 2}, 0}, {{0, 2, 3}, 0}};
    scene_object obj;
    obj.name = "quad";
    if (o.bump_map) {
        normal_map m;
        m.name = "test-bumps";
        m.width = m.height = 16;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                m.texels.push_back({two_pi * ((x * 7 + y * 3) % 16) / 16.0, 0.05 * ((x + 2 * y) % 9)});
        s.bump_maps.push_back(m);
        obj.bump_map = 0;
    }
    if (o.color_texture) {
        color_map c;
        c.name = "test-colors";
        c.width = c.height = 8;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                c.texels.push_back({uint8_t(32 * x), uint8_t(32 * y), uint8_t((x ^ y) * 30), 255});
        s.color_maps.push_back(c);
        obj.color_texture = 0;
    }
    obj.phong.ks = o.ks;
    s.objects.push_back(obj);
    s.light_count = o.lights;
    return s;
}

void add_occluder(scene_data& s) {
    const uint32_t base = static_cast<uint32_t>(s.vertices.size());
    const glm::dvec3 n{0.0, 0.0, 1.0};
    s.vertices.push_back(corner(-1, -1, -0.5, 0, 1, n));
    s.vertices.push_back(corner(0, -1, -0.5, 1, 1, n));
    s.vertices.push_back(corner(0, 1, -0.5, 1, 0, n));
    s.vertices.push_back(corner(-1, 1, -0.5, 0, 0, n));
    s.triangles.push_back({{base, base + 1, base + 2}, 1});
    s.triangles.push_back({{base, base + 2, base + 3}, 1});
    scene_object occ;
    occ.name = "occluder";
    occ.color = {200, 180, 160, 255};
    occ.phong = s.objects[0].phong;
    s.objects.push_back(occ);
}

pipeline_config small_config() {
    pipeline_config c;
    c.quantum_cycles = 1000;
    return c;
}

}  // namespace bumpsim::test
