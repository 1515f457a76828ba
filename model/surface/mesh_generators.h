// Built-in objects: plane, sphere, cube. Each comes with normals, uv and tangents, material 0
// on every triangle, counter-clockwise seen from outside. v grows downward in the image.
#pragma once

#include "model/surface/mesh.h"

namespace bumpsim {

// A rectangle in the z = 0 plane, centred on the origin, normal +z, `width` along x and
// `height` along y, cut into nx x ny quads. u runs along +x and v along -y over [0, repeat]
// (image top at +y), then the uv is turned by `uv_rotation` radians about the centre
// (repeat/2, repeat/2): the tangent turns with it. Tangents by generate_tangents.
struct plane_options {
    double width = 2.0, height = 2.0;
    int nx = 1, ny = 1;
    double uv_repeat = 1.0;
    double uv_rotation = 0.0;
};
mesh make_plane(const plane_options& options = {});

// A sphere about the origin, z up (the paper's polar axis): vertex (ring i, column j) at
// theta = pi i / rings, phi = 2 pi j / segments, u = phi / 2 pi, v = theta / pi. The seam
// column j = segments repeats column 0 with u = 1; each pole has one vertex per segment at
// u = (j + 0.5) / segments, the pole's triangles are single triangles (no zero-area quads).
// Vertex order: north pole (segments), rings 1 .. rings-1 (segments + 1 each), south pole.
// Analytic normals (the unit position) and tangents T = e_phi at the vertex's u (on the
// poles too), w = -1 (B = dP/dv = e_theta = -(N x e_phi)).
struct sphere_options {
    double radius = 1.0;
    int segments = 64;  // columns around phi, >= 3
    int rings = 32;     // rows from pole to pole, >= 2
};
mesh make_sphere(const sphere_options& options = {});

// An axis-aligned cube of edge `size` centred on the origin: 24 vertices (4 per face, so that
// each face has its own normal and uv), 12 triangles. Each face's uv covers [0, 1]^2 with u
// along the face's "right" and v along its "down" (docs/scenes.md lists them).
mesh make_cube(double size = 2.0);

}  // namespace bumpsim
