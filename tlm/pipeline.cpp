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
void place(const std::vector<encoded_texture>& maps, std::vector<uint8_t>& image, std::vector<mapped_texture>& placed) {
    for (const encoded_texture& t : maps) {
        mapped_texture m;
        m.base = image.size();
        image.resize(align_up(image.size() + t.bytes.size(), map_alignment), 0);
        std::copy(t.bytes.begin(), t.bytes.end(), image.begin() + m.base);
        m.format = t;
        m.format.bytes.clear();  // the bytes are the memory's
        m.format.bytes.shrink_to_fit();
        placed.push_back(std::move(m));
    }
    if (image.empty()) image.resize(map_alignment, 0);
}

}  // namespace

std::unique_ptr<fragment_source> make_fragment_source(const scene_data& scene, const pipeline_config& config,
                                                      frame_sampler::sample_plan* plan,
                                                      std::optional<frame_textures> maps) {
    frame_options frame = config.frame;
    std::optional<raster_core> core;  // a sampled frame's, set up and binned by its draw
    if (config.sample.enabled()) {  // a sampled frame: only the simulated tiles' blocks
        std::optional<frame_sampler::sample_plan> own;
        if (!plan) plan = &own.emplace(frame_sampler::plan(config.sample, scene, frame.raster));
        frame.raster.kept_blocks = frame_sampler::kept_blocks(*plan, scene.width, scene.height, frame.raster);
        if (plan->core) {
            core.emplace(std::move(*plan->core));
            plan->core.reset();
            core->keep_blocks(frame.raster.kept_blocks);
        }
    }
    if (config.threads <= 1)
        return core ? std::make_unique<raster_core_source>(std::move(*core))
                    : std::make_unique<raster_core_source>(scene, frame.raster);
    return std::make_unique<shading_ahead>(scene, frame, config.threads, std::move(maps), std::move(core));
}

pipeline::memory_images pipeline::lay_out(const scene_data& scene, const texture_options& options) {
    memory_images m;
    m.encoded = encode_textures(scene, options);
    place(m.encoded.bump_maps, m.bvf, m.bump_maps);
    place(m.encoded.color_maps, m.texture, m.color_maps);
    return m;
}

pipeline::pipeline(sc_core::sc_module_name name, const scene_data& scene, const pipeline_config& config,
                   std::unique_ptr<fragment_source> source)
    : sc_module(name),
      clock_(config.clock_mhz),
      images_(lay_out(scene, config.frame.texture)),
      replayed_(source != nullptr),
      sample_plan_(config.sample.enabled() ? std::optional(frame_sampler::plan(config.sample, scene, config.frame.raster))
                                           : std::nullopt),
      memory(pipeline_instance_names::memories, clock_, config, std::move(images_.bvf), std::move(images_.texture),
             cleared_framebuffer(scene), scene.width, scene.height, reads_light_maps(config.frame.shading.illumination)),
      raster(pipeline_instance_names::raster, clock_, config.raster, config.latency_of(config.raster_bvf), scene, config.frame.raster,
             source ? std::move(source) : make_fragment_source(scene, config, sample_plan_ ? &*sample_plan_ : nullptr,
                                                                     std::move(images_.encoded))),
      bvf(pipeline_instance_names::bvf, clock_, config.bvf, config.latency_of(config.bvf_vru), config.frame.texture, config.cache,
          scene.objects, images_.bump_maps, images_.color_maps, config.raster_bvf.depth),
      vru(pipeline_instance_names::vru, clock_, config.vru, config.latency_of(config.vru_iu), config.frame.shading.rotation,
          config.frame.shading.numeric, config.bvf_vru.depth),
      iu(pipeline_instance_names::iu, clock_, config.iu, scene, config.frame.shading, config.vru_iu.depth),
      width_(scene.width),
      height_(scene.height),
      host_threads_(raster.source_shades_ahead() ? config.threads : 1) {
    raster.out.bind(bvf.in);
    raster.depth.bind(memory.depth.in);
    bvf.out.bind(vru.in);
    bvf.mem.bind(memory.bvf.in);
    bvf.tex_mem.bind(memory.texture.in);
    vru.out.bind(iu.in);
    iu.mem.bind(memory.framebuffer.in);
    if ((iu.map_mem != nullptr) != (memory.light_maps != nullptr)) throw model_bug("pipeline: light-map memory without a reader");
    if (iu.map_mem) {
        memory.light_maps->contents() = iu.light_map_image();
        iu.map_mem->bind(memory.light_maps->in);
    }

    tlm::tlm_global_quantum::instance().set(clock_.duration(config.quantum_cycles));
    find_components(*this);
    for (const component& c : components_) {
        if (c.module->role() == component_kind::unit)
            sources_.units.push_back({c.name, c.has_input});
        else
            sources_.memories.push_back(c.name);
    }
    register_stats(config);
    if (config.sample.enabled()) {
        if (replayed_)
            throw user_error("sim.sample < 1 (a sampled frame) takes its fragments from the raster core; a replayed "
                             "fragment stream runs whole (sim.sample = 1)");
        start_sampling(scene, config);
    }
    if (config.cycle_timing) {
        check_timing_model(config);
        if (replayed_)
            throw user_error("sim.timing = \"cycle\" takes its fragments from the raster core; a replayed "
                             "fragment stream runs with sim.timing = \"lt\"");
        reference_ = run_cycle_reference(scene, config);
        use_reference_stats();
    }
}

