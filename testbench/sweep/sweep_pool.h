// A pool of worker processes: each job is one `bumpsim run` into its own directory, at most
// `parallel` at once, with a progress line on a terminal.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace bumpsim {

struct worker_job {
    std::string id;
    std::vector<std::string> argv;  // argv[0] is the executable's path
    std::string dir;                // gets stdout.txt and stderr.txt; the job's report.json
};

struct job_result {
    bool ok = false;
    std::string error;  // why not: exit status or signal, and the end of stderr
};

// Runs every job, starting them in list order. A job is ok when its process exits with status
// 0 and leaves a complete DIR/report.json. A job that fails (or cannot start) does not stop
// the others. `show_progress`: a single updating line "runs done/total, rate, ETA" on stderr
// when stderr is a terminal; nothing otherwise. `fork_workers`: start each job with start_worker
// (forked when it is this executable, sweep_process.h), else with spawn_process. Each job's
// folder is made when it starts. `timeout_seconds` > 0: a worker running longer is killed and
// its job is an error row. The running workers are sent SIGTERM if the sweep is interrupted.
std::map<std::string, job_result> run_jobs(const std::vector<worker_job>& jobs, unsigned parallel,
                                           bool show_progress, bool fork_workers = true,
                                           double timeout_seconds = 0);

}  // namespace bumpsim
