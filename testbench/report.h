// The per-frame report: the statistics tree (tlm/statistics.h) written as report.json (values
// nested by their dotted paths, a "legend" giving each path's unit and description, and the
// effective configuration), and a readable summary table for the terminal.
#pragma once

#include "tlm/statistics.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>

namespace bumpsim {

// A statistic's value in JSON: an integer, a real, or null for a non-finite real (never NaN).
nlohmann::ordered_json stat_json(const stat_value& v);

// {"scene": ..., <every statistic, nested>, "configuration": ..., "legend": {path: {unit, description}}}
nlohmann::ordered_json report_json(const stat_group& stats, const std::string& scene,
                                   const nlohmann::json& configuration);

// The headline figures, one per line: path, value, unit (tables.* and the per-unit op counts
// are left to the JSON).
void print_summary(std::ostream& out, const stat_group& stats, const std::string& title);

}  // namespace bumpsim
