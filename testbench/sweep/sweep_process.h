// Worker processes for sweeps: stdin from /dev/null, stdout and stderr into files, waited for
// with waitpid. A worker that is this very executable is forked from the sweep process (a fork
// server: the shared libraries are loaded once, in the parent) when an in-process entry point
// is registered; any other executable is started with posix_spawn (no shell).
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace bumpsim {

// The executable's main() as a function, for forked workers: it parses `argv` afresh and
// returns the exit status. `prepare` runs once in the parent before the first fork (to load
// what every child would otherwise load for itself, such as the image module).
using in_process_main = int (*)(int argc, char** argv);
void set_in_process_main(in_process_main main, void (*prepare)() = nullptr);

// Starts a worker: forked and run through the in-process entry point when one is registered and
// argv[0] is self_executable(), else spawn_process. Same contract as spawn_process; the exit
// status, stdout and stderr of a forked worker are those the executed one would have.
pid_t start_worker(const std::vector<std::string>& argv, const std::string& stdout_path,
                   const std::string& stderr_path);

// Starts argv[0] (a path) with `argv`. Throws user_error naming argv[0] when it cannot start.
pid_t spawn_process(const std::vector<std::string>& argv, const std::string& stdout_path,
                    const std::string& stderr_path);

struct finished_process {
    pid_t pid;
    int status;  // as waitpid returns it
};
// Blocks until a child of this process ends.
finished_process wait_for_child();
// A child that has ended, if one has; never blocks.
std::optional<finished_process> poll_for_child();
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
