// The `ideal` preset's rasterizer (raster.vectors = per-fragment): L, V and H formed at each
// fragment from the point it shows, the twist from the interpolated tangent; and the viewer
// option (light.viewer) as add_mesh applies it per vertex.
#include "model/render/raster.h"
#include "model/surface/mesh_generators.h"
#include "testbench/scene/scene.h"

#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace bumpsim;

namespace {

// A floor (y = 0, `size` x `size` units about the origin, two triangles; u = x / size + 1/2,
// v = z / size + 1/2), seen obliquely by default, a point light close above it.
struct floor_scene {
    camera cam;
    glm::dvec3 light{0.3, 0.6, 0.2};
    scene_data scene;
    double size = 2.0;

    explicit floor_scene(bool infinite_viewer, double floor_size = 2.0, glm::dvec3 eye = {0.2, 1.1, 2.2},
                         glm::dvec3 target = {0.0, 0.0, 0.0})
        : size(floor_size) {
        plane_options po;
        po.width = po.height = size;
        mesh m = make_plane(po);  // z = 0, normal +z
        transform_mesh(m, glm::rotate(glm::dmat4(1.0), -pi / 2, glm::dvec3(1.0, 0.0, 0.0)));  // y = 0, normal +y
        cam.eye = eye;
        cam.target = target;
        scene.width = scene.height = 64;
        scene.viewer.infinite = infinite_viewer;
        scene_object obj;
        obj.phong.ks = 0.3;
        scene.objects.push_back(obj);
        add_mesh(scene, m, cam, {{scene_light::kind::point, light}}, 0);
    }

    // The point of the floor the centre of pixel (x, y) shows: the eye ray through it meets y = 0.
    glm::dvec3 point_at(int x, int y) const {
        const glm::dmat4 view = glm::lookAt(cam.eye, cam.target, cam.up);
        const glm::dmat4 projection = glm::perspective(radians(cam.fov_y_degrees), double(scene.width) / scene.height,
                                                       cam.near, cam.far);
        const glm::dmat4 inverse = glm::inverse(projection * view);
        const double nx = (x + 0.5) / scene.width * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / scene.height * 2.0;
        const glm::dvec4 far_point = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
        const glm::dvec3 direction = glm::normalize(glm::dvec3(far_point) / far_point.w - cam.eye);
        return cam.eye + direction * (-cam.eye.y / direction.y);
    }
};

std::vector<fragment> rasterize(const scene_data& scene, const raster_options& options) {
    raster_core raster(scene, options);
    std::vector<uint32_t> depth(static_cast<size_t>(options.block_width) * options.block_height);
    std::vector<fragment> out;
    for (int b = 0; b < raster.block_count(); ++b) {
        std::fill(depth.begin(), depth.end(), depth_clear);
        raster.process_block(b, depth.data(), out);
    }
    return out;
}

double distance(const polar& a, const glm::dvec3& b) { return glm::length(to_cartesian(a) - b); }

}  // namespace

TEST_CASE("per-fragment vectors: L, V and H of each fragment are those of the point it shows", "[ideal]") {
    const floor_scene s(false);
    raster_options per_fragment;
    per_fragment.per_fragment_vectors = true;
    per_fragment.interpolation = interpolation_mode::cartesian;
    raster_options per_vertex = per_fragment;
    per_vertex.per_fragment_vectors = false;
    const std::vector<fragment> ideal = rasterize(s.scene, per_fragment), interpolated = rasterize(s.scene, per_vertex);
    REQUIRE(ideal.size() > 1000);
    REQUIRE(ideal.size() == interpolated.size());
    double worst_ideal = 0.0, worst_interpolated = 0.0;
    for (size_t i = 0; i < ideal.size(); ++i) {
        const fragment& f = ideal[i];
        const glm::dvec3 p = s.point_at(f.x, f.y);
        const glm::dvec3 l = glm::normalize(s.light - p);
        const glm::dvec3 h = glm::normalize(l + glm::normalize(s.cam.eye - p));
        worst_ideal = std::max({worst_ideal, distance(f.l[0], l), distance(f.h[0], h)});
        worst_interpolated = std::max({worst_interpolated, distance(interpolated[i].l[0], l),
                                       distance(interpolated[i].h[0], h)});
    }
    CAPTURE(worst_ideal, worst_interpolated);
    // Vertices snapped to 1/256 pixel move the point shown by a few 1e-4 units at most.
    CHECK(worst_ideal < 2e-3);
    // Interpolated across two large triangles, L and H are far off: the error `ideal` removes.
    CHECK(worst_interpolated > 0.05);
}

