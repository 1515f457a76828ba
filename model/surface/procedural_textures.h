// The paper's textures and bump maps (section 6), made procedurally and deterministically: the
// same arguments give the same bits on every run. Heights are in [0, 1] (one channel), colours
// RGBA8 with alpha 255. All of them tile (wrap) horizontally; grid, fence and brick vertically
// too. docs/scenes.md describes each pattern.
#pragma once

#include "model/surface/image.h"

#include <cstdint>

namespace bumpsim {

struct procedural_surface {
    image8 color;        // RGBA8
    float_image height;  // one channel, [0, 1]
};

// Figs. 11-12: a grid of raised lines, `cells` x `cells` cells; the lines are centred on texel
// columns and rows k * size / cells and have a raised-cosine cross-section `line_fraction` of
// the cell pitch wide (height 1 on the centre texel, 0 between lines).
float_image grid_height_map(int size, int cells = 8, double line_fraction = 0.125);

// Fig. 13: six vertical planks with dark gaps and two horizontal rails, with wood grain.
// Heights: gaps 0, planks 0.7, rails 1, bevelled edges; grain adds up to +-0.03.
procedural_surface wooden_fence(int size = 512);

// Fig. 14: running-bond bricks (rows size/16 texels high, bricks twice as long, odd rows shifted
// half a brick) in grey mortar size/128 texels thick. Heights: mortar 0.1, brick faces 1 with a
// bevel one mortar width wide and a little roughness; colours vary per brick.
procedural_surface brick_wall(int size = 512);

// Fig. 15 stand-in when the Earth image is absent: lat-long continents from periodic value
// noise (sea level at the noise's 65th percentile: 65 % sea), blue sea, green-brown-white land,
// polar ice beyond 75 degrees of latitude. Heights: sea 0, land 0.2 .. 1 with the noise.
procedural_surface world_stand_in(int width = 512, int height = 256);

// The world map's height derived from an Earth colour image (RGB(A)8, lat-long): a texel is sea
// when blue dominates (b > r + 0.04 and b > g, in [0, 1] units) and gets height 0; land gets
// 0.2 + 0.8 * its Rec. 709 luminance; then a 3 x 3 box filter (wrapping in x, clamped in y)
// softens JPEG noise. Throws user_error for an image with fewer than 3 channels.
float_image height_from_earth_colour(const image8& earth);

// Deterministic hash of a lattice point to [0, 1) (splitmix64 of the packed coordinates).
double lattice_hash(int64_t x, int64_t y, uint64_t seed);

}  // namespace bumpsim
