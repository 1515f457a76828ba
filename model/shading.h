// What the vector rotation unit and the illumination unit do to one fragment, shared by the
// SystemC units (tlm/) and the plain loop (model/reference_loop.h), so that both compute the
// same pixels bit for bit.
#pragma once

#include "model/fragment.h"
#include "model/illumination.h"
#include "model/rotation.h"

#include <string>

namespace bumpsim {

struct shading_options {
    std::string rotation = "paper";      // make_rotation name
    std::string illumination = "paper";  // make_illumination name
    numeric_config numeric;
    illumination_options illumination_extras;
};

// L (and, when `specular`, H) into the reference space of the interpolated normal.
void rotate_fragment(rotation_algorithm& rotation, fragment& f, bool specular);
// Phong through the light tables, times the base color: f.intensity and f.pixel.
void illuminate_fragment(illumination_algorithm& illumination, fragment& f, bool specular);
// round(clamp(I * c / 255) * 255) per color channel; alpha kept.
rgba8 modulate(const rgba8& color, double intensity);

}  // namespace bumpsim
