// `bumpsim bench skips` (testbench/bench_skips.cpp): what skipped work saves, on demand.
#pragma once

#include "testbench/commands.h"

namespace bumpsim {

void add_bench_skips_command(CLI::App& bench, command_runner& run);

}  // namespace bumpsim