void pipeline::start_sampling(const scene_data& scene, const pipeline_config& config) {
    // A frame total, read after every block: its entry is looked up once, at the first read (the
    // statistics tree is complete by then), not by its path each time (which cost a sampled
    // frame's simulation a quarter of its instructions).
    const auto total = [this](const char* path) {
        return [this, path, read = static_cast<const std::function<stat_value()>*>(nullptr)]() mutable {
            if (!read) read = &stats_.at(path).value;
            return (*read)().as_double();
        };
    };
    using known = frame_sampler::known;
    // Frame cycles follow the rasterizer's depth tests at its cycles per test where it is the
    // bottleneck (the difference estimator; elsewhere the difference y - b x carries the rest).
    const double cycles_per_test = static_cast<double>(config.raster.interval) / config.raster.lanes;
    // What is not sampling error in them: a tile's cycles include the change of the backlog the
    // units hold behind the rasterizer, which the sampled stream builds from other tiles than the
    // whole frame. Bounded by what the input FIFOs hold before the rasterizer is held: each FIFO's
    // depth at its unit's measured cycles per fragment (busy and waiting for memory); none with
    // an unbounded FIFO (docs/pipeline.md, "Sampled frames").
    const auto backlog_bound = [this] {
        double cycles = 0;
        for (const char* u : {"bvf", "vru", "iu"}) {
            const std::string g = std::string("units.") + u + ".";
            const double depth = stats_.value(g + "input_fifo.depth").as_double();
            const double fragments = stats_.value(g + "fragments").as_double();
            if (depth == 0) return 0.0;  // unbounded: no bound to add
            if (fragments > 0)
                cycles += depth * (stats_.value(g + "busy_cycles").as_double() +
                                   stats_.value(g + "stalls.waiting_for_memory").as_double()) / fragments;
        }
        return cycles;
    };
    std::vector<frame_sampler::quantity> q = {
        {"frame_cycles", stat_unit::cycles, "frame.cycles of the whole frame",
         [this] { return static_cast<double>(raster.progress()); }, known::depth_tests, true, cycles_per_test,
         backlog_bound},
        {"fragments_generated", stat_unit::fragments, "fragments.generated of the whole frame",
         total("fragments.generated"), known::depth_tests},
        {"fragments_shaded", stat_unit::fragments, "fragments.shaded of the whole frame", total("fragments.shaded"),
         known::visible_fragments},
        {"table_accesses", stat_unit::reads, "ops.table_accesses of the whole frame", total("ops.table_accesses"),
         known::visible_fragments},
        {"total_bytes", stat_unit::bytes, "bandwidth.total_bytes of the whole frame", total("bandwidth.total_bytes"),
         known::visible_fragments, false, std::nullopt, nullptr, true},
        {"bvf_bytes_read", stat_unit::bytes, "memory.bvf.bytes_read of the whole frame", total("memory.bvf.bytes_read"),
         known::visible_fragments},
    };
    sampler_ = std::make_unique<frame_sampler>(config.sample, std::move(*sample_plan_), scene.width, config.frame.raster,
                                               std::move(q));
    raster.on_block_done([s = sampler_.get()](int block) { s->block_done(block); });
    sampler_->register_stats(stats_.group("sample"), [this] { return finished(); });
}

