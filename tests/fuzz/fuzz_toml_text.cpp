// libFuzzer: the TOML text reader every TOML file goes through (testbench/config/toml_text.h).
// Any text: a table, or a user_error; never a crash, hang or stack overflow.
#include "model/errors.h"
#include "testbench/config/toml_text.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const toml::table t =
            bumpsim::parse_toml_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
        (void)t.size();
    } catch (const bumpsim::user_error&) {
    }
    return 0;
}
