// The unit-level evaluation's results: Markdown tables for the terminal and the README, and
// JSON with every figure.
#pragma once

#include "testbench/unit/unit_evaluation.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace bumpsim {

// `command` is the command line that reproduces the figures (printed above the tables).
void print_eval_report(std::ostream& out, const std::string& command, const eval_settings& s,
                       const std::vector<eval_block>& blocks);
nlohmann::ordered_json eval_report_json(const std::string& command, const eval_settings& s,
                                        const std::vector<eval_block>& blocks);

}  // namespace bumpsim
