// Vector rotation unit (VRU): rotates every light's L, and H unless the object's material has no
// specular term, into the
// reference space of each fragment's interpolated normal, with the configured algorithm and
// its ROM tables (model/rotation.h). Its work items are rotations: a lane does one vector.
// Fragments of objects without a bump map pass by unrotated (model/render/shading.h).
#pragma once

#include "model/rotation.h"
#include "tlm/parameter_set.h"
#include "tlm/pipeline_unit.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <memory>
#include <string>

namespace bumpsim {

class vector_rotation_unit : public pipeline_unit {
public:
    batch_out_socket<vector_rotation_unit> out;  // to the IU

    vector_rotation_unit(sc_core::sc_module_name name, const clock_domain& clock, const unit_timing& timing,
                         cycle_count hop_latency, const std::string& algorithm,
                         const numeric_config& numeric, uint32_t input_depth = 0);

    // Its configuration keys <name>.* (tlm/parameter_set.h): the algorithm and the unit timing.
    static void declare_parameters(parameter_set& p, const std::string& name, const std::string& algorithm,
                                   const unit_timing& timing);
    static void read_parameters(const parameter_set& p, const std::string& name, std::string& algorithm,
                                unit_timing& timing);

    const rotation_algorithm& algorithm() const { return *rotation_; }
    uint64_t light_rotations() const { return light_rotations_; }
    uint64_t half_rotations() const { return half_rotations_; }
    uint64_t fragments_unrotated() const { return fragments_unrotated_; }
    void register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const override;

private:
    uint64_t work_items(const fragment_batch& batch) const override;
    cycle_count process(fragment_batch& batch, stage_slot& slot) override;
    cycle_count deliver(tlm::tlm_generic_payload& payload, fragment_batch& batch, cycle_count leave) override;

    std::unique_ptr<rotation_algorithm> rotation_;
    uint64_t light_rotations_ = 0, half_rotations_ = 0, fragments_unrotated_ = 0;
};

}  // namespace bumpsim
