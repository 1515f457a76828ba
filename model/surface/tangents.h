// Tangent frames from texture coordinates, and how a tangent-space bump vector meets the
// paper's rotation, which works in the spherical frame of N (x' = e_theta, y' = e_phi, z' = N;
// docs/errata.md, E7).
#pragma once

#include "model/surface/mesh.h"
#include "model/numeric/polar.h"

#include <glm/vec3.hpp>

namespace bumpsim {

// Per-vertex tangents, MikkTSpace-style: each triangle's tangent and bitangent from its uv
// derivatives (dP/du, dP/dv), projected onto each corner's normal plane, normalised and
// weighted by the corner angle, summed per vertex; T = the sum made orthogonal to N
// (Gram-Schmidt), w = sign((N x T) . sum of bitangents) (+1 when that is zero). Triangles whose
// uv has zero area add nothing; a vertex left without a tangent gets the frame_of(N) e_theta
// direction, w = +1 (docs/scenes.md). Needs normals and uv; replaces m.tangents.
void generate_tangents(mesh& m);

// The angle at corner `a` of triangle (a, b, c), radians; 0 for a zero-length edge.
double corner_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// E7 twist: the angle about N from e_theta(N) to the tangent T (T projected onto N's plane),
// positive toward e_phi, in [0, 2 pi). On a pole e_theta is the phi = 0 one of frame_of().
double twist_angle(const glm::dvec3& n, const glm::dvec3& t);

// tangent_to_spherical_frame(): model/numeric/polar.h (the bump vector fetch applies it per fragment).

}  // namespace bumpsim
