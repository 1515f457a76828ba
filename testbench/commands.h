// The subcommands of the bumpsim executable. Each adds itself to the CLI11 app and, when the
// user picks it, sets `run` to what it does. `run` returns the exit status; it throws
// user_error for a user's mistake (main turns that into a message and exit status 2).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace bumpsim {

using command_runner = std::function<int()>;

void add_eval_command(CLI::App& app, command_runner& run);    // unit-level error tables (default)
void add_rotate_command(CLI::App& app, command_runner& run);  // rotation unit on a CSV
void add_shade_command(CLI::App& app, command_runner& run);   // illumination unit on a CSV
void add_tables_command(CLI::App& app, command_runner& run);  // ROM contents as $readmemh files
void add_sweep_command(CLI::App& app, command_runner& run);        // many runs, in parallel
void add_sweep_merge_command(CLI::App& app, command_runner& run);  // join a sweep's shards
void add_run_command(CLI::App& app, command_runner& run);     // one frame, SystemC pipeline
void add_config_command(CLI::App& app, command_runner& run);  // config --dump of `run`
void add_replay_command(CLI::App& app, command_runner& run);  // a recorded fragment stream again
void add_compare_command(CLI::App& app, command_runner& run);  // two configurations, one scene
void add_cost_command(CLI::App& app, command_runner& run);     // hardware cost, Table 1
void add_bench_command(CLI::App& app, command_runner& run);    // benchmarks, on demand
void add_stress_command(CLI::App& app, command_runner& run);   // numerical stress, on demand
void add_bench_timing_command(CLI::App& bench, command_runner& run);  // bench timing: LT vs the cycle reference
void add_bench_accuracy_command(CLI::App& bench, command_runner& run);  // bench accuracy: error against run time and cost
void add_bench_sample_command(CLI::App& bench, command_runner& run);  // bench sample: sampled frames vs whole

// What `bumpsim` with no subcommand runs: the main job on its built-in default.
int run_default_job();

}  // namespace bumpsim
