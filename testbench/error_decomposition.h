// The error of a design taken apart (docs/compare.md, "The error taken apart"): one scene rendered
// four ways (the design at its own settings, the design in float mode, `reference`, `ideal`), and
// each part of the error one pair of them. `compare --decompose` renders the four through the
// SystemC pipeline, `bench accuracy` through the bare loop (model/render/reference_loop.h, the
// same images bit for bit); both take the sides and the pairs from here.
#pragma once

#include "testbench/scene/image_compare.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace bumpsim {

enum decompose_side { design, design_float, reference_side, ideal_side, decompose_sides };
extern const char* const decompose_side_names[decompose_sides];

// The assignments a side adds after its preset or file: the float-mode side sets float mode.
std::vector<std::string> decompose_side_extra(decompose_side s);

struct error_part {
    const char* name;
    const char* what;
    decompose_side a, b;
};
// total, interpolation, algorithm, quantisation: total = interpolation + algorithm + quantisation.
extern const error_part error_parts[4];

// psnr_db (null when identical), mean_error, p99_9_error, max_error, within_1_level.
nlohmann::ordered_json level_errors_json(const level_errors& e);

}  // namespace bumpsim
