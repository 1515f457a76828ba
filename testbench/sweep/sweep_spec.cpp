// Reading a sweep spec (toml++) and expanding it into points: grid in file order with the last
// key fastest, then the listed points.
#include "testbench/sweep/sweep_spec.h"

#include "model/errors.h"
#include "testbench/config/atomic_file.h"
#include "testbench/config/toml_text.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace bumpsim {
namespace {

namespace fs = std::filesystem;
using position = toml::source_position;

// A key of a (possibly nested) table, flattened to its dotted configuration key.
struct leaf {
    std::string key;
    const toml::node* node;
    position at;  // where the key is written
};

bool is_config_key(const std::string& key) {
    if (key.empty() || key.front() == '.' || key.back() == '.' ||
        key.find("..") != std::string::npos)
        return false;
    return std::all_of(key.begin(), key.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
}

std::string node_kind(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::table:
            return "a table";
        case toml::node_type::array:
            return "a list";
        case toml::node_type::string:
            return "a string";
        case toml::node_type::integer:
            return "an integer";
        case toml::node_type::floating_point:
            return "a real number";
        case toml::node_type::boolean:
            return "a boolean";
        default:
            return "a date or time";
    }
}

class spec_reader {
public:
    explicit spec_reader(std::string path) : path_(std::move(path)) {}

    [[noreturn]] void fail(const position& at, const std::string& what,
                           const std::string& message) const {
        throw user_error(path_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                         ": " + what + ": " + message);
    }

    // The keys of `table` as dotted configuration keys in file order; a sub-table is a key
    // prefix unless `is_value` says it is a value (a range).
    std::vector<leaf> flatten(const toml::table& table, const std::string& what,
                              const std::function<bool(const toml::table&)>& is_value = {}) const {
        std::vector<leaf> leaves;
        std::function<void(const toml::table&, const std::string&)> walk =
            [&](const toml::table& t, const std::string& prefix) {
                for (auto&& [name, node] : t) {
                    const std::string key = prefix.empty() ? std::string(name.str())
                                                           : prefix + "." + std::string(name.str());
                    const auto* sub = node.as_table();
                    if (sub && !(is_value && is_value(*sub)))
                        walk(*sub, key);
                    else
                        leaves.push_back({key, &node, name.source().begin});
                }
            };
        walk(table, "");
        std::stable_sort(leaves.begin(), leaves.end(),
                         [](const leaf& a, const leaf& b) { return a.at < b.at; });
        std::set<std::string> seen;
        for (const leaf& l : leaves) {
            if (!is_config_key(l.key))
                fail(l.at, what + " " + l.key,
                     "not a configuration key (dotted names of letters, digits, _ and -)");
            if (!seen.insert(l.key).second) fail(l.at, what + " " + l.key, "given twice");
        }
        return leaves;
    }

    parameter_value scalar(const toml::node& node, const position& key_at,
                           const std::string& what) const {
        const position at = node.source().begin ? node.source().begin : key_at;
        if (auto i = node.value_exact<int64_t>()) return *i;
        if (auto d = node.value_exact<double>()) {
            if (!std::isfinite(*d)) fail(at, what, "not a finite number");
            return *d;
        }
        if (auto b = node.value_exact<bool>()) return *b;
        if (auto s = node.value_exact<std::string>()) return *s;
        fail(at, what, "expected a number, a boolean or a string, got " + node_kind(node));
    }

    std::vector<setting> settings(const toml::table& table, const std::string& what) const {
        std::vector<setting> out;
        for (const leaf& l : flatten(table, what))
            out.emplace_back(l.key, scalar(*l.node, l.at, what + " " + l.key));
        return out;
    }

    std::string string_of(const toml::node& node, const position& at,
                          const std::string& what) const {
        const auto s = node.value_exact<std::string>();
        if (!s) fail(at, what, "expected a string, got " + node_kind(node));
        return *s;
    }

    const toml::table& table_of(const toml::node& node, const position& at,
                                const std::string& what) const {
        const auto* t = node.as_table();
        if (!t) fail(at, what, "expected a table, got " + node_kind(node));
        return *t;
    }

