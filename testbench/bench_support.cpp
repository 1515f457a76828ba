#include "testbench/bench_support.h"
#include "model/errors.h"
#include "testbench/sweep/sweep_process.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>

#include <cstdlib>
#include <fstream>

namespace bumpsim {

namespace fs = std::filesystem;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double thread_cpu_seconds() {
    timespec t{};
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0) throw model_bug("bench: no thread CPU clock");
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

scratch_dir::scratch_dir() {
    std::string pattern = (fs::temp_directory_path() / "bumpsim-bench-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw user_error("bench: cannot create a folder in " + fs::temp_directory_path().string());
    path = pattern;
}

scratch_dir::~scratch_dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
}

child_run run_child(const std::vector<std::string>& args, const fs::path& dir, const std::string& what) {
    std::vector<std::string> argv = {self_executable()};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string out = (dir / (what + ".stdout")).string(), err = (dir / (what + ".stderr")).string();
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = spawn_process(argv, out, err);
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) throw model_bug("bench: wait4 failed for " + what);
    child_run r;
    r.wall_seconds = seconds_since(t0);
    r.peak_mib = usage.ru_maxrss / 1024.0;  // kilobytes on Linux
    r.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                    1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    if (!exited_successfully(status))
        throw user_error("bench: " + what + " failed (" + describe_status(status) + "): " + file_tail(err));
    return r;
}

nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw model_bug("bench: no " + path.string());
    return nlohmann::json::parse(in);
}

}  // namespace bumpsim
