// The rows of a sweep's results: one per point, in point order, written as DIR/results.csv and
// DIR/results.jsonl (atomically). Both carry the same row: id, status (ok|error), the point's
// swept values (one column per swept key; empty where a listed point leaves a key at the
// base), the headline figures of its report, psnr_db and max_error with a [reference], the
// error message of an error row, and last, in their own column group, the host-timing figures
// (host.seconds), which are not deterministic and which every comparison ignores.
#pragma once

#include "testbench/sweep/sweep_spec.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace bumpsim {

// DIR/report.json when it exists and parses as a JSON object. `bumpsim run` writes it
// atomically, so a present, parsable file is a finished run.
std::optional<nlohmann::json> read_report(const std::string& dir);
// The report's effective configuration ("configuration", else "config") as hex64 of its
// JSON text (keys sorted); nullopt when the report has none.
std::optional<std::string> config_hash(const nlohmann::json& report);

struct sweep_row {
    std::size_t index = 0;
    std::string id;
    bool ok = false;
    std::vector<setting> swept;      // this point's values, in spec order
    nlohmann::ordered_json figures;  // headline figures [+ psnr_db, max_error]: value or null
    nlohmann::ordered_json host;     // host figures: value or null
    std::string error;               // "" for an ok row
};

// Fills row.figures (headline) and row.host from a report; a missing figure is null.
void take_figures(sweep_row& row, const nlohmann::json& report);
// Every figure null (an error row without a report).
void clear_figures(sweep_row& row, bool has_reference);

nlohmann::ordered_json row_json(const sweep_row& row);
// Throws user_error prefixed with `where` on a row that row_json did not write.
sweep_row row_from_json(const nlohmann::ordered_json& j, const std::string& where);
// Equal in everything but the host figures.
bool same_result(const sweep_row& a, const sweep_row& b);

struct results_layout {
    std::vector<std::string> swept_keys;
    bool has_reference = false;
};
std::vector<std::string> csv_header(const results_layout& layout);
std::string results_csv(const results_layout& layout, const std::vector<sweep_row>& rows);
std::string results_jsonl(const std::vector<sweep_row>& rows);
void write_results(const std::string& dir, const results_layout& layout,
                   const std::vector<sweep_row>& rows);
// DIR/results.jsonl back into rows (sweep-merge).
std::vector<sweep_row> read_results_jsonl(const std::string& path);

// JSON files of the sweep (the manifest): written atomically; read with a user_error naming
// the file when missing or malformed.
void write_json_file(const std::string& path, const nlohmann::ordered_json& j);
nlohmann::ordered_json read_json_file(const std::string& path);
// Dump that never throws on bad UTF-8 (worker stderr in error messages): replaced by U+FFFD.
std::string json_text(const nlohmann::ordered_json& j, int indent = -1);

}  // namespace bumpsim
