// Shared by the libFuzzer harnesses (tests/fuzz/README.md): the input's bytes as a file, for
// readers that take a path. Each harness process has its own temporary folder, made once.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace bumpsim::fuzz {

// This process's folder for input files ("/tmp/bumpsim-fuzz-XXXXXX/"), made on first use.
inline const std::string& scratch_folder() {
    static const std::string folder = [] {
        std::string pattern = "/tmp/bumpsim-fuzz-XXXXXX";
        if (!mkdtemp(pattern.data())) std::abort();
        return pattern + "/";
    }();
    return folder;
}

// Writes `size` bytes to NAME in the scratch folder (replacing it) and returns its path.
inline std::string write_input(const std::string& name, const char* data, std::size_t size) {
    const std::string path = scratch_folder() + name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(data, static_cast<std::streamsize>(size));
    if (!out) std::abort();
    return path;
}

inline std::string write_input(const std::string& name, const uint8_t* data, std::size_t size) {
    return write_input(name, reinterpret_cast<const char*>(data), size);
}

}  // namespace bumpsim::fuzz
