#include "model/shading.h"

namespace bumpsim {

void rotate_fragment(rotation_algorithm& rotation, fragment& f, bool specular) {
    f.l_ref = rotation.rotate(f.l, f.n);
    if (specular) f.h_ref = rotation.rotate(f.h, f.n);
}

void illuminate_fragment(illumination_algorithm& illumination, fragment& f, bool specular) {
    const shade_result r = illumination.shade(f.l_ref, specular ? &f.h_ref : nullptr, f.n_perturbed);
    f.intensity = r.intensity;
    f.pixel = modulate(f.base_color, r.intensity);
}

rgba8 modulate(const rgba8& color, double intensity) {
    rgba8 out = color;
    for (int c = 0; c < 3; ++c)
        out[c] = static_cast<uint8_t>(to_8bit(intensity * (color[c] / 255.0)));
    return out;
}

}  // namespace bumpsim
