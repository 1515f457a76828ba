// libFuzzer: the glTF 2.0 loader (testbench/scene/model_file.h): bytes starting with "glTF" as
// a .glb file, anything else as a .gltf file. Any bytes: a validated mesh or a user_error.
#include "fuzz_support.h"
#include "model/errors.h"
#include "testbench/scene/model_file.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::string path = bumpsim::fuzz::write_input(binary ? "model.glb" : "model.gltf", data, size);
    try {
        const bumpsim::loaded_model m = bumpsim::load_gltf(path);
        (void)m;
    } catch (const bumpsim::user_error&) {
    }
    return 0;
}
