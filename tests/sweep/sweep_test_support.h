// Shared by the sweep runner tests: a sweep run with the fake worker
// (tests/sweep/fake_worker.cpp) and results with the host-timing columns removed.
#pragma once

#include "sweep_test_files.h"

#include "testbench/sweep/sweep_run.h"

#include <string>

namespace bumpsim::test {

// run_sweep with the fake worker, two jobs by default, no progress line.
sweep_summary sweep_with_fake(const std::string& spec_path, const std::string& out_dir,
                              shard part = {}, unsigned jobs = 2);

// results.csv without its host-timing columns (host.seconds): what must be identical between
// runs, shards and merges.
std::string csv_without_host(const std::string& csv_path);

}  // namespace bumpsim::test
