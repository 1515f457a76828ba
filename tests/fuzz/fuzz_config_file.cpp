// libFuzzer: a `bumpsim run` configuration file (parameters::load_file with every run parameter
// declared, then the combination checks of pipeline_config_from). Any bytes: a configuration
// or a user_error.
#include "fuzz_support.h"
#include "model/errors.h"
#include "testbench/config/parameters.h"
#include "testbench/pipeline_parameters.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = bumpsim::fuzz::write_input("config.toml", data, size);
    try {
        bumpsim::parameters params;
        bumpsim::declare_pipeline_parameters(params);
        params.load_file(path);
        (void)bumpsim::pipeline_config_from(params);
        (void)params.to_toml();
    } catch (const bumpsim::user_error&) {
    }
    return 0;
}
