#include "model/surface/mesh.h"

#include "model/surface/tangents.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace bumpsim {
namespace {

bool finite(const glm::dvec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::dvec4& v) { return finite(glm::dvec3(v)) && std::isfinite(v.w); }

template <typename V>
void check_finite(const std::vector<V>& values, const char* what) {
    for (size_t i = 0; i < values.size(); ++i)
        if (!finite(values[i]))
            throw user_error(std::string("vertex ") + std::to_string(i) + ": " + what +
                              " is not a finite number (NaN or infinite)");
}

void check_size(size_t size, size_t expected, const char* what) {
    if (size != 0 && size != expected)
        throw user_error(std::string(what) + ": " + std::to_string(size) + " entries for " +
                          std::to_string(expected) + " vertices");
}

bool degenerate(const mesh& m, size_t t, double tolerance) {
    const uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1], c = m.indices[3 * t + 2];
    if (a == b || b == c || a == c) return true;
    const glm::dvec3 e0 = m.positions[b] - m.positions[a];
    const glm::dvec3 e1 = m.positions[c] - m.positions[a];
    const glm::dvec3 e2 = m.positions[c] - m.positions[b];
    const double longest = std::max({glm::dot(e0, e0), glm::dot(e1, e1), glm::dot(e2, e2)});
    return !(glm::length(glm::cross(e0, e1)) > tolerance * longest);
}

void normalise_frames(mesh& m) {
    for (size_t i = 0; i < m.normals.size(); ++i) {
        const double len = glm::length(m.normals[i]);
        if (!(len > 0.0)) throw user_error("vertex " + std::to_string(i) + ": normal has zero length");
        m.normals[i] /= len;
    }
    for (size_t i = 0; i < m.tangents.size(); ++i) {
        glm::dvec3 t(m.tangents[i]);
        if (!m.normals.empty()) t -= glm::dot(t, m.normals[i]) * m.normals[i];
        const double len = glm::length(t);
        if (!(len > 1e-12))
            throw user_error("vertex " + std::to_string(i) +
                              ": tangent has zero length or is parallel to the normal");
        const double w = m.tangents[i].w;
        if (std::abs(std::abs(w) - 1.0) > 1e-3)
            throw user_error("vertex " + std::to_string(i) + ": tangent w is " + std::to_string(w) +
                              ", not +1 or -1");
        m.tangents[i] = glm::dvec4(t / len, w > 0.0 ? 1.0 : -1.0);
    }
}

void drop_triangles(mesh& m, std::vector<uint8_t>& uv_missing, const std::vector<uint8_t>& drop) {
    size_t out = 0;
    for (size_t t = 0; t < drop.size(); ++t) {
        if (drop[t]) continue;
        for (int k = 0; k < 3; ++k) m.indices[3 * out + k] = m.indices[3 * t + k];
        m.material[out] = m.material[t];
        if (!uv_missing.empty()) uv_missing[out] = uv_missing[t];
        ++out;
    }
    m.indices.resize(3 * out);
    m.material.resize(out);
    if (!uv_missing.empty()) uv_missing.resize(out);
}

}  // namespace

mesh_validation_report validate_mesh(mesh& m, const std::vector<bool>& material_needs_uv,
                                     const mesh_validation_options& options,
                                     const std::vector<uint8_t>& triangle_uv_missing) {
    mesh_validation_report report;
    const size_t nv = m.vertex_count();
    if (m.indices.size() % 3 != 0)
        throw user_error(std::to_string(m.indices.size()) + " indices is not a whole number of triangles");
    const size_t nt = m.triangle_count();
    if (nt == 0) throw user_error("the mesh has no triangles");
    check_size(m.normals.size(), nv, "normals");
    check_size(m.uv.size(), nv, "texture coordinates");
    check_size(m.tangents.size(), nv, "tangents");
    if (m.material.size() != nt)
        throw user_error(std::to_string(m.material.size()) + " material ids for " + std::to_string(nt) +
                          " triangles");
    if (!triangle_uv_missing.empty() && triangle_uv_missing.size() != nt)
        throw user_error("uv-missing flags do not match the triangles");
    check_finite(m.positions, "position");
    check_finite(m.normals, "normal");
    check_finite(m.uv, "texture coordinate");
    check_finite(m.tangents, "tangent");
    for (size_t t = 0; t < nt; ++t) {
        for (int k = 0; k < 3; ++k)
            if (m.indices[3 * t + k] >= nv)
                throw user_error("triangle " + std::to_string(t) + ": vertex index " +
                                  std::to_string(m.indices[3 * t + k]) + " out of range (" +
                                  std::to_string(nv) + " vertices)");
        if (m.material[t] < 0 || size_t(m.material[t]) >= material_needs_uv.size())
            throw user_error("triangle " + std::to_string(t) + ": material " + std::to_string(m.material[t]) +
                              " out of range (" + std::to_string(material_needs_uv.size()) + " materials)");
    }
    normalise_frames(m);

    std::vector<uint8_t> uv_missing = triangle_uv_missing;
    std::vector<uint8_t> drop(nt, 0);
    for (size_t t = 0; t < nt; ++t) {
        if (!degenerate(m, t, options.degenerate_tolerance)) continue;
        if (options.degenerate == degenerate_policy::error)
            throw user_error("triangle " + std::to_string(t) + " is degenerate (zero area)");
        if (report.degenerate_dropped++ == 0) report.first_degenerate = t;
        drop[t] = 1;
    }
    if (report.degenerate_dropped == nt) throw user_error("every triangle of the mesh is degenerate");

    std::vector<bool> listed(material_needs_uv.size(), false);
    for (size_t t = 0; t < nt; ++t) {  // messages name the triangle as given
        if (drop[t]) continue;
        const bool missing = !m.has_uv() || (!uv_missing.empty() && uv_missing[t]);
        const int mat = m.material[t];
        if (!missing || !material_needs_uv[mat] || listed[mat]) continue;
        if (options.missing_uv == missing_uv_policy::error)
            throw user_error("triangle " + std::to_string(t) + " has no texture coordinates, but its material " +
                              std::to_string(mat) + " has a texture or bump map");
        listed[mat] = true;
        report.materials_without_uv.push_back(mat);
    }
    std::sort(report.materials_without_uv.begin(), report.materials_without_uv.end());
    if (report.degenerate_dropped) drop_triangles(m, uv_missing, drop);
    return report;
}

