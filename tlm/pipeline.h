// The paper's architecture (Fig. 2 / Fig. 10) as one SystemC module:
//
//   raster --out--> bvf --out--> vru --out--> iu          (rasterizer, bump_vector_fetch,
//     |depth        |mem  |tex_mem               |mem    vector_rotation_unit, illumination_unit)
//   memory.depth  memory.bvf  memory.texture  memory.framebuffer
//                                               (memory.light_maps <--map_mem-- iu: imem, visa)
//
// Every module's SystemC name is its one name (tlm/pipeline_component.h): the report's
// units.raster and memory.depth, the keys raster.* and memory.depth.*, the trace tracks.
//
// BVF and VRU are concurrent in the hardware; here they are chained, which gives the same
// throughput (the bottleneck's) and only a longer fill latency.
//
// Build one (or several, e.g. to compare two configurations in one run) before sc_start();
// elaborate once per process. After simulation, `stats()` holds every figure of the report.
#pragma once

#include "model/render/scene_data.h"
#include "tlm/bump_vector_fetch.h"
#include "tlm/cycle_reference.h"
#include "tlm/frame_sampler.h"
#include "tlm/illumination_unit.h"
#include "tlm/memory.h"
#include "tlm/parameter_set.h"
#include "tlm/pipeline_config.h"
#include "tlm/rasterizer.h"
#include "tlm/statistics.h"
#include "tlm/vector_rotation_unit.h"

#include <systemc>

#include <memory>
#include <optional>
#include <vector>

namespace bumpsim {

// The SystemC names of the pipeline's instances: the one list the constructor builds them under
// and declare_module_parameters declares their keys under (<name>.* for a unit, memory.<name>.*
// for a memory, hop.<from>_<to>.* for the socket hop between two units).
struct pipeline_instance_names {
    static constexpr const char* raster = "raster";
    static constexpr const char* bvf = "bvf";
    static constexpr const char* vru = "vru";
    static constexpr const char* iu = "iu";
    static constexpr const char* memories = memory_group;  // the module holding the memories
    static constexpr const char* bvf_memory = "bvf";
    static constexpr const char* texture_memory = "texture";
    static constexpr const char* framebuffer = "framebuffer";
    static constexpr const char* depth_buffer = "depth";
    static constexpr const char* light_maps = "light_maps";
};

// The pipeline's memories: the children of one module `memory`, so that a memory can have the
// name of the unit it serves (memory.bvf, read by the unit bvf).
class pipeline_memories : public sc_core::sc_module {
public:
    // The BVF, texture and framebuffer memories hold the images given from the start.
    pipeline_memories(sc_core::sc_module_name name, const clock_domain& clock, const pipeline_config& config,
                      std::vector<uint8_t> bvf_image, std::vector<uint8_t> texture_image,
                      std::vector<uint8_t> framebuffer_image, int width, int height, bool light_maps);
    bumpsim::memory bvf, texture, framebuffer, depth;
    // The light maps of a light-map illumination (the IU fills it), else null.
    std::unique_ptr<bumpsim::memory> light_maps;
};

class pipeline : public sc_core::sc_module {
public:
    // `source`: where the rasterizer's fragments come from (model/render/fragment_source.h); null =
    // rasterize `scene`. A recorded stream (`bumpsim replay`) must match the scene and the
    // configuration's frame size and block shape; `scene` still supplies the maps and materials.
    pipeline(sc_core::sc_module_name name, const scene_data& scene, const pipeline_config& config,
             std::unique_ptr<fragment_source> source = nullptr);

    // The configuration keys of the pipeline and its instances, each declared once with its
    // default (pipeline_config's), unit, description and range (tlm/pipeline_parameters.cpp).
    // The pipeline's own first (clock.mhz, hop.*, sim.*, host.threads), then its instances'
    // (raster.*, bvf.*, cache.*, vru.*, iu.*, numeric.*, memory.*): a registry lists its keys
    // in groups in the order of first declaration, so that a caller can declare its own groups
    // between the two (testbench/pipeline_parameters.cpp: frame.*).
    static void declare_parameters(parameter_set& p);
    static void declare_module_parameters(parameter_set& p);
    // The effective values as the configuration the constructor takes. Throws user_error naming
    // the key for a combination the per-key ranges cannot catch (a cache geometry that does not
    // divide, a tile size that is not a power of two, ...).
    static pipeline_config config_from(const parameter_set& p);
    // Throws user_error for a design the chosen timing model (sim.timing) cannot time: the
    // cycle-stepped reference has no light-map memory (iu.algorithm = imem, visa).
    static void check_timing_model(const pipeline_config& c);

