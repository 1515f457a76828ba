#include "model/render/reference_loop.h"

#include <algorithm>

namespace bumpsim {

std::vector<uint8_t> cleared_framebuffer(const scene_data& scene) {
    std::vector<uint8_t> fb(static_cast<size_t>(scene.width) * scene.height * 4);
    for (size_t i = 0; i < fb.size(); i += 4) std::copy(scene.background.begin(), scene.background.end(), &fb[i]);
    return fb;
}

reference_result render_reference(const scene_data& scene, const frame_options& options) {
    raster_core raster(scene, options.raster);
    const frame_textures maps = encode_textures(scene, options.texture);
    block_shader shader(scene, options);

    reference_result r;
    r.width = scene.width;
    r.height = scene.height;
    r.rgba = cleared_framebuffer(scene);
    std::vector<uint32_t> depth(static_cast<size_t>(scene.width) * scene.height, depth_clear);
    std::vector<uint32_t> block_depth;
    std::vector<fragment> batch;

    for (int b = 0; b < raster.block_count(); ++b) {
        if (!raster.block_has_triangles(b)) continue;
        const raster_block blk = raster.block(b);
        block_depth.resize(static_cast<size_t>(blk.width) * blk.height);
        for (int y = 0; y < blk.height; ++y)
            std::copy_n(&depth[static_cast<size_t>(blk.y0 + y) * scene.width + blk.x0], blk.width,
                        &block_depth[static_cast<size_t>(y) * blk.width]);
        batch.clear();
        raster.process_block(b, block_depth.data(), batch);
        for (int y = 0; y < blk.height; ++y)
            std::copy_n(&block_depth[static_cast<size_t>(y) * blk.width], blk.width,
                        &depth[static_cast<size_t>(blk.y0 + y) * scene.width + blk.x0]);

        shader.shade(maps, batch);
        for (const fragment& f : batch)
            std::copy(f.pixel.begin(), f.pixel.end(), &r.rgba[(static_cast<size_t>(f.y) * scene.width + f.x) * 4]);
    }
    r.raster = raster.counts();
    r.rotation_ops = shader.rotation().counts();
    r.illumination_ops = shader.illumination().counts();
    r.bump_samples = shader.bump_samples();
    r.color_samples = shader.color_samples();
    return r;
}

}  // namespace bumpsim
