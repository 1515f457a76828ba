#include "testbench/scene/scene.h"

#include "model/surface/tangents.h"
#include "testbench/model_bug.h"
#include "testbench/scene/scene_builder.h"
#include "testbench/scene/scene_file.h"
#include "testbench/user_error.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <map>

namespace bumpsim {

void add_mesh(scene_data& scene, const mesh& m, const camera& cam, const std::vector<scene_light>& lights,
              int object) {
    if (lights.empty() || lights.size() > static_cast<size_t>(max_lights))
        throw model_bug("add_mesh: " + std::to_string(lights.size()) + " lights (1 .. " +
                        std::to_string(max_lights) + ")");
    scene.light_count = static_cast<int>(lights.size());
    const glm::dmat4 view = glm::lookAt(cam.eye, cam.target, cam.up);
    const glm::dmat4 projection = glm::perspective(radians(cam.fov_y_degrees),
                                                   double(scene.width) / scene.height, cam.near, cam.far);
    const glm::dmat4 clip = projection * view;
    const uint32_t base = static_cast<uint32_t>(scene.vertices.size());
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        scene_vertex v;
        v.clip = clip * glm::dvec4(m.positions[i], 1.0);
        if (m.has_uv()) v.uv = m.uv[i];
        v.normal = glm::normalize(m.normals[i]);
        const glm::dvec3 to_eye = glm::normalize(cam.eye - m.positions[i]);
        for (size_t k = 0; k < lights.size(); ++k) {
            const scene_light& light = lights[k];
            v.light[k] = glm::normalize(light.type == scene_light::kind::point ? light.vector - m.positions[i]
                                                                                : light.vector);
            v.half[k] = glm::normalize(v.light[k] + to_eye);
        }
        if (m.has_tangents()) {
            v.twist = twist_angle(v.normal, glm::dvec3(m.tangents[i]));  // poles: model/render/raster.cpp
            v.handedness = m.tangents[i].w < 0.0 ? -1.0 : 1.0;
        }
        scene.vertices.push_back(v);
    }
    for (size_t t = 0; t < m.triangle_count(); ++t)
        scene.triangles.push_back({{base + m.indices[3 * t], base + m.indices[3 * t + 1], base + m.indices[3 * t + 2]},
                                   object});
}

normal_map tangent_space_map(const std::string& name, int width, int height,
                             const std::vector<glm::dvec3>& tangent_normals) {
    normal_map out;
    out.name = name;
    out.width = width;
    out.height = height;
    out.texels.reserve(tangent_normals.size());
    for (const glm::dvec3& t : tangent_normals) out.texels.push_back(to_polar(t));
    return out;
}

namespace {

// The paper's section 6 (docs/errata.md, docs/scenes.md), in the scene file format. Sizes: the maps the paper names
// (256 or 512; the world map 512 x 256), frames of 512 x 512. Grid maps of 512 have bump scale
// 2: the same pattern at twice the resolution has half the slope per texel (docs/scenes.md),
// so that a and b differ in resolution only.

// Fig. 11a (also "plane"): a floor (y up) seen obliquely, the grid repeated three times across it.
constexpr const char* fig11a_text = R"(name = "fig11a"
[camera]
position = [0.0, 1.6, 3.4]
target = [0.0, 0.0, -2.5]
up = [0.0, 1.0, 0.0]
fov_y = 50.0
width = 512
height = 512

[[light]]
type = "directional"
direction = [0.25, 0.55, -0.8]

[[material]]
name = "grid"
ka = 0.1
kd = 0.6
ks = 0.3
shininess = 16.0
bump_map = { procedural = "grid", size = 256, cells = 8 }
bump_scale = 1.0

[[object]]
type = "plane"
name = "plane"
material = "grid"
size = [6.0, 12.0]
segments = [6, 12]
uv_repeat = 3.0
rotate_deg = -90.0
axis = [1.0, 0.0, 0.0]
translate = [0.0, 0.0, -4.0]
)";

// Fig. 11b: the 512 x 512 grid on a longer floor seen from lower down (more oblique).
constexpr const char* fig11b_text = R"(name = "fig11b"
[camera]
position = [0.0, 0.9, 3.4]
target = [0.0, 0.0, -4.0]
up = [0.0, 1.0, 0.0]
fov_y = 50.0
width = 512
height = 512

[[light]]
type = "directional"
direction = [0.25, 0.55, -0.8]

[[material]]
name = "grid"
ka = 0.1
kd = 0.6
ks = 0.3
shininess = 16.0
bump_map = { procedural = "grid", size = 512, cells = 8 }
bump_scale = 2.0

[[object]]
type = "plane"
name = "plane"
material = "grid"
size = [8.0, 24.0]
segments = [8, 24]
uv_repeat = 4.0
rotate_deg = -90.0
axis = [1.0, 0.0, 0.0]
translate = [0.0, 0.0, -8.0]
)";

