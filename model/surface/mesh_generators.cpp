#include "model/surface/mesh_generators.h"

#include "model/numeric/polar.h"
#include "model/surface/tangents.h"

#include <cmath>
#include <string>

namespace bumpsim {

mesh make_plane(const plane_options& o) {
    if (o.nx < 1 || o.ny < 1 || !(o.width > 0.0) || !(o.height > 0.0))
        throw user_error("plane: size and subdivisions must be positive");
    mesh m;
    const double c = std::cos(o.uv_rotation), s = std::sin(o.uv_rotation);
    const double centre = 0.5 * o.uv_repeat;
    for (int j = 0; j <= o.ny; ++j)
        for (int i = 0; i <= o.nx; ++i) {
            const double fx = double(i) / o.nx, fy = double(j) / o.ny;  // fy = 0 at the top
            m.positions.push_back({(fx - 0.5) * o.width, (0.5 - fy) * o.height, 0.0});
            m.normals.push_back({0.0, 0.0, 1.0});
            const double du = fx * o.uv_repeat - centre, dv = fy * o.uv_repeat - centre;
            m.uv.push_back({centre + c * du - s * dv, centre + s * du + c * dv});
        }
    const auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (o.nx + 1) + i); };
    for (int j = 0; j < o.ny; ++j)
        for (int i = 0; i < o.nx; ++i) {
            // (i, j+1) is below (i, j): counter-clockwise seen from +z
            const uint32_t tl = at(i, j), tr = at(i + 1, j), bl = at(i, j + 1), br = at(i + 1, j + 1);
            m.indices.insert(m.indices.end(), {bl, br, tr, bl, tr, tl});
            m.material.insert(m.material.end(), {0, 0});
        }
    generate_tangents(m);
    return m;
}

mesh make_sphere(const sphere_options& o) {
    if (o.segments < 3 || o.rings < 2 || !(o.radius > 0.0))
        throw user_error("sphere: needs radius > 0, segments >= 3, rings >= 2");
    mesh m;
    for (int i = 0; i <= o.rings; ++i) {
        const bool pole = i == 0 || i == o.rings;
        const double theta = pi * i / o.rings;
        for (int j = 0; j < (pole ? o.segments : o.segments + 1); ++j) {
            const double u = pole ? (j + 0.5) / o.segments : double(j) / o.segments;
            const double phi = two_pi * u;
            glm::dvec3 n = pole ? glm::dvec3(0.0, 0.0, i == 0 ? 1.0 : -1.0)
                                : glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                             std::cos(theta));
            m.positions.push_back(o.radius * n);
            m.normals.push_back(n);
            m.uv.push_back({u, double(i) / o.rings});
            m.tangents.push_back({-std::sin(phi), std::cos(phi), 0.0, -1.0});
        }
    }
    // ring 0 has `segments` vertices, rings 1 .. rings-1 have segments + 1, the last `segments`
    const auto at = [&](int i, int j) {
        return static_cast<uint32_t>(i == 0 ? j : o.segments + (i - 1) * (o.segments + 1) + j);
    };
    for (int i = 0; i < o.rings; ++i)
        for (int j = 0; j < o.segments; ++j) {
            const uint32_t a = at(i, j), b = at(i + 1, j);
            if (i == 0) {  // north cap: a is the pole vertex of segment j
                m.indices.insert(m.indices.end(), {a, b, at(1, j + 1)});
            } else if (i == o.rings - 1) {  // south cap: b is the pole vertex of segment j
                m.indices.insert(m.indices.end(), {a, b, at(i, j + 1)});
            } else {  // (a, b, c): down theta, then across phi; (a, c, d)
                const uint32_t c = at(i + 1, j + 1), d = at(i, j + 1);
                m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
            }
        }
    m.material.assign(m.indices.size() / 3, 0);
    return m;
}

mesh make_cube(double size) {
    if (!(size > 0.0)) throw user_error("cube: size must be positive");
    struct face {
        glm::dvec3 normal, right, up;  // right x up = normal
    };
    const face faces[6] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},   {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}},
        {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}},
    };
    const double h = 0.5 * size;
    mesh m;
    for (const face& f : faces) {
        const uint32_t base = static_cast<uint32_t>(m.positions.size());
        const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // (right, up)
        for (const auto& k : corners) {
            m.positions.push_back(h * (f.normal + k[0] * f.right + k[1] * f.up));
            m.normals.push_back(f.normal);
            m.uv.push_back({0.5 * (k[0] + 1.0), 0.5 * (1.0 - k[1])});
        }
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        m.material.insert(m.material.end(), {0, 0});
    }
    generate_tangents(m);
    return m;
}

}  // namespace bumpsim
