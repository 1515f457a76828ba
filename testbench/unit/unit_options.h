// Command-line options shared by the unit-level subcommands (rotate, shade, tables): the
// algorithm, the numeric configuration and the Phong parameters. Every value is checked by
// CLI11 while parsing, so that a bad one is a message naming the option (exit status 2)
// before any file is opened.
#pragma once

#include "tables/table_set.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace bumpsim {

// --tables T [--entry-bits M] [--datapath-bits B] [--light-index-bits L]
struct numeric_options {
    std::string tables;        // "float" or an index width 4..16
    int entry_bits = 16;
    int datapath_bits = 32;
    int light_index_bits = 0;  // 0: same as the index width

    numeric_config config() const;
};

// --algorithm NAME, one of `names`, required.
void add_algorithm_option(CLI::App* cmd, std::string& algorithm,
                          const std::vector<std::string>& names);
void add_numeric_options(CLI::App* cmd, numeric_options& o, bool with_light_tables);
// --ka --kd --ks --shininess --ambient-intensity --light-intensity, defaults from phong_params.
void add_phong_options(CLI::App* cmd, phong_params& p);

// A CLI11 check that a value is a finite number in [lo, hi].
CLI::Validator finite_in(double lo, double hi);

}  // namespace bumpsim
