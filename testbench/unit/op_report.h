// Operation counts per call, as text for the terminal and as JSON for reports.
#pragma once

#include "model/datapath.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace bumpsim {

// A per-call figure: an integer when the total divides evenly, else three decimals.
std::string per_call_text(uint64_t total, uint64_t calls);

// "multiplies 3, adds 8, divides 0, square roots 0; table accesses 9 (sin 2, cos 2, ...)"
std::string counts_per_call_text(const op_counts& c, uint64_t calls);
nlohmann::ordered_json counts_per_call_json(const op_counts& c, uint64_t calls);

// Throws model_bug when the tables' own access counters disagree with the datapath's counts
// of table reads (each read must go through both).
void check_table_accesses(const op_counts& c, const table_set& tables, const std::string& who);

}  // namespace bumpsim
