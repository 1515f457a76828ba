// The built-in scenes of `bumpsim run` (until scene files land): the paper's Fig. 11a (a grid
// bump map on a perspective plane) and Fig. 12a (the same map on a sphere), with a camera and
// one directional light; and the camera-and-light step any scene goes through on its way to the
// pipeline (scene_data, model/scene_data.h).
#pragma once

#include "model/mesh.h"
#include "model/scene_data.h"
#include "tables/table_set.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace bumpsim {

struct scene_settings {
    int width = 512, height = 512;
    bool bump_map = true;   // false: the object has no bump map (no BVF fetch)
    int map_size = 256;     // the grid bump map's edge, texels
    int grid_cells = 8;     // grid cells per map edge
    double bump_scale = 1.0;
    phong_params phong;
};

const std::vector<std::string>& builtin_scene_names();  // "plane", "sphere"
// Throws user_error for an unknown name.
scene_data make_builtin_scene(const std::string& name, const scene_settings& settings);

struct camera {
    glm::dvec3 eye{0.0, 0.0, 3.0}, target{0.0, 0.0, 0.0}, up{0.0, 1.0, 0.0};
    double fov_y_degrees = 45.0;
    double near = 0.1, far = 100.0;
};

// Appends mesh `m` (world space, with normals) as object `object` of `scene`: clip-space
// positions through the camera, per-vertex N, the light direction L (toward the light, the same
// at every vertex) and H = normalize(L + V), V toward the eye.
void add_mesh(scene_data& scene, const mesh& m, const camera& cam, const glm::dvec3& to_light, int object);

// A tangent-space normal map (t, b, n in the mesh's T, B, N frame) re-expressed in the frame the
// paper's rotation uses, (e_theta, e_phi, N) (NOTES.md E7), for a mesh whose tangent frame makes
// the same angle with e_theta everywhere (the built-in plane and sphere). Throws model_bug when
// the mesh's twist is not constant.
normal_map spherical_frame_map(const std::string& name, int width, int height,
                               const std::vector<glm::dvec3>& tangent_normals, const mesh& m);

}  // namespace bumpsim
