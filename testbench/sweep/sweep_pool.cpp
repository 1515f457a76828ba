#include "testbench/sweep/sweep_pool.h"

#include "testbench/sweep/sweep_process.h"
#include "testbench/sweep/sweep_results.h"
#include "model/errors.h"
#include "testbench/config/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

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
                                           bool show_progress, bool fork_workers, double timeout_seconds) {
    const auto start = fork_workers ? start_worker : spawn_process;
    struct running_job {
        const worker_job* job;
        steady::time_point started;
        std::unique_ptr<terminated_on_interrupt> guard;  // the worker ends with the sweep
        bool timed_out = false;
    };
    std::map<std::string, job_result> results;
    std::map<pid_t, running_job> running;
    progress_line progress(show_progress, jobs.size());
    std::size_t next = 0, done = 0, failed = 0;
    auto record = [&](const worker_job& job, job_result r) {
        failed += r.ok ? 0 : 1;
        results[job.id] = std::move(r);
        progress.update(++done, failed);
    };
    const auto limit = std::chrono::duration_cast<steady::duration>(std::chrono::duration<double>(timeout_seconds));
    progress.update(0, 0);
    while (next < jobs.size() || !running.empty()) {
        while (next < jobs.size() && running.size() < std::max(1u, parallel)) {
            const worker_job& job = jobs[next++];
            try {
                // The point's folder is made when it runs: a large sweep stopped early leaves
                // only the folders of the points it ran.
                std::error_code ec;
                std::filesystem::create_directories(job.dir, ec);
                if (ec) throw user_error(job.dir + ": cannot create: " + ec.message());
                const pid_t pid = start(job.argv, job.dir + "/stdout.txt", job.dir + "/stderr.txt");
                running[pid] = {&job, steady::now(), std::make_unique<terminated_on_interrupt>(pid)};
            } catch (const user_error& e) {
                record(job, {false, e.what()});
            }
        }
        if (running.empty()) continue;
        std::optional<finished_process> ended;
        if (timeout_seconds > 0) {
            // Poll, so that a worker past its time can be stopped.
            while (!(ended = poll_for_child())) {
                const auto now = steady::now();
                for (auto& [pid, r] : running)
                    if (!r.timed_out && now - r.started > limit) {
                        ::kill(pid, SIGKILL);
                        r.timed_out = true;
                    }
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
        } else {
            ended = wait_for_child();
        }
        const auto it = running.find(ended->pid);
        if (it == running.end()) continue;  // not one of ours
        const worker_job& job = *it->second.job;
        const bool timed_out = it->second.timed_out;
        running.erase(it);
        if (timed_out) {
            char text[64];
            std::snprintf(text, sizeof text, "worker stopped after the --timeout of %g s", timeout_seconds);
            record(job, {false, text});
        } else {
            record(job, judge(job, ended->status));
        }
    }
    progress.finish();
    return results;
}

}  // namespace bumpsim
