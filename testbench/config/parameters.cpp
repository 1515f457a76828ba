// The parameter registry: declarations, validation, --set overrides, typed access, JSON, and
// the CLI11 options. The TOML side (load_file, print_dump, to_toml) is in config_file.cpp.
#include "testbench/config/parameters.h"

#include "model/errors.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace bumpsim {
namespace {

[[noreturn]] void bug(const std::string& what) {
    throw model_bug("bumpsim::parameters: " + what);
}

bool is_bare_key_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
}

// A dotted path of non-empty bare TOML keys: "vru.latency", "bvf.cache.lines".
bool is_dotted_bare_key(const std::string& key) {
    if (key.empty() || key.front() == '.' || key.back() == '.') return false;
    for (std::size_t i = 0; i < key.size(); ++i) {
        if (key[i] == '.') {
            if (key[i + 1] == '.') return false;
        } else if (!is_bare_key_char(key[i])) {
            return false;
        }
    }
    return true;
}

bool starts_with(const std::string& s, const std::string& prefix) {
    return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            diagonal = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
        }
    }
    return row[b.size()];
}

// The candidate closest to `word` by edit distance if it is close enough to be a likely typo
// (at most a third of the word's length, and at least 2 edits allowed), otherwise "".
std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& candidate : candidates) {
        const std::size_t d = edit_distance(word, candidate);
        if (d < best_distance) {
            best = candidate;
            best_distance = d;
        }
    }
    return best;
}

std::string join(const std::vector<std::string>& items, const char* separator) {
    std::string out;
    for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
    return out;
}

std::string trimmed(const std::string& s) {
    const char* space = " \t\r\n";
    const auto first = s.find_first_not_of(space);
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(space) - first + 1);
}

}  // namespace

bool is_utf8(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        const auto lead = static_cast<unsigned char>(s[i]);
        std::size_t length = 0;  // of the sequence `lead` starts; 0: not a lead byte
        if (lead < 0x80) length = 1;
        else if ((lead >> 5) == 0x6) length = 2;
        else if ((lead >> 4) == 0xE) length = 3;
        else if ((lead >> 3) == 0x1E) length = 4;
        if (length == 0 || i + length > s.size()) return false;
        uint32_t code = length == 1 ? lead : lead & (0x7F >> length);
        for (std::size_t k = 1; k < length; ++k) {
            const auto next = static_cast<unsigned char>(s[i + k]);
            if ((next >> 6) != 0x2) return false;
            code = code << 6 | (next & 0x3F);
        }
        // the shortest form only, no UTF-16 surrogates, nothing past U+10FFFF (RFC 3629)
        const uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < least[length] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return false;
        i += length;
    }
    return true;
}

namespace {

// What a value is, for "expected ..., got ..." messages.
std::string describe(const parameter_value& v) {
    switch (v.index()) {
        case 0: return "the integer " + toml_value_text(v);
        case 1: return "the real number " + toml_value_text(v);
        case 2: return "the boolean " + toml_value_text(v);
        default: return "the string " + toml_value_text(v);
    }
}

std::string expected_text(const parameter& p) {
    switch (p.type) {
        case parameter_type::integer: return "an integer";
        case parameter_type::real: return "a real number";
        case parameter_type::boolean: return "a boolean (true or false)";
        case parameter_type::choice: return "one of " + join(p.choices, ", ") + " (a string)";
        case parameter_type::string: return "a string";
    }
    return "";
}

// Parses `text` as a whole number of type T ("+4" and "4" alike); false if it is not one.
template <typename T>
bool parse_number(const std::string& text, T& out) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') {
        ++begin;
        if (begin != end && *begin == '-') return false;  // "+-4"
    }
    if (begin == end) return false;
    const auto result = std::from_chars(begin, end, out);
    return result.ec == std::errc{} && result.ptr == end;
}

