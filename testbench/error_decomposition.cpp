#include "testbench/error_decomposition.h"

namespace bumpsim {

const char* const decompose_side_names[decompose_sides] = {"design", "design_float", "reference", "ideal"};

std::vector<std::string> decompose_side_extra(decompose_side s) {
    if (s == design_float) return {"numeric.float_mode=true"};
    return {};
}

const error_part error_parts[4] = {
    {"total", "the design against the per-pixel ideal", design, ideal_side},
    {"interpolation", "reference against ideal: L and H interpolated per vertex, N in angles", reference_side,
     ideal_side},
    {"algorithm", "the design in float mode against reference", design_float, reference_side},
    {"quantisation", "the design bit-accurate against the design in float mode", design, design_float},
};

nlohmann::ordered_json level_errors_json(const level_errors& e) {
    nlohmann::ordered_json j;
    j["psnr_db"] = e.psnr_db ? nlohmann::ordered_json(*e.psnr_db) : nlohmann::ordered_json(nullptr);
    j["mean_error"] = e.mean;
    j["p99_9_error"] = e.p99_9;
    j["max_error"] = e.max;
    j["within_1_level"] = e.within_1_level;
    return j;
}

}  // namespace bumpsim
