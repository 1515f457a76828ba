// The whole frame as a plain loop over the numeric core, without SystemC: rasterizer core ->
// bump vector sampling -> rotation -> illumination -> framebuffer. The SystemC pipeline must
// produce the same image bit for bit; the speed benchmark times the two against each other.
#pragma once

#include "model/render/raster.h"
#include "model/render/scene_data.h"
#include "model/render/shading.h"
#include "model/render/texture.h"

#include <cstdint>
#include <vector>

namespace bumpsim {

struct frame_options {
    raster_options raster;
    texture_options texture;
    shading_options shading;
};

// The scene's maps encoded in the configured formats and layout: what the memories hold.
struct frame_textures {
    std::vector<encoded_texture> bump_maps;
    std::vector<encoded_texture> color_maps;
};
frame_textures encode_textures(const scene_data& scene, const texture_options& options);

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
