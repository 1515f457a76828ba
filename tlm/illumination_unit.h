// Illumination unit (IU): N'.L', N'.H', the diffuse and specular light tables (Phong with the
// material's coefficients, model/illumination.h), times the base color; writes RGBA8 pixels to
// the framebuffer memory through `mem`, one write per run of adjacent pixels of a batch.
// A light-map design (iu.algorithm = imem or visa) reads its diffuse and specular maps from the
// light-map memory through `map_mem` instead of holding light tables: one read of an entry per
// map read of the algorithm, the fragment's pixel waiting for its data.
#pragma once

#include "model/illumination.h"
#include "model/render/shading.h"
#include "traces/fragment_tap.h"
#include "tlm/memory.h"
#include "tlm/parameter_set.h"
#include "tlm/pipeline_unit.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

class illumination_unit : public pipeline_unit {
public:
    tlm_utils::simple_initiator_socket<illumination_unit> mem;  // framebuffer
    // The light-map memory: only for a light-map design (reads_light_maps), else null.
    std::unique_ptr<tlm_utils::simple_initiator_socket<illumination_unit>> map_mem;

    illumination_unit(sc_core::sc_module_name name, const clock_domain& clock, const unit_timing& timing,
                      const scene_data& scene, const shading_options& shading, uint32_t input_depth = 0);

    // Its configuration keys <name>.* (tlm/parameter_set.h): the algorithm, the unit timing and
    // the erratum E8 switch (shading.numeric is the pipeline's, shared with the VRU).
    static void declare_parameters(parameter_set& p, const std::string& name, const shading_options& shading,
                                   const unit_timing& timing);
    static void read_parameters(const parameter_set& p, const std::string& name, shading_options& shading,
                                unit_timing& timing);

    const illumination_bank& algorithms() const { return illumination_; }
    // The light-map memory's image: per material (illumination_bank), the diffuse map then the
    // specular map, light_map_entries entries each of the algorithm's entry bytes (little-endian
    // codes). Empty without maps.
    std::vector<uint8_t> light_map_image() const;
    uint64_t light_map_reads() const { return light_map_reads_; }
    // The cycle the last pixel write completed.
    cycle_count last_write() const { return last_write_; }
    void register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const override;

    // Fragment tap (bumpsim run --fragments-csv, traces/fragment_tap.h): sees every shaded batch;
    // null = off.
    fragment_tap* tap = nullptr;

private:
    uint64_t work_items(const fragment_batch& batch) const override;
    cycle_count process(fragment_batch& batch, stage_slot& slot) override;
    cycle_count deliver(tlm::tlm_generic_payload& payload, fragment_batch& batch, cycle_count leave) override;

    // Read the map entries fragment f's shading reads, issued at cycle `at`; returns when the
    // last is in.
    cycle_count read_light_maps(const fragment& f, cycle_count at);
    uint64_t light_map_base(size_t material, int map) const;

    illumination_bank illumination_;
    uint32_t map_entry_bytes_ = 0;
    uint8_t map_entry_[8] = {};
    uint64_t light_map_reads_ = 0;
    int frame_width_;
    memory_port port_, map_port_;  // framebuffer writes, light-map reads
    std::vector<uint8_t> run_;
    shading_batch scratch_;  // a batch's illuminations as arrays (model/render/shading.h)
    cycle_count last_write_ = 0;
    uint64_t pixels_written_ = 0;
};

}  // namespace bumpsim