    // `[[name]]`: an array of tables.
    std::vector<const toml::table*> tables_of(const toml::node& node, const position& at,
                                              const std::string& what) const {
        const auto* array = node.as_array();
        std::vector<const toml::table*> tables;
        if (array)
            for (const auto& element : *array) tables.push_back(element.as_table());
        if (!array || std::count(tables.begin(), tables.end(), nullptr))
            fail(at, what, "expected tables written as [[" + what + "]]");
        return tables;
    }

    std::vector<parameter_value> grid_values(const leaf& l) const {
        const std::string what = "[grid] " + l.key;
        const position at = l.node->source().begin ? l.node->source().begin : l.at;
        if (const auto* list = l.node->as_array()) {
            if (list->empty()) fail(at, what, "empty list");
            std::vector<parameter_value> values;
            std::set<std::string> seen;
            for (const auto& element : *list) {
                if (element.is_array() || element.is_table())
                    fail(at, what, "a list element must be a number, a boolean or a string");
                values.push_back(scalar(element, at, what));
                if (!seen.insert(toml_value_text(values.back())).second)
                    fail(at, what, "the list gives " + toml_value_text(values.back()) + " twice");
            }
            return values;
        }
        const auto* range = l.node->as_table();
        if (!range)
            fail(at, what,
                 "expected a list [a, b, ...] or a range { from, to, step } or { from, to, "
                 "count }, got " +
                     node_kind(*l.node));
        std::map<std::string, parameter_value> parts;
        for (auto&& [name, node] : *range) {
            const std::string part(name.str());
            if (part != "from" && part != "to" && part != "step" && part != "count")
                fail(name.source().begin, what + "." + part,
                     "unknown range key (from, to, and step or count)");
            const parameter_value v = scalar(node, name.source().begin, what + "." + part);
            if (std::holds_alternative<bool>(v) || std::holds_alternative<std::string>(v))
                fail(name.source().begin, what + "." + part, "expected a number");
            parts[part] = v;
        }
        for (const char* required : {"from", "to"})
            if (!parts.count(required)) fail(at, what, std::string("range without ") + required);
        const bool has_step = parts.count("step"), has_count = parts.count("count");
        if (has_step == has_count) fail(at, what, "a range needs exactly one of step and count");
        const std::string where =
            path_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " + what;
        return range_values(parts["from"], parts["to"], has_step ? &parts["step"] : nullptr,
                            has_count ? &parts["count"] : nullptr, where);
    }

    const std::string& path() const { return path_; }

private:
    std::string path_;
};

const std::set<std::string> top_level_keys = {"scene", "base",      "set", "grid",
                                              "point", "reference", "plot"};
}  // namespace

const std::vector<std::string>& plot_preset_names() {
    static const std::vector<std::string> names = {"throughput", "bandwidth", "image-error"};
    return names;
}

