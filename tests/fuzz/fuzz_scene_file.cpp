// libFuzzer: a scene file (docs/scenes.md) through resolve_scene, as `--scene FILE.toml` finds
// it, with the default run parameters. Any bytes: a scene or a user_error.
#include "fuzz_support.h"
#include "model/errors.h"
#include "testbench/config/parameters.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/scene/scene_catalog.h"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = bumpsim::fuzz::write_input("scene.toml", data, size);
    static const bumpsim::parameters params = [] {
        bumpsim::parameters p;
        bumpsim::declare_pipeline_parameters(p);
        return p;
    }();
    try {
        std::ostringstream warnings;
        const bumpsim::scene_data scene = bumpsim::resolve_scene(path, params, warnings);
        (void)scene;
    } catch (const bumpsim::user_error&) {
    }
    return 0;
}
