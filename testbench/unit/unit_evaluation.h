// The unit-level evaluation: each rotation and illumination algorithm, in each numeric
// configuration, against `reference` (double precision) on a deterministic input set.
#pragma once

#include "model/datapath.h"
#include "tables/table_set.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim {

struct eval_settings {
    uint64_t samples = 200000;  // per block
    uint64_t seed = 1;
    bool timing = false;        // measure host ns per call (not deterministic)
};

struct error_stats {
    double mean = 0.0;
    double p99 = 0.0;             // 99th percentile, nearest rank: sorted[ceil(0.99 n) - 1]
    double max = 0.0;
    double exact_fraction = 0.0;  // share of samples with zero error
};
error_stats summarize(std::vector<double> errors);

struct eval_config {
    std::string label;  // "float", "8-bit", ...
    numeric_config config;
};
// float, and 8-, 10- and 12-bit tables with 16-bit entries and a 32-bit datapath.
std::vector<eval_config> standard_configs();

struct eval_row {
    std::string algorithm;
    eval_config config;
    error_stats error;
    op_counts counts;        // totals over all calls
    uint64_t calls = 0;
    double ns_per_call = -1.0;  // < 0: not measured
};

struct eval_block {
    std::string id;          // JSON key, e.g. "rotation_lit"
    std::string title;
    std::string inputs;      // the input distribution, in words
    std::string metric;      // what the error figures are
    std::string unit;        // "degrees" or "levels"
    std::vector<eval_row> rows;
};

enum class rotation_inputs {
    lit,           // N uniform on the sphere, A uniform on the hemisphere about N
    whole_sphere,  // N and A uniform on the sphere
};

eval_block evaluate_rotation(const eval_settings& s, rotation_inputs inputs,
                             const std::vector<std::string>& algorithms,
                             const std::vector<eval_config>& configs);
eval_block evaluate_illumination(const eval_settings& s,
                                 const std::vector<std::string>& algorithms,
                                 const std::vector<eval_config>& configs);

// The default evaluation: rotation (lit), rotation (whole sphere, paper and exact-angular,
// float and 10-bit), illumination.
std::vector<eval_block> evaluate_units(const eval_settings& s);

}  // namespace bumpsim
