#include "testbench/scene.h"

#include "model/bump_vector_map.h"
#include "model/mesh_generators.h"
#include "model/procedural_textures.h"
#include "model/tangents.h"
#include "testbench/model_bug.h"
#include "testbench/user_error.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace bumpsim {

const std::vector<std::string>& builtin_scene_names() {
    static const std::vector<std::string> names{"plane", "sphere"};
    return names;
}

void add_mesh(scene_data& scene, const mesh& m, const camera& cam, const glm::dvec3& to_light, int object) {
    const glm::dmat4 view = glm::lookAt(cam.eye, cam.target, cam.up);
    const glm::dmat4 projection = glm::perspective(radians(cam.fov_y_degrees),
                                                   double(scene.width) / scene.height, cam.near, cam.far);
    const glm::dmat4 clip = projection * view;
    const glm::dvec3 l = glm::normalize(to_light);
    const uint32_t base = static_cast<uint32_t>(scene.vertices.size());
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        scene_vertex v;
        v.clip = clip * glm::dvec4(m.positions[i], 1.0);
        if (m.has_uv()) v.uv = m.uv[i];
        v.normal = glm::normalize(m.normals[i]);
        v.light = l;
        v.half = glm::normalize(l + glm::normalize(cam.eye - m.positions[i]));
        scene.vertices.push_back(v);
    }
    for (size_t t = 0; t < m.triangle_count(); ++t)
        scene.triangles.push_back({{base + m.indices[3 * t], base + m.indices[3 * t + 1], base + m.indices[3 * t + 2]},
                                   object});
}

normal_map spherical_frame_map(const std::string& name, int width, int height,
                               const std::vector<glm::dvec3>& tangent_normals, const mesh& m) {
    // The twist and handedness of the first vertex off the poles, checked on every other one.
    double twist = 0.0, w = 1.0;
    bool found = false;
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::dvec3& n = m.normals[i];
        if (std::hypot(n.x, n.y) < 1e-6) continue;  // on a pole e_theta is a convention
        const double ti = twist_angle(n, glm::dvec3(m.tangents[i]));
        const double wi = m.tangents[i].w;
        if (!found) {
            twist = ti;
            w = wi;
            found = true;
        } else if (wi != w || std::abs(std::remainder(ti - twist, two_pi)) > 1e-6) {
            throw model_bug("scene " + name + ": the tangent frame turns against e_theta over the mesh; "
                            "the per-fragment E7 twist is not modelled");
        }
    }
    normal_map out;
    out.name = name;
    out.width = width;
    out.height = height;
    out.texels.reserve(tangent_normals.size());
    for (const glm::dvec3& t : tangent_normals) out.texels.push_back(tangent_to_spherical_frame(to_polar(t), twist, w));
    return out;
}

namespace {

// The grid bump map (Figs. 11, 12) for mesh m, in the rotation's frame.
void add_grid_map(scene_data& scene, const scene_settings& s, const mesh& m) {
    height_to_normal_options o;
    o.bump_scale = s.bump_scale;
    const float_image heights = grid_height_map(s.map_size, s.grid_cells);
    const tangent_normal_map t = tangent_normals_from_heights(heights, o);
    scene.bump_maps.push_back(spherical_frame_map("grid", t.width, t.height, t.normals, m));
    scene.objects.back().bump_map = static_cast<int>(scene.bump_maps.size()) - 1;
}

scene_data empty_scene(const std::string& name, const scene_settings& s) {
    scene_data scene;
    scene.name = name;
    scene.width = s.width;
    scene.height = s.height;
    scene.phong = s.phong;
    return scene;
}

// Fig. 11a: a floor (y up) seen obliquely, the grid repeated three times across it.
scene_data plane_scene(const scene_settings& s) {
    scene_data scene = empty_scene("plane", s);
    plane_options po;
    po.width = 6.0;
    po.height = 12.0;
    po.nx = 6;
    po.ny = 12;
    po.uv_repeat = 3.0;
    mesh m = make_plane(po);
    glm::dmat4 model = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -4.0));
    model = glm::rotate(model, radians(-90.0), glm::dvec3(1.0, 0.0, 0.0));
    transform_mesh(m, model);
    camera cam;
    cam.eye = {0.0, 1.6, 3.4};
    cam.target = {0.0, 0.0, -2.5};
    cam.up = {0.0, 1.0, 0.0};
    cam.fov_y_degrees = 50.0;
    scene.objects.push_back({"plane", -1, -1, {255, 255, 255, 255}});
    add_mesh(scene, m, cam, {0.25, 0.55, -0.8}, 0);
    if (s.bump_map) add_grid_map(scene, s, m);
    return scene;
}

// Fig. 12a: a sphere, z up (the paper's polar axis), u = phi / 2 pi, v = theta / pi.
scene_data sphere_scene(const scene_settings& s) {
    scene_data scene = empty_scene("sphere", s);
    sphere_options so;
    so.segments = 96;
    so.rings = 48;
    const mesh m = make_sphere(so);
    camera cam;
    cam.eye = {0.6, -3.4, 0.9};
    cam.target = {0.0, 0.0, 0.0};
    cam.up = {0.0, 0.0, 1.0};
    cam.fov_y_degrees = 40.0;
    scene.objects.push_back({"sphere", -1, -1, {255, 255, 255, 255}});
    add_mesh(scene, m, cam, {-0.5, -0.7, 0.6}, 0);
    if (s.bump_map) add_grid_map(scene, s, m);
    return scene;
}

}  // namespace

scene_data make_builtin_scene(const std::string& name, const scene_settings& s) {
    if (name == "plane") return plane_scene(s);
    if (name == "sphere") return sphere_scene(s);
    std::string known;
    for (const std::string& n : builtin_scene_names()) known += (known.empty() ? "" : ", ") + n;
    throw user_error("--scene " + name + ": unknown scene (one of: " + known + ")");
}

}  // namespace bumpsim
