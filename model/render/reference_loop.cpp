#include "model/render/reference_loop.h"

#include <algorithm>
#include <cstring>

namespace bumpsim {

std::vector<uint8_t> cleared_framebuffer(const scene_data& scene) {
    std::vector<uint8_t> fb(static_cast<size_t>(scene.width) * scene.height * 4);
    // The first pixel, then the pixels done so far copied after themselves (a few block copies).
    std::memcpy(fb.data(), scene.background.data(), 4);
    for (size_t done = 4; done < fb.size(); done *= 2)
        std::memcpy(fb.data() + done, fb.data(), std::min(done, fb.size() - done));
    return fb;
}

reference_renderer::reference_renderer(const scene_data& scene, const frame_options& options)
    : scene_(scene),
      raster_(scene, options.raster),
      setup_counts_(raster_.counts()),
      maps_(encode_textures(scene, options.texture)),
      shader_(scene, options) {}

reference_result reference_renderer::render() {
    const scene_data& scene = scene_;
    shader_.reset_counts();
    reference_result r;
    r.width = scene.width;
    r.height = scene.height;
    r.rgba = cleared_framebuffer(scene);
    r.raster = setup_counts_;
    // Each block is processed once per frame and the blocks do not overlap, so a block's depth
    // words start cleared and are not needed after it: no frame-sized depth buffer. The words of
    // a whole block, cleared for each (a block clipped by the frame's edge uses the first).
    block_depth_.resize(static_cast<size_t>(raster_.options().block_width) * raster_.options().block_height);
    for (int b = 0; b < raster_.block_count(); ++b) {
        if (!raster_.block_has_triangles(b)) continue;
        std::fill(block_depth_.begin(), block_depth_.end(), depth_clear);
        batch_.clear();
        raster_.process_block(b, block_depth_.data(), batch_, winner_, r.raster);
        shader_.shade(maps_, batch_);
        for (const fragment& f : batch_)
            std::memcpy(&r.rgba[(static_cast<size_t>(f.y) * scene.width + f.x) * 4], f.pixel.data(), 4);
    }
    r.rotation_ops = shader_.rotation().counts();
    r.illumination_ops = shader_.illumination().counts();
    r.bump_samples = shader_.bump_samples();
    r.color_samples = shader_.color_samples();
    return r;
}

reference_result render_reference(const scene_data& scene, const frame_options& options) {
    return reference_renderer(scene, options).render();
}

}  // namespace bumpsim