mesh_validation_report prepare_mesh(mesh& m, const std::vector<bool>& material_needs_uv,
                                    const mesh_validation_options& options,
                                    const std::vector<uint8_t>& triangle_uv_missing) {
    mesh_validation_report report = validate_mesh(m, material_needs_uv, options, triangle_uv_missing);
    if (m.normals.empty()) {
        compute_vertex_normals(m);
        report.normals_generated = true;
        if (!m.tangents.empty()) normalise_frames(m);  // orthogonalise the file's tangents
    }
    if (m.has_uv() && !m.has_tangents()) {
        generate_tangents(m);
        report.tangents_generated = true;
    }
    return report;
}

void compute_vertex_normals(mesh& m) {
    std::vector<glm::dvec3> sum(m.vertex_count(), glm::dvec3(0.0));
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const uint32_t idx[3] = {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
        const glm::dvec3 face = glm::cross(m.positions[idx[1]] - m.positions[idx[0]],
                                           m.positions[idx[2]] - m.positions[idx[0]]);
        const double len = glm::length(face);
        if (!(len > 0.0)) continue;
        for (int k = 0; k < 3; ++k)
            sum[idx[k]] += corner_angle(m.positions[idx[k]], m.positions[idx[(k + 1) % 3]],
                                        m.positions[idx[(k + 2) % 3]]) * face / len;
    }
    m.normals.resize(m.vertex_count());
    for (size_t i = 0; i < sum.size(); ++i) {
        const double len = glm::length(sum[i]);
        m.normals[i] = len > 0.0 ? sum[i] / len : glm::dvec3(0.0, 0.0, 1.0);
    }
}

void append_mesh(mesh& a, const mesh& b) {
    if (a.positions.empty()) {
        a = b;
        return;
    }
    auto agree = [](bool ha, bool hb, const char* what) {
        if (ha != hb) throw user_error(std::string("cannot merge a mesh with ") + what + " and one without");
    };
    agree(!a.normals.empty(), !b.normals.empty(), "normals");
    agree(a.has_uv(), b.has_uv(), "texture coordinates");
    agree(a.has_tangents(), b.has_tangents(), "tangents");
    const uint32_t base = static_cast<uint32_t>(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    a.uv.insert(a.uv.end(), b.uv.begin(), b.uv.end());
    a.tangents.insert(a.tangents.end(), b.tangents.begin(), b.tangents.end());
    for (uint32_t i : b.indices) a.indices.push_back(base + i);
    a.material.insert(a.material.end(), b.material.begin(), b.material.end());
}

void transform_mesh(mesh& m, const glm::dmat4& model) {
    const glm::dmat3 linear(model);
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
    const bool mirror = glm::determinant(linear) < 0.0;
    for (auto& p : m.positions) p = glm::dvec3(model * glm::dvec4(p, 1.0));
    for (auto& n : m.normals) n = glm::normalize(normal_matrix * n);
    for (size_t i = 0; i < m.tangents.size(); ++i) {
        glm::dvec3 t = linear * glm::dvec3(m.tangents[i]);
        if (!m.normals.empty()) t -= glm::dot(t, m.normals[i]) * m.normals[i];
        m.tangents[i] = glm::dvec4(glm::normalize(t), mirror ? -m.tangents[i].w : m.tangents[i].w);
    }
    if (mirror)
        for (size_t t = 0; t < m.triangle_count(); ++t) std::swap(m.indices[3 * t + 1], m.indices[3 * t + 2]);
}

}  // namespace bumpsim