// The value a --set text stands for, given the declared type. Text that is not of the
// declared type stays a string, for check() to report.
parameter_value parse_set_value(const parameter& p, const std::string& text) {
    switch (p.type) {
        case parameter_type::integer:
        case parameter_type::real: {
            int64_t i = 0;
            if (parse_number(text, i)) return i;
            double d = 0;
            if (parse_number(text, d)) return d;
            return text;
        }
        case parameter_type::boolean:
            if (text == "true" || text == "1") return true;
            if (text == "false" || text == "0") return false;
            return text;
        case parameter_type::choice:
        case parameter_type::string:
            if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
                text.back() == text.front())
                return text.substr(1, text.size() - 2);
            return text;
    }
    return text;
}

}  // namespace

std::string constraint_text(const parameter& p) {
    auto range = [](bool has_min, bool has_max, const std::string& lo, const std::string& hi) {
        if (has_min && has_max) return "[" + lo + ", " + hi + "]";
        if (has_min) return ">= " + lo;
        if (has_max) return "<= " + hi;
        return std::string();
    };
    switch (p.type) {
        case parameter_type::integer:
            return range(p.int_min != std::numeric_limits<int64_t>::min(),
                         p.int_max != std::numeric_limits<int64_t>::max(),
                         std::to_string(p.int_min), std::to_string(p.int_max));
        case parameter_type::real:
            return range(std::isfinite(p.real_min), std::isfinite(p.real_max),
                         toml_value_text(p.real_min), toml_value_text(p.real_max));
        case parameter_type::choice: return join(p.choices, "|");
        case parameter_type::boolean:
        case parameter_type::string: return "";
    }
    return "";
}

// ---- declarations ----

void parameters::declare(parameter p) {
    if (!is_dotted_bare_key(p.key))
        bug("key \"" + p.key + "\" is not a dotted path of [A-Za-z0-9_-] names");
    if (p.description.empty()) bug(p.key + " is declared without a description");
    if ((p.description + p.unit).find_first_of("\r\n") != std::string::npos)
        bug(p.key + ": its description and unit must be single lines");
    for (const auto& other : params_) {
        if (other.key == p.key) bug(p.key + " is declared twice");
        if (starts_with(other.key, p.key + ".") || starts_with(p.key, other.key + "."))
            bug(p.key + " and " + other.key + " cannot both be keys (one is a table)");
    }
    parameter_value def = p.default_value;
    const std::string problem = check(p, def);
    if (!problem.empty()) bug("default of " + problem);
    p.default_value = def;
    p.value = def;
    p.source = "default";
    index_of_[p.key] = params_.size();
    params_.push_back(std::move(p));
}

namespace {
parameter unconstrained(std::string key, parameter_type type, std::string unit, std::string desc,
                        parameter_value def) {
    parameter p;
    p.key = std::move(key);
    p.type = type;
    p.unit = std::move(unit);
    p.description = std::move(desc);
    p.default_value = std::move(def);
    return p;
}
}  // namespace

void parameters::declare_int(std::string key, int64_t def, std::string unit, std::string desc,
                             int64_t min, int64_t max) {
    if (min > max) bug(key + ": min > max");
    parameter p = unconstrained(std::move(key), parameter_type::integer, std::move(unit),
                                std::move(desc), def);
    p.int_min = min;
    p.int_max = max;
    declare(std::move(p));
}

void parameters::declare_real(std::string key, double def, std::string unit, std::string desc,
                              double min, double max) {
    if (!(min <= max)) bug(key + ": min > max (or NaN)");
    parameter p = unconstrained(std::move(key), parameter_type::real, std::move(unit),
                                std::move(desc), def);
    p.real_min = min;
    p.real_max = max;
    declare(std::move(p));
}

void parameters::declare_bool(std::string key, bool def, std::string desc) {
    declare(unconstrained(std::move(key), parameter_type::boolean, "", std::move(desc), def));
}

