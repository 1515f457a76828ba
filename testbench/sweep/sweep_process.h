// Worker processes for sweeps: started with posix_spawn (no shell), stdin from /dev/null,
// stdout and stderr into files, waited for with waitpid.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace bumpsim {

// Starts argv[0] (a path) with `argv`. Throws user_error naming argv[0] when it cannot start.
pid_t spawn_process(const std::vector<std::string>& argv, const std::string& stdout_path,
                    const std::string& stderr_path);

struct finished_process {
    pid_t pid;
    int status;  // as waitpid returns it
};
// Blocks until a child of this process ends.
finished_process wait_for_child();
// Runs one process to its end (the plot script); returns the wait status.
int run_process(const std::vector<std::string>& argv, const std::string& stdout_path,
                const std::string& stderr_path);

bool exited_successfully(int status);
// "exit status 2", "killed by signal 11 (Segmentation fault)".
std::string describe_status(int status);

// The last `max_lines` non-empty lines of a text file, at most `max_bytes` of them; "" when
// the file is missing or empty. For error rows: the end of a worker's stderr.
std::string file_tail(const std::string& path, std::size_t max_lines = 6,
                      std::size_t max_bytes = 800);

// This executable's path (/proc/self/exe resolved), so that workers run the same binary.
std::string self_executable();

}  // namespace bumpsim
