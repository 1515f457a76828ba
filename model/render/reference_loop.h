// The whole frame as a plain loop over the numeric core, without SystemC: rasterizer core ->
// bump vector sampling -> rotation -> illumination -> framebuffer. The SystemC pipeline must
// produce the same image bit for bit; the speed benchmark times the two against each other.
#pragma once

#include "model/render/block_shading.h"

#include <cstdint>
#include <vector>

namespace bumpsim {

// The RGBA8 framebuffer, row-major, cleared to the background.
std::vector<uint8_t> cleared_framebuffer(const scene_data& scene);

struct reference_result {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width x height x 4
    raster_counts raster;
    op_counts rotation_ops, illumination_ops;
    uint64_t bump_samples = 0, color_samples = 0;
};

reference_result render_reference(const scene_data& scene, const frame_options& options);

}  // namespace bumpsim
