#include "tlm/bump_vector_fetch.h"
#include "model/errors.h"

#include "model/render/shading.h"

#include <algorithm>
#include <type_traits>

namespace bumpsim {

bump_vector_fetch::bump_vector_fetch(sc_core::sc_module_name name, const clock_domain& clock,
                                     const unit_timing& timing, cycle_count hop_latency,
                                     const texture_options& texture, const cache_config& cache,
                                     std::vector<scene_object> objects,
                                     std::vector<mapped_texture> bump_maps,
                                     std::vector<mapped_texture> color_maps, uint32_t input_depth)
    : pipeline_unit(name, clock, timing, input_depth, hop_latency),
      out("out"),
      mem("mem"),
      tex_mem("tex_mem"),
      sampling_(texture.sampling),
      twist_correction_(texture.twist_correction),
      objects_(std::move(objects)),
      bump_maps_(std::move(bump_maps)),
      color_maps_(std::move(color_maps)),
      bump_(mem, clock, cache),
      color_(tex_mem, clock, cache) {
    for (const auto* maps : {&bump_maps_, &color_maps_})
        for (const mapped_texture& m : *maps)
            if (m.format.texel_bytes > 8) throw model_bug("bump vector fetch: texel wider than 8 bytes");
}

uint64_t bump_vector_fetch::work_items(const fragment_batch& batch) const {
    return visit_records(batch, [this](const auto* fs, size_t n) {
        uint64_t items = 0;
        for (size_t k = 0; k < n; ++k) {
            const scene_object& o = objects_[fs[k].object];
            items += (o.bump_map >= 0 || o.color_texture >= 0) ? 1 : 0;
        }
        return items;
    });
}

cycle_count bump_vector_fetch::read_taps(texel_stream& stream, const mapped_texture& map,
                                         const sample_taps& taps, bool timing_only, cycle_count& at) {
    cycle_count ready = 0;
    for (int t = 0; t < taps.count; ++t) {
        const uint64_t address = map.base + map.format.offset(taps.x[t], taps.y[t]);
        ready = std::max(ready, stream.fetch(address, map.format.texel_bytes, timing_only ? nullptr : texels_[t], at));
    }
    return ready;
}

cycle_count bump_vector_fetch::process(fragment_batch& batch, stage_slot& slot) {
    const bool functional = !batch.shaded_ahead;  // else the fragments come with N' and the color
    return visit_records(batch, [&](auto* fs, size_t n) {
        // whole fragments: N' and the base color computed here unless shaded ahead
        constexpr bool whole = is_whole_fragment<std::remove_pointer_t<decltype(fs)>>;
        cycle_count ready = 0;
        uint64_t item = 0;
        const uint8_t* texel_ptrs[4] = {texels_[0], texels_[1], texels_[2], texels_[3]};
        for (size_t k = 0; k < n; ++k) {
            auto& f = fs[k];
            const scene_object& o = objects_[f.object];
            if constexpr (whole) {
                if (functional) f.base_color = o.color;
                f.unrotated = bypasses_rotation(o);
            }
            if (o.bump_map < 0 && o.color_texture < 0) continue;
            // the fragment enters at its turn, or later if its reads had to wait for room in a
            // request or miss queue (the stage stalls: every later item is later too)
            const uint64_t i = item++;
            cycle_count at = stage_.issue(slot, i);
            if (o.bump_map >= 0) {
                const mapped_texture& m = bump_maps_[o.bump_map];
                const sample_taps taps = taps_for(m.format.width, m.format.height, f.u, f.v, sampling_);
                ready = std::max(ready, read_taps(bump_, m, taps, !functional, at));
                if constexpr (whole)
                    if (functional)
                        f.n_perturbed = bump_vector_in_reference_frame(filter_normal(m.format, texel_ptrs, taps), f,
                                                                       twist_correction_);
                ++bump_samples_;
                if (twist_correction_) ++twist_adds_;
            }
            if (o.color_texture >= 0) {
                const mapped_texture& m = color_maps_[o.color_texture];
                const sample_taps taps = taps_for(m.format.width, m.format.height, f.u, f.v, sampling_);
                ready = std::max(ready, read_taps(color_, m, taps, !functional, at));
                if constexpr (whole)
                    if (functional) f.base_color = filter_color(texel_ptrs, taps);
                ++color_samples_;
            }
            stage_.stall(slot, i, at);
        }
        return ready;
    });
}

cycle_count bump_vector_fetch::deliver(tlm::tlm_generic_payload& payload, fragment_batch&,
                                       cycle_count leave) {
    return send(out, payload, leave);
}

void bump_vector_fetch::register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const {
    register_unit_stats(g, frame_cycles, stat_unit::fetching_fragments);
    g.add("bump_samples", stat_unit::samples, "bump vector samples (N' fetched)", &bump_samples_);
    g.add("color_samples", stat_unit::samples, "color texture samples", &color_samples_);
    g.add("twist_adds", stat_unit::adds,
          "E7 twist corrections (one phi adder per bump sample; 0 with bvf.twist_correction off)", &twist_adds_);
    g.add("bump_texel_reads", stat_unit::texels, "bump vector texels read (taps)", &bump_.texel_reads());
    g.add("color_texel_reads", stat_unit::texels, "color texels read (taps)", &color_.texel_reads());
}


void bump_vector_fetch::declare_parameters(parameter_set& p, const std::string& name,
                                           const texture_options& texture, const unit_timing& timing) {
    declare_unit_timing(p, name, "bump vector fetch unit", timing, "fetching fragment");
    p.declare_choice(name + ".sampling", "nearest", {"nearest", "bilinear"},
                     "bump vector and color sampling: 1 texel, or 4 texels filtered (unit vectors, renormalised)");
    p.declare_choice(name + ".format", "polar", {"polar", "cartesian"},
                     "bump vector texel format: phi and theta codes (the paper), or x, y, z as 3 x 8 bits");
    p.declare_int(name + ".phi_bits", texture.phi_bits, "bits", "phi code width of a polar texel", 4, 16);
    p.declare_int(name + ".theta_bits", texture.theta_bits, "bits", "theta code width of a polar texel", 4, 16);
    p.declare_choice(name + ".layout", "linear", {"linear", "tiled", "morton"},
                     "texel layout in memory: row-major, square tiles (" + name + ".tile_size), or Z-order");
    p.declare_bool(name + ".twist_correction", texture.twist_correction,
                   "E7: turn each bump vector from the surface's tangent frame into N's spherical frame by the "
                   "interpolated twist angle (one phi adder); false: take the tangent frame for (e_theta, e_phi, N) "
                   "as the paper does");
    p.declare_int(name + ".tile_size", texture.tile_size, "texels", "tile edge of the tiled layout (a power of two)",
                  1, 256);
}

void bump_vector_fetch::read_parameters(const parameter_set& p, const std::string& name, texture_options& texture,
                                        unit_timing& timing) {
    texture.sampling = parse_sampling_mode(p.get_string(name + ".sampling"));
    texture.normal_format = parse_normal_format(p.get_string(name + ".format"));
    texture.phi_bits = static_cast<int>(p.get_int(name + ".phi_bits"));
    texture.theta_bits = static_cast<int>(p.get_int(name + ".theta_bits"));
    texture.layout = parse_texel_layout(p.get_string(name + ".layout"));
    texture.tile_size = static_cast<int>(p.get_int(name + ".tile_size"));
    texture.twist_correction = p.get_bool(name + ".twist_correction");
    if (!is_power_of_two(texture.tile_size))
        throw user_error(name + ".tile_size = " + std::to_string(texture.tile_size) + ": must be a power of two");
    timing = read_unit_timing(p, name);
}
}  // namespace bumpsim
