#include "model/surface/tangents.h"

#include "model/rotation.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace bumpsim {
namespace {

glm::dvec3 project_unit(const glm::dvec3& v, const glm::dvec3& n) {
    const glm::dvec3 p = v - glm::dot(v, n) * n;
    const double len = glm::length(p);
    return len > 1e-300 ? p / len : glm::dvec3(0.0);
}

}  // namespace

double corner_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return angle_between(b - a, c - a);  // atan2 form: 0 for a zero vector, never NaN
}

void generate_tangents(mesh& m) {
    if (m.normals.size() != m.vertex_count() || m.uv.size() != m.vertex_count())
        throw user_error("tangent generation needs a normal and a texture coordinate per vertex");
    std::vector<glm::dvec3> t_sum(m.vertex_count(), glm::dvec3(0.0));
    std::vector<glm::dvec3> b_sum(m.vertex_count(), glm::dvec3(0.0));
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const uint32_t idx[3] = {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
        const glm::dvec3 e1 = m.positions[idx[1]] - m.positions[idx[0]];
        const glm::dvec3 e2 = m.positions[idx[2]] - m.positions[idx[0]];
        const glm::dvec2 d1 = m.uv[idx[1]] - m.uv[idx[0]];
        const glm::dvec2 d2 = m.uv[idx[2]] - m.uv[idx[0]];
        const double det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-300)) continue;  // no uv area: no direction to give
        // P(u, v) linear over the triangle: e = dP/du * du + dP/dv * dv for both edges.
        const glm::dvec3 dpdu = (e1 * d2.y - e2 * d1.y) / det;
        const glm::dvec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = idx[k];
            const double w = corner_angle(m.positions[v], m.positions[idx[(k + 1) % 3]],
                                          m.positions[idx[(k + 2) % 3]]);
            t_sum[v] += w * project_unit(dpdu, m.normals[v]);
            b_sum[v] += w * project_unit(dpdv, m.normals[v]);
        }
    }
    m.tangents.resize(m.vertex_count());
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::dvec3 n = m.normals[i];
        glm::dvec3 t = project_unit(t_sum[i], n);
        if (glm::dot(t, t) == 0.0) {
            // no uv gradient reached this vertex (or only along N): N's own e_theta direction
            t = frame_of(to_polar(n), nullptr).t;
        }
        const double side = glm::dot(glm::cross(n, t), b_sum[i]);
        m.tangents[i] = glm::dvec4(t, side < 0.0 ? -1.0 : 1.0);
    }
}

double twist_angle(const glm::dvec3& n, const glm::dvec3& t) {
    const reference_frame f = frame_of(to_polar(n), nullptr);
    const glm::dvec3 tp = t - glm::dot(t, f.n) * f.n;
    return wrap_phi(std::atan2(glm::dot(tp, f.b), glm::dot(tp, f.t)));
}

}  // namespace bumpsim
