// Mesh validation and the built-in objects.
#include "model/surface/mesh.h"
#include "model/surface/mesh_generators.h"
#include "model/numeric/polar.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

using namespace bumpsim;

namespace {

mesh two_triangles() {
    mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.normals.assign(4, {0, 0, 1});
    m.uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.material = {0, 0};
    return m;
}

bool all_finite(const mesh& m) {
    for (const auto& p : m.positions)
        if (!std::isfinite(p.x + p.y + p.z)) return false;
    for (const auto& n : m.normals)
        if (!std::isfinite(n.x + n.y + n.z)) return false;
    for (const auto& t : m.uv)
        if (!std::isfinite(t.x + t.y)) return false;
    for (const auto& t : m.tangents)
        if (!std::isfinite(t.x + t.y + t.z + t.w)) return false;
    return true;
}

// Geometric normal of triangle t (counter-clockwise order).
glm::dvec3 face_normal(const mesh& m, size_t t) {
    const auto& a = m.positions[m.indices[3 * t]];
    return glm::normalize(glm::cross(m.positions[m.indices[3 * t + 1]] - a, m.positions[m.indices[3 * t + 2]] - a));
}

}  // namespace

TEST_CASE("validation rejects NaN and infinite coordinates, naming the vertex") {
    mesh m = two_triangles();
    m.positions[2].y = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_WITH(validate_mesh(m, {false}), Catch::Contains("vertex 2") && Catch::Contains("position"));
    m = two_triangles();
    m.uv[1].x = std::numeric_limits<double>::infinity();
    REQUIRE_THROWS_WITH(validate_mesh(m, {false}), Catch::Contains("vertex 1") && Catch::Contains("texture coordinate"));
}

TEST_CASE("validation rejects indices and material ids out of range") {
    mesh m = two_triangles();
    m.indices[4] = 9;
    REQUIRE_THROWS_WITH(validate_mesh(m, {false}), Catch::Contains("triangle 1") && Catch::Contains("out of range"));
    m = two_triangles();
    m.material[1] = 3;
    REQUIRE_THROWS_WITH(validate_mesh(m, {false}), Catch::Contains("material 3"));
}

TEST_CASE("degenerate triangles are dropped and counted, or an error") {
    mesh m = two_triangles();
    m.positions.push_back({2, 2, 0});
    m.positions.push_back({3, 3, 0});  // collinear with (1, 1, 0)
    m.normals.assign(6, {0, 0, 1});
    m.uv.assign(6, {0, 0});
    m.indices.insert(m.indices.end(), {2, 4, 5, 1, 1, 3});  // zero area; repeated index
    m.material = {0, 0, 0, 0};
    mesh copy = m;
    const auto report = validate_mesh(m, {false});
    CHECK(report.degenerate_dropped == 2);
    CHECK(report.first_degenerate == 2);
    CHECK(m.triangle_count() == 2);
    mesh_validation_options strict;
    strict.degenerate = degenerate_policy::error;
    REQUIRE_THROWS_WITH(validate_mesh(copy, {false}, strict), Catch::Contains("triangle 2 is degenerate"));
}

TEST_CASE("missing texture coordinates on a mapped material: error or documented fallback") {
    mesh m = two_triangles();
    m.uv.clear();
    mesh copy = m;
    REQUIRE_THROWS_WITH(validate_mesh(m, {true}), Catch::Contains("no texture coordinates"));
    CHECK_NOTHROW(validate_mesh(copy, {false}));  // an unmapped material needs none
    mesh_validation_options lenient;
    lenient.missing_uv = missing_uv_policy::drop_maps;
    const auto report = validate_mesh(copy, {true}, lenient);
    REQUIRE(report.materials_without_uv == std::vector<int>{0});
    // per-triangle flags: only triangle 1 lacks uv, and its material 1 is mapped
    mesh partial = two_triangles();
    partial.material = {0, 1};
    REQUIRE_THROWS_WITH(validate_mesh(partial, {false, true}, {}, {0, 1}), Catch::Contains("triangle 1"));
}

TEST_CASE("prepare_mesh fills in normals and tangents, keeps given tangents") {
    mesh m = two_triangles();
    m.normals.clear();
    const auto report = prepare_mesh(m, {false});
    CHECK(report.normals_generated);
    CHECK(report.tangents_generated);
    for (const auto& n : m.normals) CHECK(n.z == Approx(1.0));
    mesh given = two_triangles();
    given.tangents.assign(4, {0.0, 2.0, 0.0, -1.0});  // not unit: normalised, kept
    const auto r2 = prepare_mesh(given, {false});
    CHECK_FALSE(r2.tangents_generated);
    CHECK(given.tangents[0].y == Approx(1.0));
    CHECK(given.tangents[0].w == -1.0);
}

