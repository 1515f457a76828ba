// The plots a sweep spec asks for ([[plot]] tables), drawn by traces/analysis/plot_sweep.py from
// DIR/results.csv into DIR/<file>. The script is found through $BUMPSIM_PLOT_SCRIPT, else in
// the source tree this binary was built from; the interpreter is $BUMPSIM_PYTHON, else
// /usr/bin/python3 (Debian's, with python3-matplotlib and python3-numpy).
#pragma once

#include "testbench/sweep/sweep_spec.h"

#include <string>
#include <vector>

namespace bumpsim {

// The command line that draws one plot.
std::vector<std::string> plot_argv(const plot_request& plot, const std::string& out_dir);
// Draws every plot; prints each PNG written, or why it failed (the end of the script's
// stderr, kept in DIR/<file>.log). Returns the number of failed plots.
std::size_t run_plots(const std::vector<plot_request>& plots, const std::string& out_dir);

}  // namespace bumpsim
