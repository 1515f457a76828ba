#include "testbench/unit/csv_reader.h"

#include "model/errors.h"
#include "testbench/config/atomic_file.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace bumpsim {

namespace {

std::string trim(const std::string& s) {
    const char* space = " \t\r";
    const auto b = s.find_first_not_of(space);
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(space);
    return s.substr(b, e - b + 1);
}

bool is_blank(const std::string& s) { return trim(s).empty(); }

}  // namespace

std::optional<double> parse_number(const std::string& s) {
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    if (b == e) return std::nullopt;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(b, e, v);
    if (end != e) return std::nullopt;
    if (ec == std::errc::result_out_of_range)  // from_chars leaves v alone: let strtod say
        return std::strtod(std::string(b, e).c_str(), nullptr);  // +-HUGE_VAL or a tiny value
    if (ec != std::errc()) return std::nullopt;
    return v;  // may be "nan" or "inf": numbers, but not finite ones
}

std::optional<double> parse_finite_number(const std::string& s) {
    const auto v = parse_number(s);
    if (v && std::isfinite(*v)) return v;
    return std::nullopt;
}

csv_reader::csv_reader(std::string path) : path_((require_input_file(path, "a CSV file"), std::move(path))), in_(path_) {
    if (!in_) throw user_error(path_ + ": cannot open for reading: " + std::strerror(errno));
    std::string line;
    while (std::getline(in_, line)) {
        ++line_;
        if (line_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // UTF-8 BOM
        if (is_blank(line)) continue;
        header_ = split(line);
        break;
    }
    if (header_.empty()) throw user_error(path_ + ": empty file, expected a header line");
    for (std::size_t i = 0; i < header_.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (!header_[i].empty() && header_[i] == header_[j])
                throw user_error(path_ + ":" + std::to_string(line_) + ": column '" + header_[i] +
                                 "' appears twice (columns " + std::to_string(j + 1) + " and " +
                                 std::to_string(i + 1) + ")");
}

std::optional<std::size_t> csv_reader::find(const std::string& name) const {
    for (std::size_t i = 0; i < header_.size(); ++i)
        if (header_[i] == name) return i;
    return std::nullopt;
}

std::size_t csv_reader::require(const std::string& name) const {
    if (const auto i = find(name)) return *i;
    std::string have;
    for (const auto& h : header_) have += (have.empty() ? "" : ",") + h;
    throw user_error(path_ + ":1: missing column '" + name + "' (the header has: " + have + ")");
}

bool csv_reader::next() {
    std::string line;
    while (std::getline(in_, line)) {
        ++line_;
        if (is_blank(line)) continue;
        fields_ = split(line);
        if (fields_.size() != header_.size())
            throw user_error(where() + ": " + std::to_string(fields_.size()) +
                             " fields, but the header has " + std::to_string(header_.size()));
        return true;
    }
    if (in_.bad()) throw user_error(path_ + ": read error after line " + std::to_string(line_));
    return false;
}

double csv_reader::number(std::size_t column) const {
    const std::string& f = fields_.at(column);
    if (f.empty()) throw user_error(where(column) + ": empty field, expected a number");
    const auto v = parse_number(f);
    if (!v) throw user_error(where(column) + ": '" + f + "' is not a number");
    if (!std::isfinite(*v)) throw user_error(where(column) + ": '" + f + "' is not finite");
    return *v;
}

std::string csv_reader::where() const { return path_ + ":" + std::to_string(line_); }

std::string csv_reader::where(std::size_t column) const {
    return where() + ":" + header_.at(column) + " (column " + std::to_string(column + 1) + ")";
}

std::vector<std::string> csv_reader::split(const std::string& line) const {
    std::vector<std::string> out;
    std::string field;
    bool quoted = false, was_quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c != '"') field += c;
            else if (i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
            else quoted = false;
        } else if (c == '"' && !was_quoted && is_blank(field)) {
            quoted = was_quoted = true;
            field.clear();
        } else if (c == ',') {
            out.push_back(was_quoted ? field : trim(field));
            field.clear();
            was_quoted = false;
        } else if (!was_quoted || c == ' ' || c == '\t' || c == '\r') {
            if (!was_quoted) field += c;
        } else {
            throw user_error(path_ + ":" + std::to_string(line_) + ": text after a closing quote");
        }
    }
    if (quoted) throw user_error(path_ + ":" + std::to_string(line_) + ": unterminated quote");
    out.push_back(was_quoted ? field : trim(field));
    return out;
}

}  // namespace bumpsim
