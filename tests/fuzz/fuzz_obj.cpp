// libFuzzer: the OBJ + MTL loader (testbench/scene/model_file.h). The input is the OBJ text,
// then optionally a line "%%MTL%%" and the text of model.mtl, written beside it (the seeds
// name it with `mtllib model.mtl`). Any bytes: a validated mesh or a user_error.
#include "fuzz_support.h"
#include "model/errors.h"
#include "testbench/scene/model_file.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    const std::string separator = "\n%%MTL%%\n";
    const size_t at = input.find(separator);
    const std::string obj = input.substr(0, at);
    const std::string mtl = at == std::string::npos ? "" : input.substr(at + separator.size());
    bumpsim::fuzz::write_input("model.mtl", mtl.data(), mtl.size());
    const std::string path = bumpsim::fuzz::write_input("model.obj", obj.data(), obj.size());
    try {
        const bumpsim::loaded_model m = bumpsim::load_obj(path);
        (void)m;
    } catch (const bumpsim::user_error&) {
    }
    return 0;
}