TEST_CASE("plane: grid counts, uv orientation, counter-clockwise faces") {
    plane_options o;
    o.nx = 4;
    o.ny = 3;
    const mesh m = make_plane(o);
    CHECK(m.vertex_count() == 20);
    CHECK(m.triangle_count() == 24);
    for (size_t t = 0; t < m.triangle_count(); ++t) CHECK(face_normal(m, t).z == Approx(1.0));
    // top-left corner (-1, +1) has uv (0, 0): v grows down the image, toward -y
    CHECK(m.positions[0] == glm::dvec3(-1, 1, 0));
    CHECK(m.uv[0] == glm::dvec2(0, 0));
    CHECK(m.uv[19] == glm::dvec2(1, 1));
}

TEST_CASE("sphere: u = phi / 2 pi, v = theta / pi, seam duplicated, poles without NaN") {
    sphere_options o;
    o.segments = 16;
    o.rings = 8;
    const mesh m = make_sphere(o);
    REQUIRE(all_finite(m));
    CHECK(m.vertex_count() == size_t(16 + 7 * 17 + 16));
    CHECK(m.triangle_count() == size_t(2 * 16 * 8 - 2 * 16));
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        const polar p = to_polar(m.normals[i]);
        CHECK(glm::length(m.normals[i]) == Approx(1.0));
        CHECK(m.uv[i].y == Approx(p.theta / pi).margin(1e-12));
        const bool pole = m.uv[i].y == 0.0 || m.uv[i].y == 1.0;
        if (!pole && m.uv[i].x > 1e-9 && m.uv[i].x < 1.0 - 1e-9) CHECK(m.uv[i].x == Approx(p.phi / two_pi));
        CHECK(glm::dot(glm::dvec3(m.tangents[i]), m.normals[i]) == Approx(0.0).margin(1e-12));
    }
    for (int ring = 1; ring < 8; ++ring) {  // seam: column 16 repeats column 0 with u = 1
        const size_t a = 16 + size_t(ring - 1) * 17, b = a + 16;
        CHECK(glm::length(m.positions[a] - m.positions[b]) < 1e-12);
        CHECK(m.uv[a].x == 0.0);
        CHECK(m.uv[b].x == 1.0);
    }
    CHECK(m.normals[0] == glm::dvec3(0, 0, 1));
    CHECK(m.normals[m.vertex_count() - 1] == glm::dvec3(0, 0, -1));
    for (size_t t = 0; t < m.triangle_count(); ++t) {  // outward, counter-clockwise, none degenerate
        const glm::dvec3 centre = (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] +
                                   m.positions[m.indices[3 * t + 2]]) / 3.0;
        CHECK(glm::dot(face_normal(m, t), glm::normalize(centre)) > 0.9);
    }
    mesh copy = m;
    CHECK(validate_mesh(copy, {true}).degenerate_dropped == 0);
}

TEST_CASE("cube: 24 vertices, 12 outward triangles, per-face uv") {
    const mesh m = make_cube(2.0);
    CHECK(m.vertex_count() == 24);
    CHECK(m.triangle_count() == 12);
    for (size_t t = 0; t < 12; ++t) {
        const glm::dvec3 n = face_normal(m, t);
        CHECK(glm::dot(n, m.normals[m.indices[3 * t]]) == Approx(1.0));
        CHECK(glm::dot(n, m.positions[m.indices[3 * t]]) == Approx(1.0));  // face at distance 1
    }
    for (int f = 0; f < 6; ++f) {
        CHECK(m.uv[4 * f] == glm::dvec2(0, 1));
        CHECK(m.uv[4 * f + 2] == glm::dvec2(1, 0));
    }
}

TEST_CASE("a mirroring transform keeps faces counter-clockwise and flips tangent w") {
    mesh m = make_plane();
    const double w_before = m.tangents[0].w;
    transform_mesh(m, glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0)));
    CHECK(m.normals[0].z == Approx(1.0));
    for (size_t t = 0; t < m.triangle_count(); ++t) CHECK(face_normal(m, t).z == Approx(1.0));
    CHECK(m.tangents[0].x == Approx(-1.0));
    CHECK(m.tangents[0].w == -w_before);
}
