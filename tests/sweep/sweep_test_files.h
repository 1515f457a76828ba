// Scratch directories and files for the sweep tests (no processes, no images).
#pragma once

#include "testbench/user_error.h"

#include <string>
#include <vector>

namespace bumpsim::test {

// A fresh directory, removed with everything in it when the object goes; unique per process
// and per object (ctest runs test cases in parallel processes).
class scratch_dir {
public:
    scratch_dir();
    ~scratch_dir();
    scratch_dir(const scratch_dir&) = delete;
    scratch_dir& operator=(const scratch_dir&) = delete;
    const std::string& path() const { return path_; }
    std::string operator/(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

void write_file(const std::string& path, const std::string& text);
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
