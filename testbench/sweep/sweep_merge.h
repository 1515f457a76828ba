// `bumpsim sweep-merge DIR... --out DIR`: joins the outputs of a sweep's shards (--shard i/N)
// into the output an unsharded run gives: every point exactly once, in point order. A point
// in two shards must have the same result there (host figures aside); a point in none, or
// shards of different sweeps (another spec or base configuration), are errors.
#pragma once

#include "testbench/sweep/sweep_spec.h"

#include <string>
#include <vector>

namespace bumpsim {

struct merge_summary {
    std::size_t points = 0;
    std::size_t errors = 0;  // error rows among them
    std::vector<plot_request> plots;
};

// Writes OUT/results.csv, OUT/results.jsonl, OUT/manifest.json and copies each shard's
// points/<id> directories into OUT/points (those already there are kept). Throws user_error.
merge_summary merge_sweeps(const std::vector<std::string>& inputs, const std::string& out_dir);

}  // namespace bumpsim
