#include "tlm/pipeline.h"

#include "model/errors.h"
#include "model/render/reference_loop.h"

#include <tlm>

#include <algorithm>
#include <utility>

namespace bumpsim {

namespace {

constexpr uint64_t map_alignment = 4096;  // bytes: maps start on their own pages

uint64_t align_up(uint64_t x, uint64_t a) { return (x + a - 1) / a * a; }

// Place encoded maps one after the other in one memory image.
void place(std::vector<encoded_texture> maps, std::vector<uint8_t>& image, std::vector<mapped_texture>& placed) {
    for (encoded_texture& t : maps) {
        mapped_texture m;
        m.base = image.size();
        image.resize(align_up(image.size() + t.bytes.size(), map_alignment), 0);
        std::copy(t.bytes.begin(), t.bytes.end(), image.begin() + m.base);
        t.bytes.clear();
        t.bytes.shrink_to_fit();
        m.format = std::move(t);
        placed.push_back(std::move(m));
    }
    if (image.empty()) image.resize(map_alignment, 0);
}

}  // namespace

pipeline::memory_images pipeline::lay_out(const scene_data& scene, const texture_options& options) {
    frame_textures encoded = encode_textures(scene, options);
    memory_images m;
    place(std::move(encoded.bump_maps), m.bvf, m.bump_maps);
    place(std::move(encoded.color_maps), m.texture, m.color_maps);
    return m;
}

pipeline::pipeline(sc_core::sc_module_name name, const scene_data& scene, const pipeline_config& config,
                   std::unique_ptr<fragment_source> source)
    : sc_module(name),
      clock_(config.clock_mhz),
      images_(lay_out(scene, config.frame.texture)),
      replayed_(source != nullptr),
      bvf_memory("bvf_memory", clock_, config.bvf_memory, images_.bvf.size()),
      texture_memory("texture_memory", clock_, config.texture_memory, images_.texture.size()),
      framebuffer("framebuffer", clock_, config.framebuffer,
                  static_cast<byte_count>(scene.width) * scene.height * 4),
      depth_buffer("depth_buffer", clock_, config.depth_buffer,
                   static_cast<byte_count>(scene.width) * scene.height * depth_word_bytes, 0xff),
      raster("raster", clock_, config.raster, config.latency_of(config.raster_bvf), scene, config.frame.raster, std::move(source)),
      bvf("bvf", clock_, config.bvf, config.latency_of(config.bvf_vru), config.frame.texture, config.cache,
          scene.objects, images_.bump_maps, images_.color_maps, config.raster_bvf.depth),
      vru("vru", clock_, config.vru, config.latency_of(config.vru_iu), config.frame.shading.rotation,
          config.frame.shading.numeric, config.bvf_vru.depth),
      iu("iu", clock_, config.iu, scene, config.frame.shading, config.vru_iu.depth),
      width_(scene.width),
      height_(scene.height) {
    bvf_memory.contents() = std::move(images_.bvf);
    texture_memory.contents() = std::move(images_.texture);
    framebuffer.contents() = cleared_framebuffer(scene);

    raster.out.bind(bvf.in);
    raster.depth.bind(depth_buffer.in);
    bvf.out.bind(vru.in);
    bvf.mem.bind(bvf_memory.in);
    bvf.tex_mem.bind(texture_memory.in);
    vru.out.bind(iu.in);
    iu.mem.bind(framebuffer.in);

    tlm::tlm_global_quantum::instance().set(clock_.duration(config.quantum_cycles));
    register_stats(config);
    if (config.cycle_timing) {
        if (replayed_)
            throw user_error("sim.timing = \"cycle\" takes its fragments from the raster core; a replayed "
                             "fragment stream runs with sim.timing = \"lt\"");
        reference_ = run_cycle_reference(scene, config);
        use_reference_stats();
    }
}

void pipeline::use_reference_stats() {
    const cycle_reference_result* r = &*reference_;
    const char* units[4] = {"rasterizer", "bvf", "vru", "iu"};
    for (int u = 0; u < 4; ++u) {
        const cycle_reference_result::unit* ru = &r->units[u];
        const std::string g = std::string("units.") + units[u] + ".";
        stats_.replace(g + "stalls.busy", [ru] { return stat_value::of_real(ru->busy); });
        stats_.replace(g + "stalls.blocked", [ru] { return stat_value::of_real(ru->blocked); });
        stats_.replace(g + "stalls.waiting_for_memory", [ru] { return stat_value::of_real(ru->waiting_for_memory); });
        stats_.replace(g + "stalls.starved", [ru] { return stat_value::of_real(ru->starved); });
        if (u == 0) continue;  // the rasterizer has no input FIFO
        stats_.replace(g + "input_fifo.mean_occupancy", [ru] { return stat_value::of_real(ru->mean_fifo_occupancy); });
        stats_.replace(g + "input_fifo.max_occupancy", [ru] { return stat_value::of(ru->max_fifo_occupancy); });
    }
    const char* memories[4] = {"bvf", "texture", "framebuffer", "depth"};
    for (int m = 0; m < 4; ++m) {
        const cycle_reference_result::memory* rm = &r->memories[m];
        stats_.replace(std::string("memory.") + memories[m] + ".in_flight.max", [rm] { return stat_value::of(rm->max_in_flight); });
    }
}

std::array<uint64_t, table_count> pipeline::table_accesses() const {
    const op_counts o = ops();
    return o.table_reads;
}

op_counts pipeline::ops() const {
    op_counts o = vru.algorithm().counts();
    o += iu.algorithms().counts();
    return o;
}

void pipeline::attach(trace_tap* tap) {
    raster.trace_to(tap);
    bvf.trace_to(tap, trace_unit::bvf);
    vru.trace_to(tap, trace_unit::vru);
    iu.trace_to(tap, trace_unit::iu);
    bvf_memory.trace_to(tap, trace_memory::bvf);
    texture_memory.trace_to(tap, trace_memory::texture);
    framebuffer.trace_to(tap, trace_memory::framebuffer);
    depth_buffer.trace_to(tap, trace_memory::depth);
}

void simulate() { sc_core::sc_start(); }

}  // namespace bumpsim
