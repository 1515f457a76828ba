#include "tlm/cycle_reference_workload.h"

#include "model/render/fragment_source.h"
#include "model/render/shading.h"
#include "model/render/texture.h"
#include "tlm/pipeline.h"    // pipeline::lay_out: the maps' places in the BVF and texture memories
#include "tlm/texel_cache.h"

#include <algorithm>
#include <memory>
#include <unordered_map>

namespace bumpsim::cycle_reference_detail {

workload extract_workload(const scene_data& scene, const pipeline_config& config) {
    workload w;
    const pipeline::memory_images images = pipeline::lay_out(scene, config.frame.texture);
    raster_core_source source(scene, config.frame.raster);
    std::vector<uint32_t> depth(static_cast<size_t>(scene.width) * scene.height, depth_clear);
    std::vector<uint32_t> block_depth;
    std::vector<fragment> frags;
    std::unique_ptr<texel_cache> caches[2];
    std::unordered_map<const cycle_count*, uint32_t> fill_of[2];  // cache way -> the request that filled it
    if (config.cache.enabled())
        for (auto& c : caches) c = std::make_unique<texel_cache>(config.cache);

    auto add_request = [&w](int memory, uint32_t bytes) {
        request r;
        r.memory = memory;
        r.remaining = bytes;
        w.requests.push_back(r);
        return static_cast<uint32_t>(w.requests.size() - 1);
    };
    auto read_taps = [&](int stream, const mapped_texture& m, const fragment& f) {
        const sample_taps taps = taps_for(m.format.width, m.format.height, f.u, f.v, config.frame.texture.sampling);
        const int memory = stream == 0 ? mem_bvf : mem_texture;
        for (int t = 0; t < taps.count; ++t) {
            const uint64_t address = m.base + m.format.offset(taps.x[t], taps.y[t]);
            const uint32_t bytes = static_cast<uint32_t>(m.format.texel_bytes);
            if (!caches[stream]) {
                w.reads.push_back({add_request(memory, bytes), true});
                continue;
            }
            texel_cache& cache = *caches[stream];
            const uint64_t line_bytes = cache.config().line_bytes;
            for (uint64_t a = address; a < address + bytes;) {  // every line the texel touches
                const uint64_t line = cache.line_address(a);
                const texel_cache::line_ref ref = cache.lookup(line);
                if (ref.hit) {
                    w.reads.push_back({fill_of[stream].at(ref.ready), false});
                } else {
                    const uint32_t id = add_request(memory, static_cast<uint32_t>(line_bytes));
                    fill_of[stream][ref.ready] = id;
                    w.reads.push_back({id, true});
                }
                a = std::min(address + bytes, line + line_bytes);
            }
        }
    };

    int index = 0;
    raster_block region;
    while (source.next_block(index, region)) {
        block_depth.resize(static_cast<size_t>(region.width) * region.height);
        for (int y = 0; y < region.height; ++y)
            std::copy_n(&depth[static_cast<size_t>(region.y0 + y) * scene.width + region.x0], region.width,
                        &block_depth[static_cast<size_t>(y) * region.width]);
        frags.clear();
        const block_result r = source.process_block(index, block_depth.data(), frags);
        for (int y = 0; y < region.height; ++y)
            std::copy_n(&block_depth[static_cast<size_t>(y) * region.width], region.width,
                        &depth[static_cast<size_t>(region.y0 + y) * scene.width + region.x0]);
        block_work b;
        b.region = region;
        b.depth_tests = r.depth_tests;
        b.writes_depth = r.depth_updates > 0;
        b.first_fragment = static_cast<uint32_t>(w.fragments.size());
        b.fragments = static_cast<uint32_t>(frags.size());
        b.first_run = static_cast<uint32_t>(w.run_bytes.size());
        for (size_t i = 0; i < frags.size(); ++i) {
            fragment f = frags[i];
            const scene_object& o = scene.objects[f.object];
            f.unrotated = bypasses_rotation(o);
            fragment_work fw;
            fw.rotations = static_cast<uint32_t>(rotations_of(f));
            fw.fetching = o.bump_map >= 0 || o.color_texture >= 0;
            fw.first_read = static_cast<uint32_t>(w.reads.size());
            if (o.bump_map >= 0) read_taps(0, images.bump_maps[o.bump_map], f);
            if (o.color_texture >= 0) read_taps(1, images.color_maps[o.color_texture], f);
            fw.reads = static_cast<uint32_t>(w.reads.size()) - fw.first_read;
            b.fetching += fw.fetching ? 1 : 0;
            b.rotations += fw.rotations;
            w.fragments.push_back(fw);
            // a framebuffer run: the same row, consecutive x
            if (i == 0 || f.y != frags[i - 1].y || f.x != frags[i - 1].x + 1) {
                w.run_bytes.push_back(0);
                ++b.runs;
            }
            w.run_bytes.back() += 4;
        }
        w.blocks.push_back(b);
    }
    return w;
}

}  // namespace bumpsim::cycle_reference_detail
