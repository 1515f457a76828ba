// Shared by the tests of the parameter registry: a representative set of declarations and
// temporary TOML files.
#pragma once

#include "testbench/config/parameters.h"

#include <string>

namespace bumpsim::test {

// A registry shaped like the model's: grouped keys (vru., bvf., bvf.cache., ...), one key
// without a group, every parameter type, bounded and half-bounded ranges.
parameters example_parameters();

// A file with the given text, deleted when the object goes; the path is unique per process
// and per file (ctest runs test cases in parallel processes).
class temp_file {
public:
    explicit temp_file(const std::string& text, const std::string& suffix = ".toml");
    ~temp_file();
    temp_file(const temp_file&) = delete;
    temp_file& operator=(const temp_file&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// The user_error message of `action`, or "(no error)" when it does not throw.
template <typename F>
std::string error_of(F&& action);

}  // namespace bumpsim::test

#include "model/errors.h"

template <typename F>
std::string bumpsim::test::error_of(F&& action) {
    try {
        action();
    } catch (const user_error& e) {
        return e.what();
    }
    return "(no error)";
}