TEST_CASE("light.viewer = infinite: V is the camera's direction at every vertex and fragment", "[ideal]") {
    const floor_scene local(false), infinite(true);
    const glm::dvec3 v = glm::normalize(infinite.cam.eye - infinite.cam.target);
    CHECK(glm::length(infinite.scene.viewer.direction - v) < 1e-15);
    double local_off = 0.0;
    for (size_t i = 0; i < infinite.scene.vertices.size(); ++i) {
        const scene_vertex& a = infinite.scene.vertices[i];
        CHECK(glm::length(a.half[0] - glm::normalize(a.light[0] + v)) < 1e-12);
        local_off = std::max(local_off, glm::length(local.scene.vertices[i].half[0] - a.half[0]));
    }
    CHECK(local_off > 0.05);  // the local viewer's H does differ
    raster_options per_fragment;
    per_fragment.per_fragment_vectors = true;
    const std::vector<fragment> out = rasterize(infinite.scene, per_fragment);
    REQUIRE(out.size() > 1000);
    double worst = 0.0;
    for (const fragment& f : out) {
        const glm::dvec3 l = glm::normalize(infinite.light - infinite.point_at(f.x, f.y));
        worst = std::max(worst, distance(f.h[0], glm::normalize(l + v)));
    }
    CHECK(worst < 2e-3);
}

TEST_CASE("per-fragment vectors: the twist is the interpolated tangent's about the fragment's N", "[ideal]") {
    // make_sphere's T is e_phi everywhere (w = -1): the twist is +90 degrees wherever N is off
    // the pole. Interpolated as a vector, T leaves e_phi of the fragment's N by the chord of the
    // triangle only; interpolated as an angle it is exactly 90 degrees (tests/tlm/test_twist.cpp).
    sphere_options so;
    so.segments = 96;  // the built-in spheres' (fig12a): the chords are short
    so.rings = 48;
    const mesh m = make_sphere(so);
    camera cam;
    cam.eye = {0.3, -2.8, 1.2};
    cam.up = {0.0, 0.0, 1.0};
    scene_data s;
    s.width = s.height = 64;
    s.objects.resize(1);
    add_mesh(s, m, cam, {{scene_light::kind::directional, {0.0, 0.0, 1.0}}}, 0);
    raster_options per_fragment;
    per_fragment.per_fragment_vectors = true;
    per_fragment.interpolation = interpolation_mode::cartesian;
    per_fragment.every_field = true;  // the sphere has no bump map: the twist only on request
    const std::vector<fragment> out = rasterize(s, per_fragment);
    REQUIRE(out.size() > 500);
    double worst = 0.0;
    int off_pole = 0;
    for (const fragment& f : out) {
        REQUIRE(std::isfinite(f.twist));
        if (f.n.theta < radians(20.0) || f.n.theta > radians(160.0)) continue;
        ++off_pole;
        worst = std::max(worst, std::abs(std::remainder(f.twist - pi / 2, two_pi)));
    }
    CAPTURE(worst);
    CHECK(off_pole > 500);
    CHECK(worst < radians(1.0));
    CHECK(worst > 0.0);  // formed per fragment, not the vertices' angle interpolated
}

TEST_CASE("near-plane clipping: a camera standing on a floor sees all of it below the horizon", "[clipping]") {
    // The eye 1 unit above a 200 x 200 floor of two triangles, looking along it: both triangles
    // reach behind the eye. Before clipping they were dropped whole (no fragment at all).
    const floor_scene s(false, 200.0, {0.0, 1.0, 0.0}, {0.0, 1.0, -10.0});
    raster_options options;
    options.every_field = true;  // the floor has no map: u and v only on request
    raster_core raster(s.scene, options);
    CHECK(raster.counts().triangles_dropped == 0);
    const std::vector<fragment> out = rasterize(s.scene, options);
    const int w = s.scene.width, h = s.scene.height;
    std::vector<int> per_row(h, 0);
    double worst_uv = 0.0;
    for (const fragment& f : out) {
        ++per_row[f.y];
        if (f.y < h / 2 + 4) continue;  // near the horizon the snapped vertices move the point far
        const glm::dvec3 p = s.point_at(f.x, f.y);
        worst_uv = std::max({worst_uv, std::abs(f.u - (p.x / s.size + 0.5)), std::abs(f.v - (p.z / s.size + 0.5))});
    }
    for (int y = 0; y < h / 2; ++y) CHECK(per_row[y] == 0);       // the sky
    for (int y = h / 2 + 4; y < h; ++y) CHECK(per_row[y] == w);   // the floor, every pixel
    CAPTURE(worst_uv);
    CHECK(worst_uv < 5e-4);  // the clipped triangles interpolate as the whole ones would
}
