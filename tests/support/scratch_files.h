// Shared by the test suites: a scratch directory per test object, and writing a small file.
#pragma once

#include <string>

namespace bumpsim::test {

// A fresh directory under $TMPDIR (or /tmp), unique per process and object (ctest runs test
// cases in parallel processes), removed with everything in it on destruction.
class scratch_dir {
public:
    scratch_dir();
    ~scratch_dir();
    scratch_dir(const scratch_dir&) = delete;
    scratch_dir& operator=(const scratch_dir&) = delete;
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }
    std::string operator/(const std::string& name) const { return file(name); }

private:
    std::string path_;
};

// Write `text` to `path` (binary), throwing on failure.
void write_text(const std::string& path, const std::string& text);

}  // namespace bumpsim::test
