#include "tlm/vector_rotation_unit.h"

#include "model/render/shading.h"

#include <type_traits>

namespace bumpsim {

vector_rotation_unit::vector_rotation_unit(sc_core::sc_module_name name, const clock_domain& clock,
                                           const unit_timing& timing, cycle_count hop_latency,
                                           const std::string& algorithm, const numeric_config& numeric,
                                           uint32_t input_depth)
    : pipeline_unit(name, clock, timing, input_depth, hop_latency),
      out("out"),
      rotation_(make_rotation(algorithm, numeric)) {}

uint64_t vector_rotation_unit::work_items(const fragment_batch& batch) const {
    return visit_records(batch, [](const auto* fs, size_t n) {
        uint64_t items = 0;
        for (size_t k = 0; k < n; ++k) items += rotations_of(fs[k]);
        return items;
    });
}

cycle_count vector_rotation_unit::process(fragment_batch& batch, stage_slot&) {
    const uint64_t rotations_before = light_rotations_ + half_rotations_;
    visit_records(batch, [&](auto* fs, size_t n) {
        for (size_t k = 0; k < n; ++k) {
            auto& f = fs[k];
            if (f.unrotated) {
                ++fragments_unrotated_;
                continue;
            }
            if constexpr (is_whole_fragment<std::remove_reference_t<decltype(f)>>)
                if (!batch.shaded_ahead) rotate_fragment(*rotation_, f);
            light_rotations_ += f.light_count;
            if (f.specular) half_rotations_ += f.light_count;
        }
    });
    // Shaded ahead: the batch's rotations (rotations_of each fragment, as tallied above) counted
    // at once (the path table times the calls).
    if (batch.shaded_ahead) rotation_->count_calls(light_rotations_ + half_rotations_ - rotations_before);
    return 0;
}

cycle_count vector_rotation_unit::deliver(tlm::tlm_generic_payload& payload, fragment_batch&,
                                          cycle_count leave) {
    return send(out, payload, leave);
}

void vector_rotation_unit::register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const {
    register_unit_stats(g, frame_cycles, stat_unit::rotations);
    g.add("light_rotations", stat_unit::rotations, "L vectors rotated (lights x fragments)", &light_rotations_);
    g.add("half_rotations", stat_unit::rotations,
          "H vectors rotated (none for materials without a specular term, ks = 0)", &half_rotations_);
    g.add("fragments_unrotated", stat_unit::fragments,
          "fragments passed by (objects without a bump map: the IU shades N, L, H as interpolated)",
          &fragments_unrotated_);
}


void vector_rotation_unit::declare_parameters(parameter_set& p, const std::string& name,
                                              const std::string& algorithm, const unit_timing& timing) {
    p.declare_choice(name + ".algorithm", algorithm, rotation_algorithm_names(),
                     "vector rotation algorithm (model/rotation.h)");
    declare_unit_timing(p, name, "vector rotation unit", timing, "rotation");
}

void vector_rotation_unit::read_parameters(const parameter_set& p, const std::string& name, std::string& algorithm,
                                           unit_timing& timing) {
    algorithm = p.get_string(name + ".algorithm");
    timing = read_unit_timing(p, name);
}
}  // namespace bumpsim
