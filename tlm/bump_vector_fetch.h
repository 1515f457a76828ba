// Bump vector fetch (BVF): for each fragment of an object with a bump map, reads the texels
// of the perturbed normal N' from the BVF memory (through the texel cache when one is
// configured) and filters them (model/render/texture.h); the color texture, where the object has one,
// is read the same way from the texture memory as its own stream. Fragments of objects with
// neither map pass through at no cost (N' = (0, 0): the unperturbed normal).
#pragma once

#include "model/render/scene_data.h"
#include "model/render/texture.h"
#include "tlm/parameter_set.h"
#include "tlm/pipeline_unit.h"
#include "tlm/texel_stream.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <vector>

namespace bumpsim {

// A map as the fetch unit knows it: its format and addressing, and where it lies in memory.
struct mapped_texture {
    encoded_texture format;  // bytes left empty: the memory holds them
    uint64_t base = 0;
};

class bump_vector_fetch : public pipeline_unit {
public:
    batch_out_socket<bump_vector_fetch> out;                        // to the VRU
    tlm_utils::simple_initiator_socket<bump_vector_fetch> mem;      // bump vector memory
    tlm_utils::simple_initiator_socket<bump_vector_fetch> tex_mem;  // color texture memory

    bump_vector_fetch(sc_core::sc_module_name name, const clock_domain& clock, const unit_timing& timing,
                      cycle_count hop_latency, const texture_options& texture, const cache_config& cache,
                      std::vector<scene_object> objects, std::vector<mapped_texture> bump_maps,
                      std::vector<mapped_texture> color_maps, uint32_t input_depth = 0);

    // Its configuration keys <name>.* (tlm/parameter_set.h): the unit timing, the sampling and
    // the texel format and layout. read_parameters throws user_error for a tile size that is
    // not a power of two.
    static void declare_parameters(parameter_set& p, const std::string& name, const texture_options& texture,
                                   const unit_timing& timing);
    static void read_parameters(const parameter_set& p, const std::string& name, texture_options& texture,
                                unit_timing& timing);

    const texel_stream& bump_stream() const { return bump_; }
    const texel_stream& color_stream() const { return color_; }
    uint64_t bump_samples() const { return bump_samples_; }
    uint64_t color_samples() const { return color_samples_; }
    void register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const override;

private:
    uint64_t work_items(const fragment_batch& batch) const override;
    cycle_count process(fragment_batch& batch, stage_slot& slot) override;
    cycle_count deliver(tlm::tlm_generic_payload& payload, fragment_batch& batch, cycle_count leave) override;

    // Read the taps of one sample, wanted at `at` (moved on while a queue is full, as
    // texel_stream::fetch), into texels_ unless `timing_only` (a batch shaded ahead: the
    // bytes are not used); returns when their data are in.
    cycle_count read_taps(texel_stream& stream, const mapped_texture& map, const sample_taps& taps,
                          bool timing_only, cycle_count& at);

    sampling_mode sampling_;
    bool twist_correction_;
    std::vector<scene_object> objects_;
    std::vector<mapped_texture> bump_maps_, color_maps_;
    texel_stream bump_, color_;
    uint8_t texels_[4][8] = {};
    uint64_t bump_samples_ = 0, color_samples_ = 0, twist_adds_ = 0;
};

}  // namespace bumpsim
