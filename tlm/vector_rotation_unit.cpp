#include "tlm/vector_rotation_unit.h"

#include "model/shading.h"

namespace bumpsim {

vector_rotation_unit::vector_rotation_unit(sc_core::sc_module_name name, const clock_domain& clock,
                                           const unit_timing& timing, cycle_count hop_latency,
                                           const std::string& algorithm, const numeric_config& numeric,
                                           bool specular)
    : pipeline_unit(name, clock, timing),
      out("out"),
      hop_latency_(hop_latency),
      rotation_(make_rotation(algorithm, numeric)),
      specular_(specular) {}

uint64_t vector_rotation_unit::work_items(const fragment_batch& batch) const {
    return batch.fragments.size() * (specular_ ? 2 : 1);
}

cycle_count vector_rotation_unit::process(fragment_batch& batch, const stage_slot&) {
    for (fragment& f : batch.fragments) rotate_fragment(*rotation_, f, specular_);
    light_rotations_ += batch.fragments.size();
    if (specular_) half_rotations_ += batch.fragments.size();
    return 0;
}

cycle_count vector_rotation_unit::deliver(tlm::tlm_generic_payload& payload, fragment_batch&,
                                          cycle_count leave) {
    return send_batch(out, clock_, payload, leave + hop_latency_);
}

void vector_rotation_unit::register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const {
    pipeline_unit::register_stats(g, frame_cycles, "rotations");
    g.add_counter("light_rotations", &light_rotations_, "rotations", "L vectors rotated");
    g.add_counter("half_rotations", &half_rotations_, "rotations",
                  "H vectors rotated (0 when the specular term is off, ks = 0)");
}

}  // namespace bumpsim