namespace {

const std::set<std::string> plot_keys = {"x", "y", "y2", "group", "preset", "title", "file"};

// [[plot]] tables: their columns must be result columns of this spec.
std::vector<plot_request> read_plots(const spec_reader& in, const toml::node& node,
                                     const position& at, const sweep_spec& spec) {
    std::vector<std::string> columns = spec.swept_keys;
    for (const auto* names : {&headline_figures(), &host_figures()})
        columns.insert(columns.end(), names->begin(), names->end());
    if (spec.has_reference)
        columns.insert(columns.end(), image_error_columns().begin(), image_error_columns().end());
    std::vector<plot_request> plots;
    for (const toml::table* t : in.tables_of(node, at, "plot")) {
        const std::string what = "[[plot]] #" + std::to_string(plots.size() + 1);
        plot_request plot;
        plot.file = "plot-" + std::to_string(plots.size() + 1) + ".png";
        for (auto&& [name, value_node] : *t) {
            const std::string key(name.str());
            const position key_at = name.source().begin;
            if (!plot_keys.count(key))
                in.fail(key_at, what + " " + key,
                        "unknown plot key (x, y, y2, group, preset, title, file)");
            const std::string value = in.string_of(value_node, key_at, what + " " + key);
            const bool is_column = key == "x" || key == "y" || key == "y2" || key == "group";
            if (is_column && std::find(columns.begin(), columns.end(), value) == columns.end())
                in.fail(key_at, what + " " + key,
                        "\"" + value + "\" is not a result column (a swept key, a figure" +
                            (spec.has_reference ? ", psnr_db, max_error" : "") +
                            " or host.seconds)");
            if (key == "preset") {
                const auto& names = plot_preset_names();
                if (std::find(names.begin(), names.end(), value) == names.end()) {
                    std::string list;
                    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
                    in.fail(key_at, what + " preset", "unknown plot preset '" + value + "' (" + list + ")");
                }
            }
            if (key == "file") {
                const fs::path file(value);
                if (value.empty() || file.is_absolute() || value.find("..") != std::string::npos ||
                    file.extension() != ".png")
                    in.fail(key_at, what + " file",
                            "a .png file name relative to the output directory, without ..");
            }
            (key == "x"        ? plot.x
             : key == "y"      ? plot.y
             : key == "y2"     ? plot.y2
             : key == "group"  ? plot.group
             : key == "preset" ? plot.preset
             : key == "title"  ? plot.title
                               : plot.file) = value;
        }
        if (plot.x.empty()) in.fail(t->source().begin, what, "needs x");
        if (plot.y.empty() && plot.preset.empty())
            in.fail(t->source().begin, what, "needs y (or a preset)");
        plots.push_back(plot);
    }
    return plots;
}

// [reference]: set = { key = value, ... }, not empty.
std::vector<setting> read_reference(const spec_reader& in, const toml::node& node,
                                    const position& at) {
    const toml::table& table = in.table_of(node, at, "[reference]");
    for (auto&& [name, value] : table)
        if (name.str() != "set")
            in.fail(name.source().begin, "[reference] " + std::string(name.str()),
                    "unknown key (set)");
    const auto* set = table.get("set");
    if (!set) in.fail(at, "[reference]", "needs set = { key = value, ... }");
    std::vector<setting> settings =
        in.settings(in.table_of(*set, at, "[reference] set"), "[reference] set");
    if (settings.empty())
        in.fail(at, "[reference] set", "empty: the reference would be the point itself");
    return settings;
}

}  // namespace

sweep_spec load_sweep_spec(const std::string& path, const setting_check& check) {
    return parse_sweep_spec(read_input_text(path, "a sweep spec"), path, check);
}