// Fig. 12a (also "sphere"): a sphere, z up (the paper's polar axis), u = phi / 2 pi,
// v = theta / pi; the north pole is in view.
constexpr const char* fig12a_text = R"(name = "fig12a"
[camera]
position = [0.6, -3.4, 0.9]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, 1.0]
fov_y = 40.0
width = 512
height = 512

[[light]]
type = "directional"
direction = [-0.5, -0.7, 0.6]

[[material]]
name = "grid"
ka = 0.1
kd = 0.6
ks = 0.3
shininess = 16.0
bump_map = { procedural = "grid", size = 256, cells = 8 }
bump_scale = 1.0

[[object]]
type = "sphere"
name = "sphere"
material = "grid"
segments = 96
rings = 48
)";

// Fig. 12b: the same sphere with the 512 x 512 grid.
constexpr const char* fig12b_text = R"(name = "fig12b"
[camera]
position = [0.6, -3.4, 0.9]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, 1.0]
fov_y = 40.0
width = 512
height = 512

[[light]]
type = "directional"
direction = [-0.5, -0.7, 0.6]

[[material]]
name = "grid"
ka = 0.1
kd = 0.6
ks = 0.3
shininess = 16.0
bump_map = { procedural = "grid", size = 512, cells = 8 }
bump_scale = 2.0

[[object]]
type = "sphere"
name = "sphere"
material = "grid"
segments = 96
rings = 48
)";

// Fig. 13: the wooden fence (colour texture and bump map from the same heights) on an upright
// plane, turned 25 degrees about the vertical, light from the upper left.
constexpr const char* fig13_text = R"(name = "fig13"
[camera]
position = [0.0, 0.3, 4.2]
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov_y = 45.0
width = 512
height = 512

[[light]]
type = "directional"
direction = [-0.5, 0.5, 0.7]

[[material]]
name = "fence"
ka = 0.15
kd = 0.75
ks = 0.1
shininess = 8.0
color_texture = "procedural:fence"
bump_map = "procedural:fence"
bump_scale = 4.0

[[object]]
type = "plane"
name = "fence"
material = "fence"
size = [2.8, 2.8]
segments = [4, 4]
rotate_deg = 25.0
axis = [0.0, 1.0, 0.0]
)";

// Fig. 14: brick texture and bump map on a cube, three faces in view.
constexpr const char* fig14_text = R"(name = "fig14"
[camera]
position = [3.0, 2.4, 3.6]
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov_y = 45.0
width = 512
height = 512

[[light]]
type = "directional"
direction = [0.4, 0.8, 0.6]

[[material]]
name = "brick"
ka = 0.15
kd = 0.7
ks = 0.15
shininess = 12.0
color_texture = "procedural:brick"
bump_map = "procedural:brick"
bump_scale = 4.0

[[object]]
type = "cube"
name = "cube"
material = "brick"
size = 2.0
)";

// Fig. 15: the world map (colour and heights from the Earth image, 512 x 256) on a sphere.
constexpr const char* fig15_text = R"(name = "fig15"
[camera]
position = [0.0, -3.3, 1.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, 1.0]
fov_y = 40.0
width = 512
height = 512

[[light]]
type = "directional"
direction = [-0.6, -0.8, 0.5]

[[material]]
name = "world"
ka = 0.1
kd = 0.8
ks = 0.2
shininess = 24.0
color_texture = { procedural = "world", size = 512 }
bump_map = { procedural = "world", size = 512 }
bump_scale = 3.0

[[object]]
type = "sphere"
name = "earth"
material = "world"
segments = 128
rings = 64
)";

const std::map<std::string, std::string>& builtin_texts() {
    static const std::map<std::string, std::string> texts{
        {"fig11a", fig11a_text}, {"fig11b", fig11b_text}, {"fig12a", fig12a_text}, {"fig12b", fig12b_text},
        {"fig13", fig13_text},   {"fig14", fig14_text},   {"fig15", fig15_text}};
    return texts;
}

// The names of the first built-in scenes, kept working.
const std::map<std::string, std::string>& aliases() {
    static const std::map<std::string, std::string> a{{"plane", "fig11a"}, {"sphere", "fig12a"}};
    return a;
}

}  // namespace

const std::vector<std::string>& builtin_scene_names() {
    static const std::vector<std::string> names{"fig11a", "fig11b", "fig12a", "fig12b", "fig13",
                                                "fig14",  "fig15"};
    return names;
}

bool is_builtin_scene(const std::string& name) {
    return builtin_texts().count(name) != 0 || aliases().count(name) != 0;
}

const std::string& builtin_scene_text(const std::string& name) {
    const auto alias = aliases().find(name);
    const auto it = builtin_texts().find(alias == aliases().end() ? name : alias->second);
    if (it == builtin_texts().end()) {
        std::string known;
        for (const std::string& n : builtin_scene_names()) known += (known.empty() ? "" : ", ") + n;
        throw user_error("--scene " + name + ": unknown scene (one of: " + known + "; plane and sphere are "
                         "fig11a and fig12a)");
    }
    return it->second;
}

}  // namespace bumpsim
