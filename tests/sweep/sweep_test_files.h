// Scratch directories and files for the sweep tests (no processes, no images).
#pragma once

#include "model/errors.h"
#include "tests/support/scratch_files.h"

#include <string>
#include <vector>

namespace bumpsim::test {


std::string read_file(const std::string& path);
std::vector<std::string> lines_of(const std::string& text);

// The user_error message of `action`, or "(no error)".
template <typename F>
std::string error_of(F&& action) {
    try {
        action();
    } catch (const user_error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace bumpsim::test
