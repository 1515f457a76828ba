// Tangent frames from uv, and the E7 twist between a surface tangent and N's spherical frame.
#include "model/surface/mesh_generators.h"
#include "model/rotation.h"
#include "model/surface/tangents.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>

using namespace bumpsim;

TEST_CASE("plane with rotated uv: tangents come out rotated, handedness kept") {
    for (double degrees_ : {0.0, 30.0, 90.0, 145.0, -60.0}) {
        plane_options o;
        o.nx = o.ny = 2;
        o.uv_rotation = radians(degrees_);
        const mesh m = make_plane(o);
        for (size_t i = 0; i < m.vertex_count(); ++i) {
            const glm::dvec3 t(m.tangents[i]);
            CHECK(t.x == Approx(std::cos(o.uv_rotation)).margin(1e-12));
            CHECK(t.y == Approx(std::sin(o.uv_rotation)).margin(1e-12));
            CHECK(t.z == Approx(0.0).margin(1e-12));
            CHECK(m.tangents[i].w == -1.0);  // B = dP/dv points down the image, N x T up it
        }
        // the twist from e_theta(+z) = +x is the uv rotation itself
        CHECK(twist_angle(m.normals[0], glm::dvec3(m.tangents[0])) ==
              Approx(wrap_phi(o.uv_rotation)).margin(1e-12));
    }
}

TEST_CASE("generated tangents on a sphere match the analytic e_phi, without NaN at the poles") {
    sphere_options o;
    o.segments = 48;
    o.rings = 24;
    mesh m = make_sphere(o);
    const mesh analytic = m;
    generate_tangents(m);
    double worst = 0.0;
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::dvec4 t = m.tangents[i];
        REQUIRE(std::isfinite(t.x + t.y + t.z + t.w));
        CHECK(glm::length(glm::dvec3(t)) == Approx(1.0));
        CHECK(t.w == analytic.tangents[i].w);
        worst = std::max(worst, angle_between(glm::dvec3(t), glm::dvec3(analytic.tangents[i])));
    }
    // off the poles the flat facets' dP/du are chords around e_phi; at a pole vertex e_phi is
    // taken half a segment from the phi of its u (its one triangle's chord): within a segment
    CHECK(worst < two_pi / o.segments);
}

TEST_CASE("twist: on the lat-long sphere T = e_phi, 90 degrees from e_theta") {
    const mesh m = make_sphere();
    for (size_t i = 0; i < m.vertex_count(); i += 37) {
        if (std::abs(m.normals[i].z) > 0.999) continue;  // poles: e_theta is frame_of's phi = 0 one
        CHECK(twist_angle(m.normals[i], glm::dvec3(m.tangents[i])) == Approx(pi / 2).margin(1e-9));
    }
}

TEST_CASE("a tangent-space vector moved to N's spherical frame is the same world vector") {
    const glm::dvec3 normals[] = {glm::normalize(glm::dvec3(0.3, -0.5, 0.8)), {0, 0, 1}, {0, 0, -1},
                                  glm::normalize(glm::dvec3(-1, 0.2, -0.1))};
    const polar bumps[] = {{radians(20), radians(15)}, {radians(200), radians(40)}, {0.0, 0.0}};
    for (const glm::dvec3& n : normals)
        for (double tangent_angle : {0.0, 1.0, 2.5, 4.0})
            for (double w : {1.0, -1.0})
                for (const polar& bump : bumps) {
                    const reference_frame f = frame_of(to_polar(n), nullptr);
                    const glm::dvec3 t = std::cos(tangent_angle) * f.t + std::sin(tangent_angle) * f.b;
                    const glm::dvec3 b = w * glm::cross(n, t);
                    const glm::dvec3 c = to_cartesian(bump);
                    const glm::dvec3 world = c.x * t + c.y * b + c.z * n;
                    const polar s = tangent_to_spherical_frame(bump, twist_angle(n, t), w);
                    const glm::dvec3 sc = to_cartesian(s);
                    const glm::dvec3 world2 = sc.x * f.t + sc.y * f.b + sc.z * f.n;
                    CHECK(glm::length(world - world2) < 1e-12);
                }
}

TEST_CASE("corner angles never NaN, even for a zero-length edge") {
    CHECK(corner_angle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}) == Approx(pi / 2));
    CHECK(corner_angle({0, 0, 0}, {0, 0, 0}, {0, 1, 0}) == 0.0);
}
