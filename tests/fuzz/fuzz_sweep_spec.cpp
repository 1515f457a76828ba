// libFuzzer: a sweep specification (testbench/sweep/sweep_spec.h) read, its settings checked as
// `bumpsim sweep` checks them (testbench/sweep_check.h), and expanded into its points. Any text:
// a spec or a user_error.
#include "fuzz_support.h"
#include "model/errors.h"
#include "testbench/sweep/sweep_spec.h"
#include "testbench/sweep_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // In the scratch folder: a relative `base` is looked for beside it.
    const std::string path = bumpsim::fuzz::scratch_folder() + "sweep.toml";
    try {
        const bumpsim::sweep_spec spec =
            bumpsim::parse_sweep_spec(std::string(reinterpret_cast<const char*>(data), size), path,
                                     bumpsim::check_spec_parameters);
        for (const bumpsim::sweep_point& p : spec.points) (void)p.run.canonical_text();
    } catch (const bumpsim::user_error&) {
    }
    return 0;
}
