// Shared by the test suites that run the bumpsim executable as a user does: one command line
// in a shell, its exit status and what it printed.
#pragma once

#include <string>

namespace bumpsim::test {

struct command_result {
    int status = -1;  // the exit status; -1 when the child did not exit normally
    std::string out, err;
};

// Runs `command_line` through /bin/sh with stdout and stderr captured in files under
// `scratch` (a directory that exists).
command_result run_command_line(const std::string& command_line, const std::string& scratch);

// The whole file (binary); "" when it cannot be read.
std::string read_text(const std::string& path);

}  // namespace bumpsim::test
