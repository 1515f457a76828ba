#include "testbench/sweep/sweep_pool.h"

#include "testbench/sweep/sweep_process.h"
#include "testbench/sweep/sweep_results.h"
#include "model/errors.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

namespace bumpsim {
namespace {

using steady = std::chrono::steady_clock;

// "runs 12/40, 2 failed, 1.3/s, ETA 0:23" rewritten in place on a terminal.
class progress_line {
public:
    progress_line(bool enabled, std::size_t total)
        : enabled_(enabled && ::isatty(STDERR_FILENO)), total_(total), start_(steady::now()) {}

    void update(std::size_t done, std::size_t failed) {
        if (!enabled_) return;
        const double seconds = std::chrono::duration<double>(steady::now() - start_).count();
        char line[160];
        int n = std::snprintf(line, sizeof line, "\rsweep: runs %zu/%zu", done, total_);
        if (failed) n += std::snprintf(line + n, sizeof line - n, ", %zu failed", failed);
        if (done > 0 && seconds > 0) {
            const double rate = static_cast<double>(done) / seconds;
            const auto left = static_cast<long>(static_cast<double>(total_ - done) / rate + 0.5);
            n += std::snprintf(line + n, sizeof line - n, ", %.2f/s, ETA %ld:%02ld", rate,
                               left / 60, left % 60);
        }
        std::cerr << line << "\x1b[K" << std::flush;
    }

    void finish() {
        if (enabled_) std::cerr << "\n";
    }

private:
    bool enabled_;
    std::size_t total_;
    steady::time_point start_;
};

job_result judge(const worker_job& job, int status) {
    const std::string tail = file_tail(job.dir + "/stderr.txt");
    const std::string with_tail = tail.empty() ? "" : ": " + tail;
    if (!exited_successfully(status))
        return {false, "worker " + describe_status(status) + with_tail};
    if (!read_report(job.dir))
        return {false, "worker exit status 0 but no complete report.json" + with_tail};
    return {true, ""};
}

}  // namespace

std::map<std::string, job_result> run_jobs(const std::vector<worker_job>& jobs, unsigned parallel,
                                           bool show_progress, bool fork_workers) {
    const auto start = fork_workers ? start_worker : spawn_process;
    std::map<std::string, job_result> results;
    std::map<pid_t, const worker_job*> running;
    progress_line progress(show_progress, jobs.size());
    std::size_t next = 0, done = 0, failed = 0;
    auto record = [&](const worker_job& job, job_result r) {
        failed += r.ok ? 0 : 1;
        results[job.id] = std::move(r);
        progress.update(++done, failed);
    };
    progress.update(0, 0);
    while (next < jobs.size() || !running.empty()) {
        while (next < jobs.size() && running.size() < std::max(1u, parallel)) {
            const worker_job& job = jobs[next++];
            try {
                running[start(job.argv, job.dir + "/stdout.txt", job.dir + "/stderr.txt")] =
                    &job;
            } catch (const user_error& e) {
                record(job, {false, e.what()});
            }
        }
        if (running.empty()) continue;
        const finished_process ended = wait_for_child();
        const auto it = running.find(ended.pid);
        if (it == running.end()) continue;  // not one of ours
        const worker_job& job = *it->second;
        running.erase(it);
        record(job, judge(job, ended.status));
    }
    progress.finish();
    return results;
}

}  // namespace bumpsim
