// E7: the paper's rotation takes the bump vector in N's spherical frame (e_theta, e_phi, N); a
// surface's tangent frame (T, B, N) is turned from it by the twist angle. With the correction
// (bvf.twist_correction) a plane whose uv is rotated shades like the unrotated one when its
// bump map describes the same surface; without it, it does not.
#include "model/surface/mesh_generators.h"
#include "model/render/raster.h"
#include "testbench/scene/scene.h"
#include "tlm/pipeline.h"

#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <memory>
#include <string>

using namespace bumpsim;

namespace {

// A plane facing the camera, uv turned by `uv_rotation`, with a constant bump map whose texels
// are the world-space normal `bumped` expressed in the plane's own tangent frame. `tilt_n`
// tilts the plane (its N off the pole, so that e_theta is defined by N, not by convention).
scene_data tilted_plane(double uv_rotation, const glm::dvec3& bumped_world) {
    plane_options po;
    po.nx = po.ny = 2;
    po.uv_rotation = uv_rotation;
    mesh m = make_plane(po);
    transform_mesh(m, glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, std::cos(0.5), std::sin(0.5), 0),
                                 glm::dvec4(0, -std::sin(0.5), std::cos(0.5), 0), glm::dvec4(0, 0, 0, 1)));
    camera cam;
    cam.eye = {0.0, -1.2, 2.6};
    cam.target = {0.0, 0.0, 0.0};
    scene_data s;
    s.name = "twist";
    s.width = s.height = 48;
    scene_object obj;
    obj.name = "plane";
    obj.phong.ks = 0.4;
    s.objects.push_back(obj);
    add_mesh(s, m, cam, {{scene_light::kind::directional, {0.4, -0.5, 0.8}}}, 0);
    // the plane's tangent frame (the same at every vertex of a flat plane)
    const glm::dvec3 n = glm::normalize(m.normals[0]), t = glm::dvec3(m.tangents[0]);
    const glm::dvec3 b = m.tangents[0].w * glm::cross(n, t);
    const glm::dvec3 w = glm::normalize(bumped_world);
    std::vector<glm::dvec3> texels(4 * 4, glm::dvec3(glm::dot(w, t), glm::dot(w, b), glm::dot(w, n)));
    s.bump_maps.push_back(tangent_space_map("constant", 4, 4, texels));
    s.objects[0].bump_map = 0;
    return s;
}

pipeline_config exact_config(bool twist_correction) {
    pipeline_config c;
    c.frame.shading.rotation = "reference";
    c.frame.shading.illumination = "reference";
    c.frame.texture.phi_bits = c.frame.texture.theta_bits = 16;  // texel rounding out of the way
    c.frame.texture.twist_correction = twist_correction;
    return c;
}

int max_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    REQUIRE(a.size() == b.size());
    int d = 0;
    for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
    return d;
}

}  // namespace

TEST_CASE("twist correction: a rotated-uv plane shades like the unrotated one", "[frame][twist]") {
    // the world-space normal the bump map describes: tilted from the plane's normal
    const glm::dvec3 bumped{0.35, -0.2, 0.9};
    const scene_data straight = tilted_plane(0.0, bumped), turned = tilted_plane(radians(70.0), bumped);
    auto on_straight = std::make_unique<pipeline>("on_straight", straight, exact_config(true));
    auto on_turned = std::make_unique<pipeline>("on_turned", turned, exact_config(true));
    auto off_straight = std::make_unique<pipeline>("off_straight", straight, exact_config(false));
    auto off_turned = std::make_unique<pipeline>("off_turned", turned, exact_config(false));
    simulate();
    REQUIRE(on_straight->stats().value("fragments.shaded").count > 1000);
    // corrected: the same image (the twist is interpolated in double precision: allow 1 level)
    CHECK(max_difference(on_straight->image(), on_turned->image()) <= 1);
    // uncorrected: turning the uv turns the bumps' lighting
    CHECK(max_difference(off_straight->image(), off_turned->image()) > 20);
    CHECK(on_turned->stats().value("units.bvf.twist_adds").count ==
          on_turned->stats().value("fragments.bump_fetched").count);
    CHECK(off_turned->stats().value("units.bvf.twist_adds").count == 0);
}

TEST_CASE("twist: every fragment of a sphere, poles included, gets the sphere's constant twist",
          "[frame][twist]") {
    // make_sphere's T is e_phi everywhere (w = -1): the twist is +90 degrees off the poles. A pole
    // vertex's own twist is measured against the phi = 0 frame; the rasterizer must take it from
    // the triangle's other corners, as it does phi.
    sphere_options so;
    so.segments = 12;
    so.rings = 6;
    const mesh m = make_sphere(so);
    camera cam;
    cam.eye = {0.3, -0.8, 3.2};  // looking down on the north pole
    cam.up = {0.0, 0.0, 1.0};
    scene_data s;
    s.width = s.height = 64;
    s.objects.resize(1);
    add_mesh(s, m, cam, {{scene_light::kind::directional, {0.0, 0.0, 1.0}}}, 0);
    raster_options options;
    options.every_field = true;  // the sphere has no bump map: the twist only on request
    raster_core raster(s, options);
    std::vector<uint32_t> depth(4, depth_clear);
    std::vector<fragment> out;
    for (int b = 0; b < raster.block_count(); ++b) {
        std::fill(depth.begin(), depth.end(), depth_clear);
        raster.process_block(b, depth.data(), out);
    }
    REQUIRE(out.size() > 500);
    int near_pole = 0;
    for (const fragment& f : out) {
        INFO("fragment " << f.x << ", " << f.y << " theta " << f.n.theta);
        REQUIRE(std::isfinite(f.twist));
        CHECK(std::abs(std::remainder(f.twist - pi / 2, two_pi)) < 1e-9);
        CHECK(f.handedness == -1);
        if (f.n.theta < radians(30.0)) ++near_pole;
    }
    CHECK(near_pole > 50);  // the pole's triangles were seen
}
