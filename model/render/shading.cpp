#include "model/render/shading.h"

#include <array>
#include <tuple>

namespace bumpsim {

namespace {

bool same_material(const phong_params& a, const phong_params& b) {
    return a.ambient_intensity == b.ambient_intensity && a.light_intensity == b.light_intensity &&
           a.ka == b.ka && a.kd == b.kd && a.ks == b.ks && a.shininess == b.shininess;
}

}  // namespace

void rotate_fragment(rotation_algorithm& rotation, fragment& f) {
    if (f.unrotated) return;
    for (int k = 0; k < f.light_count; ++k) {
        if (f.specular)
            std::tie(f.l_ref[k], f.h_ref[k]) = rotation.rotate_pair(f.l[k], f.h[k], f.n);
        else
            f.l_ref[k] = rotation.rotate(f.l[k], f.n);
    }
}

namespace {

// Fragment f's intensity and pixel from the shades of its lights, r[0 .. light_count): the lights
// after the first accumulated in order.
void take_shades(illumination_algorithm& illumination, fragment& f, const shade_result* r) {
    double intensity = 0.0;
    for (int k = 0; k < f.light_count; ++k)
        intensity = k == 0 ? r[k].intensity : illumination.accumulate_light(intensity, r[k].intensity);
    f.intensity = intensity;
    f.pixel = modulate(f.base_color, intensity);
}

}  // namespace

void illuminate_fragment(illumination_algorithm& illumination, fragment& f) {
    std::array<shade_result, max_lights> r;
    for (int k = 0; k < f.light_count; ++k)
        r[k] = illumination.shade(shading_light(f, k), f.specular ? &shading_half(f, k) : nullptr, shading_normal(f));
    take_shades(illumination, f, r.data());
}

void illuminate_fragments(illumination_bank& bank, fragment* first, fragment* last, shading_batch& s) {
    while (first != last) {
        illumination_algorithm& algorithm = bank.for_object(first->object);
        const bool specular = first->specular;
        s.l.clear();
        s.h.clear();
        s.normal.clear();
        fragment* end = first;
        for (; end != last && &bank.for_object(end->object) == &algorithm && end->specular == specular; ++end) {
            for (int k = 0; k < end->light_count; ++k) {
                s.l.push_back(shading_light(*end, k));
                if (specular) s.h.push_back(shading_half(*end, k));
                s.normal.push_back(shading_normal(*end));
            }
        }
        s.shades.resize(s.l.size());
        algorithm.shade_batch(s.l.data(), specular ? s.h.data() : nullptr, s.normal.data(), s.shades.data(), s.l.size());
        const shade_result* r = s.shades.data();
        for (; first != end; r += first->light_count, ++first) take_shades(algorithm, *first, r);
    }
}

const polar& shading_normal(const fragment& f) { return f.unrotated ? f.n : f.n_perturbed; }
const polar& shading_light(const fragment& f, int k) { return f.unrotated ? f.l[k] : f.l_ref[k]; }
const polar& shading_half(const fragment& f, int k) { return f.unrotated ? f.h[k] : f.h_ref[k]; }

illumination_bank::illumination_bank(const scene_data& scene, const shading_options& options) {
    std::vector<phong_params> distinct;
    for (const scene_object& o : scene.objects) {
        size_t i = 0;
        while (i < distinct.size() && !same_material(distinct[i], o.phong)) ++i;
        if (i == distinct.size()) {
            distinct.push_back(o.phong);
            algorithms_.push_back(make_illumination(options.illumination, options.numeric, o.phong,
                                                    options.illumination_extras));
        }
        of_object_.push_back(i);
    }
}

op_counts illumination_bank::counts() const {
    op_counts sum;
    for (const auto& a : algorithms_) sum += a->counts();
    return sum;
}

void illumination_bank::reset_counts() {
    for (const auto& a : algorithms_) a->reset_counts();
}

rgba8 modulate(const rgba8& color, double intensity) {
    const auto channel = [intensity](uint8_t c) { return static_cast<uint8_t>(to_8bit(intensity * (c / 255.0))); };
    rgba8 out = color;
    out[0] = channel(color[0]);
    if (color[1] == color[0] && color[2] == color[0]) {  // a grey (white too): one product for the three
        out[1] = out[2] = out[0];
    } else {
        out[1] = channel(color[1]);
        out[2] = channel(color[2]);
    }
    return out;
}

}  // namespace bumpsim
