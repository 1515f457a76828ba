// The check a sweep makes of its spec's settings before it expands them into points: each
// against the parameters of `bumpsim run` (testbench/pipeline_parameters.h).
#pragma once

#include "testbench/sweep/sweep_spec.h"

#include <string>
#include <vector>

namespace bumpsim {

// A setting_check (testbench/sweep/sweep_spec.h): throws user_error naming the first setting
// that `bumpsim run` would refuse on top of the base file.
void check_spec_parameters(const std::string& base_path, const std::vector<setting>& settings);

}  // namespace bumpsim
