// Small scenes with closed-form answers for the SystemC tests.
#pragma once

#include "model/render/scene_data.h"
#include "tlm/pipeline_config.h"

namespace bumpsim::test {

struct quad_options {
    int width = 64, height = 64;
    bool bump_map = true;
    bool color_texture = false;
    double ks = 0.3;
    int lights = 1;  // 1 or 2 directional lights
};

// A full-screen quad (two triangles exactly covering the viewport, w = 1, depth 0.5) with
// normals, light and half vectors that vary over it, and a 16 x 16 bump map of varied normals.
scene_data full_screen_quad(const quad_options& o = {});

// A second, nearer quad over the left half of the screen (object 1, no bump map): the right
// half of the first quad stays visible, the left half is occluded.
void add_occluder(scene_data& s);

// A configuration for 64 x 64 tests: every unit interval 1, fast memories, no cache.
pipeline_config small_config();

}  // namespace bumpsim::test
