#include "testbench/sweep_check.h"

#include "model/errors.h"
#include "testbench/pipeline_parameters.h"

namespace bumpsim {

// Every key and value the spec gives `bumpsim run`, against its parameters (the base file loaded
// first), before the sweep expands, makes or runs anything: a typo is one message, not an error
// row per point. Each distinct setting is tried once, on top of the base.
void check_spec_parameters(const std::string& base_path, const std::vector<setting>& settings) {
    parameters base;
    declare_pipeline_parameters(base);
    if (!base_path.empty()) {
        try {
            base.load_file(base_path);
        } catch (const user_error& e) {
            throw user_error(std::string("base: ") + e.what());
        }
    }
    for (const auto& [key, value] : settings) {
        parameters p = base;
        p.set(key + "=" + value_text(value));
        (void)pipeline_config_from(p);  // the checks of one key that its range cannot make
    }
}

}  // namespace bumpsim
