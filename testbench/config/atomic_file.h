// An output file that appears complete or not at all: written to FILE.tmp.XXXXXX in the same
// directory, renamed to FILE on commit(), removed if commit() is never reached (an exception,
// a user_error half-way through a CSV). Every file the CLI writes goes through this.
#pragma once

#include <fstream>
#include <string>

namespace bumpsim {

class atomic_output_file {
public:
    // Creates the temporary file; throws user_error naming `path` when it cannot.
    explicit atomic_output_file(std::string path);
    ~atomic_output_file();
    atomic_output_file(const atomic_output_file&) = delete;
    atomic_output_file& operator=(const atomic_output_file&) = delete;

    std::ostream& stream() { return out_; }
    const std::string& path() const { return path_; }

    // Flushes, closes and renames onto `path`; throws user_error if any write failed.
    void commit();

private:
    std::string path_;
    std::string temp_path_;
    std::ofstream out_;
    bool committed_ = false;
};

}  // namespace bumpsim