void pipeline::use_reference_stats() {
    const cycle_reference_result* r = &*reference_;
    // In the order of the reference's units and memories; the statistics are named after the
    // modules' SystemC names.
    const sc_core::sc_object* units[4] = {&raster, &bvf, &vru, &iu};
    for (int u = 0; u < 4; ++u) {
        const cycle_reference_result::unit* ru = &r->units[u];
        const std::string g = std::string("units.") + units[u]->basename() + ".";
        stats_.replace(g + "stalls.busy", [ru] { return stat_value::of_real(ru->busy); });
        stats_.replace(g + "stalls.blocked", [ru] { return stat_value::of_real(ru->blocked); });
        stats_.replace(g + "stalls.waiting_for_memory", [ru] { return stat_value::of_real(ru->waiting_for_memory); });
        stats_.replace(g + "stalls.starved", [ru] { return stat_value::of_real(ru->starved); });
        if (u == 0) continue;  // the rasterizer has no input FIFO
        stats_.replace(g + "input_fifo.mean_occupancy", [ru] { return stat_value::of_real(ru->mean_fifo_occupancy); });
        stats_.replace(g + "input_fifo.max_occupancy", [ru] { return stat_value::of(ru->max_fifo_occupancy); });
    }
    const sc_core::sc_object* memories[4] = {&memory.bvf, &memory.texture, &memory.framebuffer, &memory.depth};
    for (int m = 0; m < 4; ++m) {
        const cycle_reference_result::memory* rm = &r->memories[m];
        stats_.replace(std::string("memory.") + memories[m]->basename() + ".in_flight.max", [rm] { return stat_value::of(rm->max_in_flight); });
    }
}

pipeline_memories::pipeline_memories(sc_core::sc_module_name name, const clock_domain& clock,
                                     const pipeline_config& config, std::vector<uint8_t> bvf_image,
                                     std::vector<uint8_t> texture_image, std::vector<uint8_t> framebuffer_image,
                                     int width, int height, bool light_maps)
    : sc_module(name),
      bvf(pipeline_instance_names::bvf_memory, clock, config.bvf_memory, std::move(bvf_image)),
      texture(pipeline_instance_names::texture_memory, clock, config.texture_memory, std::move(texture_image)),
      framebuffer(pipeline_instance_names::framebuffer, clock, config.framebuffer, std::move(framebuffer_image)),
      depth(pipeline_instance_names::depth_buffer, clock, config.depth_buffer, static_cast<byte_count>(width) * height * depth_word_bytes, 0xff) {
    if (light_maps) this->light_maps = std::make_unique<bumpsim::memory>(pipeline_instance_names::light_maps, clock, config.light_maps, 0);
}

void pipeline::find_components(const sc_core::sc_object& parent) {
    for (sc_core::sc_object* child : parent.get_child_objects()) {
        if (auto* c = dynamic_cast<pipeline_component*>(child))
            components_.push_back({child->basename(), c, dynamic_cast<pipeline_unit*>(child) != nullptr});
        find_components(*child);
    }
}

void pipeline::register_component_stats(stat_group& g, component_kind k) {
    const auto cycles = [this] { return frame_cycles(); };
    for (const component& c : components_)
        if (c.module->role() == k) c.module->register_stats(g.group(c.name), cycles);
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
    if (tap) tap->begin(sources_);
    uint8_t units = 0, memories = 0;
    for (const component& c : components_)
        c.module->trace_to(tap, c.module->role() == component_kind::unit ? units++ : memories++);
}

void pipeline::check_timing_model(const pipeline_config& c) {
    if (c.cycle_timing && reads_light_maps(c.frame.shading.illumination))
        throw user_error("sim.timing = \"cycle\" does not model the light-map memory of iu.algorithm = \"" +
                         c.frame.shading.illumination + "\"; run it with sim.timing = \"lt\"");
}

void pipeline::end_trace() {
    const cycle_count end = frame_cycles();
    for (const component& c : components_) c.module->trace_frame_end(end);
}

void simulate() { sc_core::sc_start(); }

}  // namespace bumpsim
