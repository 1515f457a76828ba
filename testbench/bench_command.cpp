// `bumpsim bench`: benchmarks run on demand, never in a test (host times are not
// deterministic). Each benchmark adds itself as a subcommand: `bench timing`
// (testbench/bench_timing.cpp).
#include "testbench/commands.h"

namespace bumpsim {

void add_bench_command(CLI::App& app, command_runner& run) {
    CLI::App* bench = app.add_subcommand("bench", "Benchmarks, run on demand: `bench timing` (LT against the "
                                                  "cycle-stepped reference)");
    bench->require_subcommand(1);
    add_bench_timing_command(*bench, run);
}

}  // namespace bumpsim
