#include "model/render/reference_loop.h"

#include <algorithm>

namespace bumpsim {

std::vector<uint8_t> cleared_framebuffer(const scene_data& scene) {
    std::vector<uint8_t> fb(static_cast<size_t>(scene.width) * scene.height * 4);
    for (size_t i = 0; i < fb.size(); i += 4) std::copy(scene.background.begin(), scene.background.end(), &fb[i]);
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
    depth_.assign(static_cast<size_t>(scene.width) * scene.height, depth_clear);

    for (int b = 0; b < raster_.block_count(); ++b) {
        if (!raster_.block_has_triangles(b)) continue;
        const raster_block blk = raster_.block(b);
        block_depth_.resize(static_cast<size_t>(blk.width) * blk.height);
        for (int y = 0; y < blk.height; ++y)
            std::copy_n(&depth_[static_cast<size_t>(blk.y0 + y) * scene.width + blk.x0], blk.width,
                        &block_depth_[static_cast<size_t>(y) * blk.width]);
        batch_.clear();
        raster_.process_block(b, block_depth_.data(), batch_, winner_, r.raster);
        for (int y = 0; y < blk.height; ++y)
            std::copy_n(&block_depth_[static_cast<size_t>(y) * blk.width], blk.width,
                        &depth_[static_cast<size_t>(blk.y0 + y) * scene.width + blk.x0]);

        shader_.shade(maps_, batch_);
        for (const fragment& f : batch_)
            std::copy(f.pixel.begin(), f.pixel.end(), &r.rgba[(static_cast<size_t>(f.y) * scene.width + f.x) * 4]);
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
