#include "testbench/unit/op_report.h"

#include "model/errors.h"

#include <cstdio>

namespace bumpsim {

std::string per_call_text(uint64_t total, uint64_t calls) {
    if (calls == 0) return "-";
    if (total % calls == 0) return std::to_string(total / calls);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(total) / calls);
    return buf;
}

std::string counts_per_call_text(const op_counts& c, uint64_t calls) {
    std::string s = "multiplies " + per_call_text(c.multiplies, calls) + ", adds " +
                    per_call_text(c.adds, calls) + ", divides " + per_call_text(c.divides, calls) +
                    ", square roots " + per_call_text(c.square_roots, calls) +
                    "; table accesses " + per_call_text(c.table_accesses(), calls);
    std::string reads;
    for (int i = 0; i < table_count; ++i) {
        if (c.table_reads[i] == 0) continue;
        reads += (reads.empty() ? "" : ", ") + std::string(table_name(static_cast<table_id>(i))) +
                 " " + per_call_text(c.table_reads[i], calls);
    }
    if (!reads.empty()) s += " (" + reads + ")";
    return s;
}

nlohmann::ordered_json counts_per_call_json(const op_counts& c, uint64_t calls) {
    const double n = calls ? static_cast<double>(calls) : 1.0;
    nlohmann::ordered_json j;
    j["multiplies"] = c.multiplies / n;
    j["adds"] = c.adds / n;
    j["divides"] = c.divides / n;
    j["square_roots"] = c.square_roots / n;
    j["table_accesses"] = c.table_accesses() / n;
    nlohmann::ordered_json reads = nlohmann::ordered_json::object();
    for (int i = 0; i < table_count; ++i)
        if (c.table_reads[i]) reads[table_name(static_cast<table_id>(i))] = c.table_reads[i] / n;
    j["table_reads"] = reads;
    return j;
}

void check_table_accesses(const op_counts& c, const table_set& tables, const std::string& who) {
    for (int i = 0; i < table_count; ++i) {
        const auto id = static_cast<table_id>(i);
        if (tables.accesses(id) != c.table_reads[i])
            throw model_bug(who + ": table " + table_name(id) + " counted " +
                            std::to_string(tables.accesses(id)) + " accesses but the datapath " +
                            std::to_string(c.table_reads[i]) + " reads");
    }
}

}  // namespace bumpsim
