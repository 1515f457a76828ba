// `bumpsim sweep SPEC --out DIR`: every point of a spec (sweep_spec.h) as its own `bumpsim run`
// process into DIR/points/<id>/ (frame.png, report.json, stdout.txt, stderr.txt), reference
// renders beside them under their own ids (a reference configuration shared by several points
// is rendered once), then DIR/results.csv, DIR/results.jsonl (sweep_results.h) and
// DIR/manifest.json, each written atomically.
//
// Resumption: a run whose DIR/points/<id>/report.json is complete is not started again; a
// failed one is. So re-running a finished sweep spawns nothing and rewrites the same results.
#pragma once

#include "testbench/sweep/sweep_results.h"
#include "testbench/sweep/sweep_spec.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace bumpsim {

struct sweep_options {
    std::string spec_path;
    std::string out_dir;
    unsigned jobs = 0;     // worker processes at once; 0: the number of cores
    shard part;            // --shard i/N
    std::string worker;    // executable run as `WORKER run ...` per point; "": this one
    bool progress = true;  // the progress line, when stderr is a terminal
    // Workers that are this bumpsim are forked from the sweep process (no new exec, the
    // libraries loaded once); false: each is a new process (--spawn-workers).
    bool fork_workers = true;
    double timeout_seconds = 0;  // per point; 0 = none
    // Checks the spec's settings before it is expanded and anything is made or run (the
    // `bumpsim` executable checks every key and value against its parameters); throws
    // user_error. Empty: no check.
    setting_check check_settings;
};

struct sweep_summary {
    std::size_t points = 0;   // points in this shard
    std::size_t spawned = 0;  // runs started (points and references)
    std::size_t reused = 0;   // runs already complete from an earlier sweep
    std::size_t errors = 0;   // error rows
    std::vector<plot_request> plots;
};

// Throws user_error on a bad spec or an unusable output directory; failing points are error
// rows, not exceptions.
sweep_summary run_sweep(const sweep_options& options);

// The manifest's fixed part: tool version, git revision, the spec (text, hash, scene, base,
// swept keys, reference, plots).
nlohmann::ordered_json manifest_head(const sweep_spec& spec);
// The layout and plots a manifest describes (sweep-merge works from manifests).
results_layout layout_of_manifest(const nlohmann::ordered_json& manifest);
std::vector<plot_request> plots_of_manifest(const nlohmann::ordered_json& manifest);

}  // namespace bumpsim