    bool finished() const { return raster.finished(); }
    // The LT model's frame cycles, or the cycle-stepped reference's with sim.timing = "cycle".
    cycle_count frame_cycles() const { return reference_ ? reference_->frame_cycles : raster.frame_end(); }
    // The cycle-stepped reference's figures (sim.timing = "cycle"), else null.
    const cycle_reference_result* reference_timing() const { return reference_ ? &*reference_ : nullptr; }
    // The framebuffer's contents (RGBA8, row-major).
    const std::vector<uint8_t>& image() const { return memory.framebuffer.contents(); }
    int width() const { return width_; }
    const clock_domain& clock() const { return clock_; }
    int height() const { return height_; }
    // Host threads that shade ahead of the timing simulation (1: none; config.threads).
    int host_threads() const { return host_threads_; }
    // A sampled frame's sampler (sim.sample < 1), else null.
    frame_sampler* sampler() const { return sampler_.get(); }

    stat_group& stats() { return stats_; }
    const stat_group& stats() const { return stats_; }
    // Table accesses of both units, per table.
    std::array<uint64_t, table_count> table_accesses() const;
    op_counts ops() const;
    // Report every batch and memory request to `tap` (nullptr: none); before simulate()
    // (traces/trace_tap.h, docs/traces.md). The tap's begin() is given trace_sources().
    void attach(trace_tap* tap);
    // After the simulation: the attached tap receives what was still open at the frame's end
    // (each unit's idle time after its last batch).
    void end_trace();
    // The traced units and memories, named and ordered as in the SystemC hierarchy.
    const bumpsim::trace_sources& trace_sources() const { return sources_; }

    // The maps laid out in the BVF and texture memories (also the cycle-stepped reference's
    // addresses, tlm/cycle_reference.h).
    struct memory_images {
        std::vector<uint8_t> bvf, texture;
        std::vector<mapped_texture> bump_maps, color_maps;
        frame_textures encoded;  // the maps as encoded: handed to the threads that shade ahead (encoded once)
    };
    static memory_images lay_out(const scene_data& scene, const texture_options& options);

private:
    clock_domain clock_;
    memory_images images_;
    bool replayed_;  // the fragments come from a recorded stream (set before `raster` takes it)
    // sim.sample < 1: the draw, made once for the rasterizer's blocks and the sampler (before `raster`).
    std::optional<frame_sampler::sample_plan> sample_plan_;
    std::optional<cycle_reference_result> reference_;

public:
    pipeline_memories memory;
    rasterizer raster;
    bump_vector_fetch bvf;
    vector_rotation_unit vru;
    illumination_unit iu;

private:
    struct component {
        std::string name;  // the SystemC basename
        pipeline_component* module;
        bool has_input;    // a unit that takes batches at a socket (not the rasterizer)
    };
    // Every pipeline_component below `parent`, depth-first in the order of the hierarchy.
    void find_components(const sc_core::sc_object& parent);
    void register_stats(const pipeline_config& config);
    // Each component of kind `k` under its own group of `g`.
    void register_component_stats(stat_group& g, component_kind k);
    // sim.timing = "cycle": frame.cycles (and what is derived from it), the stall breakdowns,
    // the FIFOs' mean and max occupancy and the memories' most requests in flight from the reference.
    void use_reference_stats();
    // sim.sample < 1: the sampler fed by the rasterizer after each block, and its `sample` section.
    void start_sampling(const scene_data& scene, const pipeline_config& config);
    std::unique_ptr<frame_sampler> sampler_;

    int width_, height_;
    int host_threads_;
    std::vector<component> components_;
    bumpsim::trace_sources sources_;
    stat_group stats_;
};

// The fragment source of a pipeline given none: the raster core, or with config.threads > 1 the
// threads that rasterize and shade ahead (model/render/block_shading.h). A sampled frame keeps
// the blocks of `plan`'s tiles (null: the draw is made here) and takes its raster core (made by
// frame_sampler::plan with config.frame.raster: the scene set up and binned once). `maps`: the
// scene's maps encoded already for config.frame.texture (none: encoded here when the threads need them).
std::unique_ptr<fragment_source> make_fragment_source(const scene_data& scene, const pipeline_config& config,
                                                      frame_sampler::sample_plan* plan = nullptr,
                                                      std::optional<frame_textures> maps = std::nullopt);

// Run the simulation until every pipeline built so far has finished its frame.
void simulate();

}  // namespace bumpsim
