#include "testbench/sweep/sweep_results.h"

#include "testbench/config/atomic_file.h"
#include "model/errors.h"

#include <fstream>
#include <sstream>

namespace bumpsim {
namespace {

nlohmann::json::json_pointer pointer_of(const std::string& dotted) {
    std::string path;
    std::istringstream parts(dotted);
    for (std::string part; std::getline(parts, part, '.');) path += "/" + part;
    return nlohmann::json::json_pointer(path);
}

nlohmann::ordered_json value_json(const parameter_value& v) {
    switch (v.index()) {
        case 0:
            return std::get<int64_t>(v);
        case 1:
            return std::get<double>(v);
        case 2:
            return std::get<bool>(v);
        default:
            return std::get<std::string>(v);
    }
}

std::optional<parameter_value> json_value(const nlohmann::ordered_json& j) {
    if (j.is_number_integer()) return parameter_value(j.get<int64_t>());
    if (j.is_number_float()) return parameter_value(j.get<double>());
    if (j.is_boolean()) return parameter_value(j.get<bool>());
    if (j.is_string()) return parameter_value(j.get<std::string>());
    return std::nullopt;
}

// A figure as a CSV cell: null empty, numbers in shortest round-trip form.
std::string figure_cell(const nlohmann::ordered_json& j) {
    if (j.is_null()) return "";
    if (j.is_number_unsigned()) return std::to_string(j.get<uint64_t>());
    if (const auto v = json_value(j)) return value_text(*v);
    return json_text(j);
}

std::string csv_field(const std::string& raw) {
    std::string text;  // one record per line: the lines of a message joined by " | "
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const bool line_end = raw[i] == '\n' || raw[i] == '\r';
        if (!line_end)
            text += raw[i];
        else if (i + 1 < raw.size() && raw[i + 1] != '\n' && raw[i + 1] != '\r')
            text += " | ";
    }
    if (text.find_first_of(",\"") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

}  // namespace

std::string json_text(const nlohmann::ordered_json& j, int indent) {
    return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::optional<nlohmann::json> read_report(const std::string& dir) {
    std::ifstream in(dir + "/report.json", std::ios::binary);
    if (!in) return std::nullopt;
    auto report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (!report.is_object()) return std::nullopt;  // discarded (parse error) or not an object
    return report;
}

std::optional<std::string> config_hash(const nlohmann::json& report) {
    for (const char* key : {"configuration", "config"})
        if (report.contains(key)) return hex64(fnv1a64(report[key].dump()));
    return std::nullopt;
}

void take_figures(sweep_row& row, const nlohmann::json& report) {
    for (const std::string& name : headline_figures())
        row.figures[name] = report.value(pointer_of(name), nlohmann::json());
    for (const std::string& name : host_figures())
        row.host[name] = report.value(pointer_of(name), nlohmann::json());
}

void clear_figures(sweep_row& row, bool has_reference) {
    for (const std::string& name : headline_figures()) row.figures[name] = nullptr;
    if (has_reference)
        for (const std::string& name : image_error_columns()) row.figures[name] = nullptr;
    for (const std::string& name : host_figures()) row.host[name] = nullptr;
}

nlohmann::ordered_json row_json(const sweep_row& row) {
    nlohmann::ordered_json j;
    j["index"] = row.index;
    j["id"] = row.id;
    j["status"] = row.ok ? "ok" : "error";
    j["parameters"] = nlohmann::ordered_json::object();
    for (const auto& [key, value] : row.swept) j["parameters"][key] = value_json(value);
    j["figures"] = row.figures.is_null() ? nlohmann::ordered_json::object() : row.figures;
    if (!row.ok) j["error"] = row.error;
    j["host"] = row.host.is_null() ? nlohmann::ordered_json::object() : row.host;
    return j;
}

sweep_row row_from_json(const nlohmann::ordered_json& j, const std::string& where) {
    auto bad = [&](const std::string& why) -> sweep_row { throw user_error(where + ": " + why); };
    if (!j.is_object()) return bad("not a JSON object");
    sweep_row row;
    if (!j.contains("index") || !j["index"].is_number_unsigned()) return bad("no index");
    if (!j.contains("id") || !j["id"].is_string()) return bad("no id");
    if (!j.contains("status") || !j["status"].is_string()) return bad("no status");
    row.index = j["index"].get<std::size_t>();
    row.id = j["id"].get<std::string>();
    row.ok = j["status"] == "ok";
    if (!row.ok && j["status"] != "error") return bad("status is neither ok nor error");
    const auto parameters = j.value("parameters", nlohmann::ordered_json::object());
    for (const auto& [key, value] : parameters.items()) {
        const auto v = json_value(value);
        if (!v) return bad("parameter " + key + " is not a number, boolean or string");
        row.swept.emplace_back(key, *v);
    }
    row.figures = j.value("figures", nlohmann::ordered_json::object());
    row.host = j.value("host", nlohmann::ordered_json::object());
    row.error = j.value("error", std::string());
    return row;
}

bool same_result(const sweep_row& a, const sweep_row& b) {
    return a.index == b.index && a.id == b.id && a.ok == b.ok && a.swept == b.swept &&
           a.figures == b.figures && a.error == b.error;
}

std::vector<std::string> csv_header(const results_layout& layout) {
    std::vector<std::string> header = {"id", "status"};
    header.insert(header.end(), layout.swept_keys.begin(), layout.swept_keys.end());
    header.insert(header.end(), headline_figures().begin(), headline_figures().end());
    if (layout.has_reference)
        header.insert(header.end(), image_error_columns().begin(), image_error_columns().end());
    header.push_back("error");
    header.insert(header.end(), host_figures().begin(), host_figures().end());
    return header;
}

std::string results_csv(const results_layout& layout, const std::vector<sweep_row>& rows) {
    std::string out;
    auto emit = [&](const std::vector<std::string>& cells) {
        for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + csv_field(cells[i]);
        out += "\n";
    };
    emit(csv_header(layout));
    for (const sweep_row& row : rows) {
        std::vector<std::string> cells = {row.id, row.ok ? "ok" : "error"};
        for (const std::string& key : layout.swept_keys) {
            std::string cell;
            for (const auto& [k, v] : row.swept)
                if (k == key) cell = value_text(v);
            cells.push_back(cell);
        }
        std::vector<std::string> figures = headline_figures();
        if (layout.has_reference)
            figures.insert(figures.end(), image_error_columns().begin(),
                           image_error_columns().end());
        for (const std::string& name : figures)
            cells.push_back(figure_cell(row.figures.value(name, nlohmann::ordered_json())));
        cells.push_back(row.error);
        for (const std::string& name : host_figures())
            cells.push_back(figure_cell(row.host.value(name, nlohmann::ordered_json())));
        emit(cells);
    }
    return out;
}

std::string results_jsonl(const std::vector<sweep_row>& rows) {
    std::string out;
    for (const sweep_row& row : rows) out += json_text(row_json(row)) + "\n";
    return out;
}

void write_results(const std::string& dir, const results_layout& layout,
                   const std::vector<sweep_row>& rows) {
    atomic_output_file csv(dir + "/results.csv");
    atomic_output_file jsonl(dir + "/results.jsonl");
    csv.stream() << results_csv(layout, rows);
    jsonl.stream() << results_jsonl(rows);
    csv.commit();
    jsonl.commit();
}

std::vector<sweep_row> read_results_jsonl(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw user_error(path + ": cannot open (not a sweep output directory?)");
    std::vector<sweep_row> rows;
    int line_number = 0;
    for (std::string line; std::getline(in, line);) {
        ++line_number;
        if (line.empty()) continue;
        const std::string where = path + ":" + std::to_string(line_number);
        auto j = nlohmann::ordered_json::parse(line, nullptr, false);
        if (j.is_discarded()) throw user_error(where + ": not valid JSON");
        rows.push_back(row_from_json(j, where));
    }
    return rows;
}

void write_json_file(const std::string& path, const nlohmann::ordered_json& j) {
    atomic_output_file out(path);
    out.stream() << json_text(j, 2) << "\n";
    out.commit();
}

nlohmann::ordered_json read_json_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw user_error(path + ": cannot open (not a sweep output directory?)");
    auto j = nlohmann::ordered_json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw user_error(path + ": not a JSON object");
    return j;
}

}  // namespace bumpsim
