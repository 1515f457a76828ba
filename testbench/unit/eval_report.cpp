#include "testbench/unit/eval_report.h"

#include "tables/hex_export.h"
#include "model/errors.h"
#include "testbench/unit/op_report.h"

#include <cmath>
#include <cstdio>

namespace bumpsim {

namespace {

// An error figure: integral values as integers, small ones in exponent form.
std::string error_text(double v) {
    require_finite("an error figure", v);
    char buf[32];
    if (v == std::floor(v) && std::fabs(v) < 1e9) std::snprintf(buf, sizeof buf, "%.0f", v);
    else if (std::fabs(v) >= 1e-3) std::snprintf(buf, sizeof buf, "%.4f", v);
    else std::snprintf(buf, sizeof buf, "%.1e", v);
    return buf;
}

std::string percent_text(double fraction) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * fraction);
    return buf;
}

std::string timing_text(double ns) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", ns);
    return buf;
}

bool show_exact_share(const eval_block& b) { return b.unit == "levels"; }

void print_block(std::ostream& out, const eval_block& b, const eval_settings& s) {
    out << "### " << b.title << "\n\n"
        << "Inputs: " << s.samples << " samples; " << b.inputs << ".  \n"
        << "Error: " << b.metric << ", in " << b.unit
        << "; p99 = 99th percentile; ops per call of the algorithm.\n\n";
    std::string head = "| algorithm | tables | mean | p99 | max |";
    std::string rule = "|---|---|--:|--:|--:|";
    if (show_exact_share(b)) head += " exact |", rule += "--:|";
    head += " mul | add | div | sqrt | table reads |";
    rule += "--:|--:|--:|--:|--:|";
    if (s.timing) head += " ns/call |", rule += "--:|";
    out << head << "\n" << rule << "\n";
    for (const auto& r : b.rows) {
        out << "| " << r.algorithm << " | " << r.config.label << " | " << error_text(r.error.mean)
            << " | " << error_text(r.error.p99) << " | " << error_text(r.error.max) << " |";
        if (show_exact_share(b)) out << " " << percent_text(r.error.exact_fraction) << " |";
        out << " " << per_call_text(r.counts.multiplies, r.calls) << " | "
            << per_call_text(r.counts.adds, r.calls) << " | "
            << per_call_text(r.counts.divides, r.calls) << " | "
            << per_call_text(r.counts.square_roots, r.calls) << " | "
            << per_call_text(r.counts.table_accesses(), r.calls) << " |";
        if (s.timing) out << " " << timing_text(r.ns_per_call) << " |";
        out << "\n";
    }
    out << "\n";
}

nlohmann::ordered_json config_json(const numeric_config& c) {
    nlohmann::ordered_json j;
    j["float_mode"] = c.float_mode;
    j["description"] = c.describe();
    if (c.float_mode) return j;  // widths do not apply
    j["index_bits"] = c.index_bits;
    j["entry_bits"] = c.entry_bits;
    j["light_index_bits"] = c.effective_light_index_bits();
    j["datapath_bits"] = c.datapath_bits;
    return j;
}

}  // namespace

void print_eval_report(std::ostream& out, const std::string& command, const eval_settings& s,
                       const std::vector<eval_block>& blocks) {
    out << "## Unit-level error against `reference` (double precision)\n\n"
        << "Produced by `" << command << "` (" << table_generator_version() << ").  \n"
        << "Inputs: std::mt19937_64 seeded with std::seed_seq{seed mod 2^32, seed / 2^32, "
           "block}, block = 1, 2, 3 below; u, v = top 53 bits of an output / 2^53; a direction "
           "is cos theta = 2u - 1 (or u spread over a cone's range), phi = 2 pi v.  \n"
        << "Tables: float = exact functions and unquantised arithmetic; N-bit = ROMs with N "
           "address bits and 16-bit entries, 32-bit adders and multipliers.\n\n";
    for (const auto& b : blocks) print_block(out, b, s);
}

nlohmann::ordered_json eval_report_json(const std::string& command, const eval_settings& s,
                                        const std::vector<eval_block>& blocks) {
    nlohmann::ordered_json j;
    j["generator"] = table_generator_version();
    j["command"] = command;
    j["samples"] = s.samples;
    j["seed"] = s.seed;
    j["percentile"] = "nearest rank: sorted[ceil(0.99 n) - 1]";
    for (const auto& b : blocks) {
        nlohmann::ordered_json jb;
        jb["title"] = b.title;
        jb["inputs"] = b.inputs;
        jb["metric"] = b.metric;
        jb["unit"] = b.unit;
        jb["rows"] = nlohmann::ordered_json::array();
        for (const auto& r : b.rows) {
            require_finite(b.id + " " + r.algorithm + " error", r.error.mean, r.error.p99,
                           r.error.max);
            nlohmann::ordered_json jr;
            jr["algorithm"] = r.algorithm;
            jr["tables"] = r.config.label;
            jr["config"] = config_json(r.config.config);
            jr["mean"] = r.error.mean;
            jr["p99"] = r.error.p99;
            jr["max"] = r.error.max;
            jr["exact_fraction"] = r.error.exact_fraction;
            jr["calls"] = r.calls;
            jr["ops_per_call"] = counts_per_call_json(r.counts, r.calls);
            if (s.timing) jr["host_ns_per_call"] = r.ns_per_call;
            jb["rows"].push_back(std::move(jr));
        }
        j["blocks"][b.id] = std::move(jb);
    }
    return j;
}

}  // namespace bumpsim