void parameters::declare_choice(std::string key, std::string def,
                                std::vector<std::string> choices, std::string desc) {
    if (choices.empty()) bug(key + " is declared without choices");
    for (std::size_t i = 0; i < choices.size(); ++i)
        if (std::find(choices.begin(), choices.begin() + i, choices[i]) != choices.begin() + i)
            bug(key + ": choice \"" + choices[i] + "\" listed twice");
    parameter p = unconstrained(std::move(key), parameter_type::choice, "", std::move(desc),
                                std::move(def));
    p.choices = std::move(choices);
    declare(std::move(p));
}

void parameters::declare_string(std::string key, std::string def, std::string desc) {
    declare(unconstrained(std::move(key), parameter_type::string, "", std::move(desc),
                          std::move(def)));
}

// ---- validation ----

std::string parameters::type_error(const parameter& p, const std::string& got) {
    return p.key + ": expected " + expected_text(p) + ", got " + got;
}

std::string parameters::check(const parameter& p, parameter_value& candidate) {
    const std::string unit = p.unit.empty() ? "" : " (" + p.unit + ")";
    auto out_of_range = [&] {
        const std::string limits = constraint_text(p);
        return p.key + " = " + toml_value_text(candidate) + " is out of range: must be " +
               (limits.front() == '[' ? "in " : "") + limits + unit;
    };
    switch (p.type) {
        case parameter_type::integer: {
            const auto* i = std::get_if<int64_t>(&candidate);
            if (!i) return type_error(p, describe(candidate));
            if (*i < p.int_min || *i > p.int_max) return out_of_range();
            return "";
        }
        case parameter_type::real: {
            if (const auto* i = std::get_if<int64_t>(&candidate))
                candidate = static_cast<double>(*i);
            const auto* d = std::get_if<double>(&candidate);
            if (!d) return type_error(p, describe(candidate));
            if (!std::isfinite(*d))
                return p.key + ": " + toml_value_text(*d) + " is not a finite number";
            if (*d < p.real_min || *d > p.real_max) return out_of_range();
            return "";
        }
        case parameter_type::boolean:
            if (!std::holds_alternative<bool>(candidate))
                return type_error(p, describe(candidate));
            return "";
        case parameter_type::choice: {
            const auto* s = std::get_if<std::string>(&candidate);
            if (!s) return type_error(p, describe(candidate));
            if (std::find(p.choices.begin(), p.choices.end(), *s) != p.choices.end()) return "";
            const std::string near = closest(*s, p.choices);
            return p.key + ": unknown choice " + toml_value_text(*s) +
                   (near.empty() ? "" : " (did you mean " + near + "?)") +
                   "; the choices are " + join(p.choices, ", ");
        }
        case parameter_type::string: {
            const auto* s = std::get_if<std::string>(&candidate);
            if (!s) return type_error(p, describe(candidate));
            if (!is_utf8(*s)) return p.key + ": the text is not valid UTF-8";
            return "";
        }
    }
    return "";
}

const parameter* parameters::find(const std::string& key) const {
    const auto it = index_of_.find(key);
    return it == index_of_.end() ? nullptr : &params_[it->second];
}

bool parameters::is_table_prefix(const std::string& prefix) const {
    return std::any_of(params_.begin(), params_.end(),
                       [&](const parameter& p) { return starts_with(p.key, prefix + "."); });
}

std::string parameters::unknown_key_message(const std::string& key) const {
    std::vector<std::string> keys;
    std::string same_leaf;  // "latency" for "vru.latency"
    for (const auto& p : params_) {
        keys.push_back(p.key);
        if (same_leaf.empty() && p.key.size() > key.size() &&
            p.key.compare(p.key.size() - key.size() - 1, std::string::npos, "." + key) == 0)
            same_leaf = p.key;
    }
    std::string near = closest(key, keys);
    if (near.empty()) near = same_leaf;
    return "unknown key \"" + key + "\"" +
           (near.empty() ? " (`bumpsim config --dump` lists the keys)"
                         : " (did you mean " + near + "?)");
}

// ---- --set ----