sweep_spec parse_sweep_spec(const std::string& text, const std::string& path, const setting_check& check) {
    const spec_reader in(path);
    const toml::table root = parse_toml_text(text, path);
    sweep_spec spec;
    spec.path = path;
    spec.text = text;
    spec.hash = hex64(fnv1a64(text));

    std::map<std::string, std::pair<const toml::node*, position>> top;
    for (auto&& [name, node] : root) {
        const std::string key(name.str());
        if (!top_level_keys.count(key))
            in.fail(name.source().begin, key,
                    "unknown sweep key (scene, base, set, grid, point, reference, plot)");
        top[key] = {&node, name.source().begin};
    }
    auto entry = [&](const char* key) -> const std::pair<const toml::node*, position>* {
        const auto it = top.find(key);
        return it == top.end() ? nullptr : &it->second;
    };

    if (const auto* e = entry("scene")) {
        spec.scene = in.string_of(*e->first, e->second, "scene");
        if (spec.scene.empty()) in.fail(e->second, "scene", "empty scene name");
    }
    run_settings common;
    common.scene = spec.scene;
    if (const auto* e = entry("base")) {
        const fs::path base = in.string_of(*e->first, e->second, "base");
        if (base.empty()) in.fail(e->second, "base", "empty file name");
        const fs::path resolved = base.is_absolute() ? base : fs::path(path).parent_path() / base;
        spec.base_path = fs::absolute(resolved).lexically_normal().string();
        std::string content;
        try {
            content = read_input_text(spec.base_path, "a configuration file");
        } catch (const user_error& error) {
            in.fail(e->second, "base", error.what());
        }
        common.base_path = spec.base_path;
        common.base_hash = spec.base_hash = hex64(fnv1a64(content));
    }
    if (const auto* e = entry("set")) {
        spec.fixed = in.settings(in.table_of(*e->first, e->second, "[set]"), "[set]");
        for (const setting& s : spec.fixed) common.apply(s);
    }

    // Swept values: the grid's keys, then the listed points'.
    struct swept_key {
        leaf where;
        std::vector<parameter_value> values;
    };
    std::vector<swept_key> grid;
    auto note_swept = [&](const leaf& l, const std::string& what) {
        for (const setting& s : spec.fixed)
            if (s.first == l.key)
                in.fail(l.at, what + " " + l.key, "also in [set]: sweep it or fix it, not both");
        if (std::find(spec.swept_keys.begin(), spec.swept_keys.end(), l.key) ==
            spec.swept_keys.end())
            spec.swept_keys.push_back(l.key);
    };
    if (const auto* e = entry("grid")) {
        const toml::table& table = in.table_of(*e->first, e->second, "[grid]");
        const auto is_range = [](const toml::table& t) {
            return t.is_inline() || t.contains("from");
        };
        for (const leaf& l : in.flatten(table, "[grid]", is_range)) {
            note_swept(l, "[grid]");
            grid.push_back({l, in.grid_values(l)});
        }
    }
    std::vector<std::pair<std::vector<setting>, position>> listed;
    if (const auto* e = entry("point")) {
        std::size_t n = 0;
        for (const toml::table* t : in.tables_of(*e->first, e->second, "point")) {
            const std::string what = "[[point]] #" + std::to_string(++n);
            if (t->empty()) in.fail(t->source().begin, what, "a point without settings");
            for (const leaf& l : in.flatten(*t, what)) note_swept(l, what);
            listed.emplace_back(in.settings(*t, what), t->source().begin);
        }
    }

    std::size_t grid_points = grid.empty() ? 0 : 1;
    for (const swept_key& k : grid) {
        if (grid_points > max_points / k.values.size())
            in.fail(k.where.at, "[grid]",
                    "more than " + std::to_string(max_points) + " points in the grid");
        grid_points *= k.values.size();
    }
    if (grid_points + listed.size() == 0)
        throw user_error(path + ": no points: give a [grid] or [[point]] tables");
    if (grid_points + listed.size() > max_points)
        throw user_error(path + ": more than " + std::to_string(max_points) + " points");

    if (const auto* e = entry("reference")) {
        spec.reference_set = read_reference(in, *e->first, e->second);
        spec.has_reference = true;
    }
    if (check) {  // before the expansion: a typo in a large grid is one message, at once
        std::vector<setting> distinct;
        std::set<std::string> seen;
        auto note = [&](const setting& s) {
            if (seen.insert(s.first + "=" + value_text(s.second)).second) distinct.push_back(s);
        };
        for (const setting& s : spec.fixed) note(s);
        for (const swept_key& k : grid)
            for (const parameter_value& v : k.values) note({k.where.key, v});
        for (const auto& point : listed)
            for (const setting& s : point.first) note(s);
        for (const setting& s : spec.reference_set) note(s);
        try {
            check(spec.base_path, distinct);
        } catch (const user_error& e) {
            throw user_error(path + ": " + e.what());
        }
    }

    std::map<std::string, std::size_t> index_of_id;
    auto add_point = [&](std::vector<setting> swept, const position& at, const std::string& what) {
        sweep_point p;
        p.index = spec.points.size();
        p.swept = std::move(swept);
        p.run = common;
        for (const setting& s : p.swept) p.run.apply(s);
        p.id = p.run.id();
        if (spec.has_reference) {
            p.reference = p.run;
            for (const setting& s : spec.reference_set) p.reference.apply(s);
            p.reference_id = p.reference.id();
        }
        const auto [it, fresh] = index_of_id.emplace(p.id, p.index);
        if (!fresh)
            in.fail(at, what,
                    "the same settings as point " + std::to_string(it->second) + " (0-based)");
        spec.points.push_back(std::move(p));
    };
    std::vector<std::size_t> digit(grid.size(), 0);  // odometer, last key fastest
    for (std::size_t n = 0; n < grid_points; ++n) {
        std::vector<setting> swept;
        for (std::size_t k = 0; k < grid.size(); ++k)
            swept.emplace_back(grid[k].where.key, grid[k].values[digit[k]]);
        add_point(std::move(swept), grid.front().where.at, "[grid]");
        for (std::size_t k = grid.size(); k-- > 0;) {
            if (++digit[k] < grid[k].values.size()) break;
            digit[k] = 0;
        }
    }
    for (std::size_t n = 0; n < listed.size(); ++n)
        add_point(listed[n].first, listed[n].second, "[[point]] #" + std::to_string(n + 1));

    if (const auto* e = entry("plot")) spec.plots = read_plots(in, *e->first, e->second, spec);
    return spec;
}

}  // namespace bumpsim
