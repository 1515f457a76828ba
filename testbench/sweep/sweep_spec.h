// A sweep specification (TOML, the configuration's file family) and its expansion into points.
// Plain C++, no processes: `bumpsim sweep` (sweep_run.h) runs the points this produces.
//
//   scene = "plane"                      # optional; the run command's default scene otherwise
//   base  = "paper.toml"                 # optional; relative to this file
//   [set]                                # optional; the same overrides for every point
//   "frame.width" = 64
//   [grid]                               # cartesian product, keys in file order, last fastest
//   "vru.latency" = [1, 2, 4]            # a list ...
//   "numeric.index_bits" = { from = 6, to = 12, step = 2 }  # ... a range by step ...
//   "clock.mhz" = { from = 200.0, to = 400.0, count = 3 }   # ... or by count
//   [[point]]                            # explicit points, after the grid's
//   "vru.algorithm" = "cartesian"
//   [reference]                          # optional: image error against this override
//   set = { "vru.algorithm" = "reference" }
//   [[plot]]                             # optional: what `--plot` draws (traces/analysis/plot_sweep.py)
//   x = "numeric.index_bits"
//   y = "psnr_db"                        # y2 = "host.seconds", group = "vru.latency", file, ...
//
// docs/sweeps.md describes every key.
// A configuration key may be written quoted ("vru.latency") or as TOML dotted keys
// (vru.latency, [grid.vru]); both mean the same. Every mistake (an unknown key, an empty list,
// a range without points, a duplicate point) is a user_error "FILE:LINE:COL: KEY: ...".
#pragma once

#include "testbench/config/parameters.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bumpsim {

// One configuration override: a dotted key and a typed value (int64_t, double, bool, string).
using setting = std::pair<std::string, parameter_value>;

// The value as `--set key=VALUE` and a CSV cell write it: strings as they are, numbers and
// booleans as TOML writes them (reals in shortest round-trip form, always with '.' or 'e').
std::string value_text(const parameter_value& value);

// FNV-1a, 64 bits, and its 16 lower-case hex digits.
uint64_t fnv1a64(std::string_view text);
std::string hex64(uint64_t value);

// The result columns, in column order: the headline figures of a point's report.json (dotted
// paths), the image-error columns (only with a [reference]) and the host-timing figures, which
// are not deterministic and are left out of every comparison (sweep-merge, tests).
const std::vector<std::string>& headline_figures();
const std::vector<std::string>& image_error_columns();  // psnr_db, max_error
const std::vector<std::string>& host_figures();         // host.seconds

// Everything that decides one `bumpsim run`: its identity.
struct run_settings {
    std::string scene;          // "" for the run command's default
    std::string base_path;      // the base configuration file, "" for none
    std::string base_hash;      // hex64 of the base file's content ("" for none)
    std::vector<setting> sets;  // sorted by key, each key once

    // Sets (replaces or adds) one override, keeping `sets` sorted.
    void apply(const setting& s);
    // "scene=...\nbase=<hash>\nkey=<TOML value>\n...": the text the id hashes. The base file
    // counts by its content, not its path, so a moved spec keeps its points.
    std::string canonical_text() const;
    std::string id() const { return hex64(fnv1a64(canonical_text())); }
};

struct sweep_point {
    std::size_t index = 0;       // position in the sweep, 0-based
    std::string id;              // run.id()
    std::vector<setting> swept;  // this point's swept values, in spec order
    run_settings run;
    std::string reference_id;  // "" when the spec has no [reference]
    run_settings reference;    // run with the reference overrides applied
};

struct plot_request {
    std::string x, y, y2, group;  // result columns; y2 and group may be ""
    std::string preset, title;    // may be ""
    std::string file;             // relative to the sweep's output directory
};

struct sweep_spec {
    std::string path;  // as given
    std::string text;  // the file's content
    std::string hash;  // hex64 of the content
    std::string scene;
    std::string base_path;                // resolved against the spec's directory ("" for none)
    std::string base_hash;                // hex64 of its content
    std::vector<setting> fixed;           // [set]
    std::vector<std::string> swept_keys;  // result columns, in spec order
    bool has_reference = false;
    std::vector<setting> reference_set;
    std::vector<sweep_point> points;
    std::vector<plot_request> plots;
};

// The [[plot]] presets traces/analysis/plot_sweep.py draws (its PRESETS; tests/sweep checks that
// the two lists agree).
const std::vector<std::string>& plot_preset_names();

// Checks the settings a spec gives (each distinct key and value once: [set], every [grid] value,
// [[point]] and [reference]) against the run's parameters on top of the base configuration
// (absolute path, "" for none) before the spec is expanded into points; throws user_error.
using setting_check = std::function<void(const std::string& base_path, const std::vector<setting>& settings)>;

// Reads and expands a spec file. Throws user_error naming the file, line, column and key;
// `check` (optional) runs before the expansion, its error prefixed with the file.
sweep_spec load_sweep_spec(const std::string& path, const setting_check& check = {});
// The same from text; `path` names the file in messages and anchors a relative `base`.
sweep_spec parse_sweep_spec(const std::string& text, const std::string& path, const setting_check& check = {});

// The values of a range, `to` included when the steps reach it within rounding: integers when
// from, to (and step) are integers and every value is whole, reals otherwise (each rounded to
// 15 significant digits, so that 0.1 steps give 0.3, not 0.30000000000000004). Exactly one of
// step and count is given (the other is nullopt-like: pass has_step / has_count). Throws
// user_error with `what` (e.g. "FILE:3:1: grid.x") on a range without values.
std::vector<parameter_value> range_values(const parameter_value& from, const parameter_value& to,
                                          const parameter_value* step, const parameter_value* count,
                                          const std::string& what);

// Limits that keep a typo (step 1e-9) from expanding into billions of points.
constexpr std::size_t max_values_per_key = 100000;
constexpr std::size_t max_points = 1000000;

// --shard i/N: the points with index % N == i (i is 0-based, 0 <= i < N).
struct shard {
    std::size_t index = 0, count = 1;
    bool holds(std::size_t point_index) const { return point_index % count == index; }
    std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};
// Parses "i/N"; throws user_error "--shard TEXT: ..." when malformed or i >= N.
shard parse_shard(const std::string& text);

}  // namespace bumpsim
