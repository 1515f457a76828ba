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

// The frame's setup made once (the rasterizer's triangle setup and bins, the maps encoded in
// their formats, the units' algorithms; each ROM is generated when first read, i.e. by the
// first render), so that render() is the per-fragment work alone: what the bench times as the
// steady state (`bumpsim bench`). Every render() gives the same result, counts included.
// Keeps a reference to the scene.
class reference_renderer {
public:
    reference_renderer(const scene_data& scene, const frame_options& options);
    reference_result render();

private:
    const scene_data& scene_;
    raster_core raster_;
    raster_counts setup_counts_;  // the triangle setup's, before any block
    frame_textures maps_;
    block_shader shader_;
    // scratch, kept between frames
    std::vector<uint32_t> block_depth_;
    std::vector<int32_t> winner_;
    std::vector<fragment> batch_;
};

// One frame: reference_renderer(scene, options).render().
reference_result render_reference(const scene_data& scene, const frame_options& options);

}  // namespace bumpsim
