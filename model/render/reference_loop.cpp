#include "model/render/reference_loop.h"

#include <algorithm>

namespace bumpsim {

frame_textures encode_textures(const scene_data& scene, const texture_options& options) {
    frame_textures t;
    for (const normal_map& m : scene.bump_maps) t.bump_maps.push_back(encode_normal_map(m, options));
    for (const color_map& m : scene.color_maps) t.color_maps.push_back(encode_color_map(m, options));
    return t;
}

std::vector<uint8_t> cleared_framebuffer(const scene_data& scene) {
    std::vector<uint8_t> fb(static_cast<size_t>(scene.width) * scene.height * 4);
    for (size_t i = 0; i < fb.size(); i += 4) std::copy(scene.background.begin(), scene.background.end(), &fb[i]);
    return fb;
}

reference_result render_reference(const scene_data& scene, const frame_options& options) {
    raster_core raster(scene, options.raster);
    const frame_textures maps = encode_textures(scene, options.texture);
    auto rotation = make_rotation(options.shading.rotation, options.shading.numeric);
    illumination_bank illumination(scene, options.shading);

    reference_result r;
    r.width = scene.width;
    r.height = scene.height;
    r.rgba = cleared_framebuffer(scene);
    std::vector<uint32_t> depth(static_cast<size_t>(scene.width) * scene.height, depth_clear);
    std::vector<uint32_t> block_depth;
    std::vector<fragment> batch;
    const sampling_mode sampling = options.texture.sampling;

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

        for (fragment& f : batch) {
            const scene_object& obj = scene.objects[f.object];
            if (obj.bump_map >= 0) {
                f.n_perturbed = bump_vector_in_reference_frame(
                    sample_normal(maps.bump_maps[obj.bump_map], f.u, f.v, sampling), f,
                    options.texture.twist_correction);
                ++r.bump_samples;
            }
            if (obj.color_texture >= 0) {
                f.base_color = sample_color(maps.color_maps[obj.color_texture], f.u, f.v, sampling);
                ++r.color_samples;
            } else {
                f.base_color = obj.color;
            }
            rotate_fragment(*rotation, f);
            illuminate_fragment(illumination.for_object(f.object), f);
            std::copy(f.pixel.begin(), f.pixel.end(),
                      &r.rgba[(static_cast<size_t>(f.y) * scene.width + f.x) * 4]);
        }
    }
    r.raster = raster.counts();
    r.rotation_ops = rotation->counts();
    r.illumination_ops = illumination.counts();
    return r;
}

}  // namespace bumpsim
