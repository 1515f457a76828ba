// What the benchmarks that time `bumpsim` child processes share (testbench/bench_command.cpp,
// testbench/bench_skips.cpp): a scratch folder, one timed child run, its report.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace bumpsim {

double seconds_since(std::chrono::steady_clock::time_point t0);

// The CPU time this thread has used (CLOCK_THREAD_CPUTIME_ID): a frame timed with it does not count
// the time the thread waited for a core, so a loaded machine disturbs it far less than wall time.
double thread_cpu_seconds();

// A scratch folder for the child processes' outputs, removed at the end.
struct scratch_dir {
    std::filesystem::path path;
    scratch_dir();
    ~scratch_dir();
    scratch_dir(const scratch_dir&) = delete;
    scratch_dir& operator=(const scratch_dir&) = delete;
};

struct child_run {
    double wall_seconds = 0;
    double peak_mib = 0;  // the child's maximum resident set
    double cpu_seconds = 0;  // the child's user + system time (less sensitive to a loaded machine)
};

// Runs this executable with `args` as a new process (posix_spawn: it pays its own start-up and
// its memory is its own), its output in `dir`/`what`.stdout and .stderr, waits for it, and
// fails loudly (user_error with the child's last lines) when it fails.
child_run run_child(const std::vector<std::string>& args, const std::filesystem::path& dir, const std::string& what);

// A JSON file a child wrote (model_bug when it is missing).
nlohmann::json read_json(const std::filesystem::path& path);

}  // namespace bumpsim