void parameters::set(const std::string& assignment) {
    const std::string where = "--set " + assignment + ": ";
    const auto equals = assignment.find('=');
    if (equals == std::string::npos) throw user_error(where + "expected key=value");
    const std::string key = trimmed(assignment.substr(0, equals));
    const auto it = index_of_.find(key);
    if (it == index_of_.end()) {
        if (key.empty()) throw user_error(where + "the key is missing (expected key=value)");
        throw user_error(where + unknown_key_message(key));
    }
    parameter& p = params_[it->second];
    parameter_value value = parse_set_value(p, trimmed(assignment.substr(equals + 1)));
    const std::string problem = check(p, value);
    if (!problem.empty()) throw user_error(where + problem);
    p.value = std::move(value);
    p.source = "--set";
}

// ---- access ----

const parameter& parameters::get(const std::string& key) const {
    const parameter* p = find(key);
    if (!p) bug("no parameter \"" + key + "\" is declared");
    return *p;
}

bool parameters::has(const std::string& key) const { return find(key) != nullptr; }

const parameter& parameters::find_declared(const std::string& key, parameter_type type,
                                           const char* getter) const {
    const parameter& p = get(key);
    const bool string_like = type == parameter_type::string && p.type == parameter_type::choice;
    if (p.type != type && !string_like)
        bug(std::string(getter) + "(\"" + key + "\"): declared as " + expected_text(p));
    return p;
}

int64_t parameters::get_int(const std::string& key) const {
    return std::get<int64_t>(find_declared(key, parameter_type::integer, "get_int").value);
}
double parameters::get_real(const std::string& key) const {
    return std::get<double>(find_declared(key, parameter_type::real, "get_real").value);
}
bool parameters::get_bool(const std::string& key) const {
    return std::get<bool>(find_declared(key, parameter_type::boolean, "get_bool").value);
}
std::string parameters::get_string(const std::string& key) const {
    return std::get<std::string>(find_declared(key, parameter_type::string, "get_string").value);
}

std::vector<const parameter*> parameters::ordered() const {
    std::vector<std::string> groups{""};  // keys without a dot come first
    for (const auto& p : params_) {
        const auto dot = p.key.find('.');
        const std::string group = dot == std::string::npos ? "" : p.key.substr(0, dot);
        if (std::find(groups.begin(), groups.end(), group) == groups.end())
            groups.push_back(group);
    }
    std::vector<const parameter*> out;
    for (const auto& group : groups)
        for (const auto& p : params_)
            if (group.empty() ? p.key.find('.') == std::string::npos
                              : starts_with(p.key, group + "."))
                out.push_back(&p);
    return out;
}

bool is_host_setting(const std::string& key) { return key.rfind("host.", 0) == 0; }

nlohmann::json parameters::effective_json() const {
    nlohmann::json out = nlohmann::json::object();
    for (const parameter* p : ordered()) {
        if (is_host_setting(p->key)) continue;
        // The sampled-frame keys only in a sampled run's configuration: a whole frame's report
        // stays as it was before they existed (tlm/frame_sampler.h).
        if (p->key.rfind("sim.sample", 0) == 0 && get_real("sim.sample") >= 1.0) continue;
        // Likewise the hierarchical depth test only when it is on (docs/pipeline.md).
        if (p->key == "raster.hierarchical_depth" && !get_bool(p->key)) continue;
        std::string pointer = "/" + p->key;
        std::replace(pointer.begin(), pointer.end(), '.', '/');
        std::visit([&](const auto& v) { out[nlohmann::json::json_pointer(pointer)] = v; },
                   p->value);
    }
    return out;
}

// ---- command line ----

void add_config_options(CLI::App& cmd, config_cli& out) {
    cmd.add_option("--config", out.file,
                   "TOML configuration file, applied over the defaults and before --set")
        ->type_name("FILE");
    cmd.add_option("--set", out.sets,
                   "override one parameter (repeatable, applied in order after --config)")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
}

void apply(parameters& params, const config_cli& cli) {
    if (!cli.file.empty()) params.load_file(cli.file);
    for (const auto& assignment : cli.sets) params.set(assignment);
}

}  // namespace bumpsim
