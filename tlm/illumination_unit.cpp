#include "tlm/illumination_unit.h"

#include "model/render/reference_loop.h"
#include "model/render/shading.h"
#include "model/errors.h"

#include <algorithm>

namespace bumpsim {

illumination_unit::illumination_unit(sc_core::sc_module_name name, const clock_domain& clock,
                                     const unit_timing& timing, const scene_data& scene,
                                     const shading_options& shading, uint32_t input_depth)
    : pipeline_unit(name, clock, timing, input_depth, 0),
      mem("mem"),
      illumination_(scene, shading),
      frame_width_(scene.width) {
    if (illumination_.materials() > 0 && illumination_.material(0).light_maps() > 0) {
        map_mem = std::make_unique<tlm_utils::simple_initiator_socket<illumination_unit>>("map_mem");
        map_entry_bytes_ = illumination_.material(0).light_map_entry_bytes();
        if (map_entry_bytes_ > sizeof map_entry_) throw model_bug("illumination unit: light-map entry wider than 8 bytes");
    }
}

uint64_t illumination_unit::light_map_base(size_t material, int map) const {
    const auto maps = static_cast<uint64_t>(illumination_.material(0).light_maps());  // one algorithm for all
    return (material * maps + static_cast<uint64_t>(map)) * light_map_entries * map_entry_bytes_;
}

std::vector<uint8_t> illumination_unit::light_map_image() const {
    if (!map_mem) return {};
    std::vector<uint8_t> image(light_map_base(illumination_.materials(), 0));
    const uint32_t columns = 1u << light_map_address_bits;
    for (size_t m = 0; m < illumination_.materials(); ++m) {
        const illumination_algorithm& a = illumination_.material(m);
        for (int map = 0; map < a.light_maps(); ++map) {
            uint8_t* out = &image[light_map_base(m, map)];
            for (uint32_t row = 0; row < columns; ++row) {
                // Phong's maps hold one code per row (theta); the column (phi) is addressed all the same
                const uint64_t code = a.light_map_code(map, row << light_map_address_bits);
                for (uint32_t column = 0; column < columns; ++column)
                    for (uint32_t b = 0; b < map_entry_bytes_; ++b) *out++ = static_cast<uint8_t>(code >> (8 * b));
            }
        }
    }
    return image;
}

cycle_count illumination_unit::read_light_maps(const fragment& f, cycle_count at) {
    const size_t material = illumination_.material_of(f.object);
    const illumination_algorithm& a = illumination_.material(material);
    cycle_count ready = 0;
    for (int k = 0; k < f.light_count; ++k) {
        uint32_t entries[2];
        const int reads =
            a.light_map_reads(shading_light(f, k), f.specular ? &shading_half(f, k) : nullptr, shading_normal(f), entries);
        for (int r = 0; r < reads; ++r) {
            const uint64_t address = light_map_base(material, r) + uint64_t{entries[r]} * map_entry_bytes_;
            ready = std::max(ready, map_port_.read(*map_mem, clock_, address, map_entry_, map_entry_bytes_, at));
            ++light_map_reads_;
        }
    }
    return ready;
}

uint64_t illumination_unit::work_items(const fragment_batch& batch) const {
    return batch.size();
}

cycle_count illumination_unit::process(fragment_batch& batch, stage_slot& slot) {
    if (batch.timing_only) {
        if (map_mem) throw model_bug("illumination unit: light-map reads of fragments without their vectors");
        if (tap)
            throw model_bug("illumination unit: a fragment tap on fragments without their vectors "
                            "(raster_options::every_field not set)");
        count_illumination(illumination_, batch.timing.data(), batch.timing.data() + batch.timing.size());
        return 0;
    }
    cycle_count ready = 0;
    std::vector<fragment>& fs = batch.fragments;
    if (batch.shaded_ahead)
        count_illumination(illumination_, fs.data(), fs.data() + fs.size());
    else
        illuminate_fragments(illumination_, fs.data(), fs.data() + fs.size(), scratch_);
    if (map_mem)
        for (size_t i = 0; i < fs.size(); ++i) ready = std::max(ready, read_light_maps(fs[i], stage_.issue(slot, i)));
    if (tap) tap->shaded(batch);  // fragment tap (traces/fragment_tap.h)
    return ready;
}

cycle_count illumination_unit::deliver(tlm::tlm_generic_payload&, fragment_batch& batch,
                                       cycle_count leave) {
    cycle_count done = leave;
    visit_records(batch, [&](const auto* fs, size_t n) {
        for (size_t i = 0; i < n;) {
            size_t j = i + 1;  // a run: same row, consecutive x
            while (j < n && fs[j].y == fs[i].y && fs[j].x == fs[j - 1].x + 1) ++j;
            run_.resize((j - i) * 4);
            for (size_t k = i; k < j; ++k) std::copy(fs[k].pixel.begin(), fs[k].pixel.end(), &run_[(k - i) * 4]);
            const uint64_t address = (static_cast<uint64_t>(fs[i].y) * frame_width_ + fs[i].x) * 4;
            done = std::max(done, port_.write(mem, clock_, address, run_.data(),
                                              static_cast<uint32_t>(run_.size()), leave));
            pixels_written_ += j - i;
            i = j;
        }
    });
    last_write_ = std::max(last_write_, done);
    batch.completed = done;
    return leave;  // the last unit: nothing downstream to take the batch
}

void illumination_unit::register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const {
    register_unit_stats(g, frame_cycles, stat_unit::fragments);
    g.add("pixels_written", stat_unit::pixels, "RGBA8 pixels written to the framebuffer", &pixels_written_);
    if (map_mem)
        g.add("light_map_reads", stat_unit::reads, "light-map entries read from memory.light_maps (diffuse and specular)",
              &light_map_reads_);
}


void illumination_unit::declare_parameters(parameter_set& p, const std::string& name,
                                           const shading_options& shading, const unit_timing& timing) {
    p.declare_choice(name + ".algorithm", shading.illumination, illumination_algorithm_names(),
                     "illumination algorithm (model/illumination.h)");
    declare_unit_timing(p, name, "illumination unit", timing, "fragment");
    p.declare_bool(name + ".printed_e8_sign", shading.illumination_extras.printed_e8_sign,
                   "reproduce eqs. 28/29 as printed (erratum E8), for study");
    p.declare_bool(name + ".specular_gate", shading.illumination_extras.specular_gate,
                   "drop the specular term where N'.L' <= 0 (a sign-bit select; most renderers); false: keep it, "
                   "as the paper's eq. 2");
}

void illumination_unit::read_parameters(const parameter_set& p, const std::string& name, shading_options& shading,
                                        unit_timing& timing) {
    shading.illumination = p.get_string(name + ".algorithm");
    shading.illumination_extras.printed_e8_sign = p.get_bool(name + ".printed_e8_sign");
    shading.illumination_extras.specular_gate = p.get_bool(name + ".specular_gate");
    timing = read_unit_timing(p, name);
}
}  // namespace bumpsim
