// `bumpsim rotate`: the vector rotation unit alone, on vectors from a CSV file.
#include "model/rotation.h"
#include "testbench/config/atomic_file.h"
#include "testbench/commands.h"
#include "model/errors.h"
#include "testbench/unit/op_report.h"
#include "testbench/unit/polar_csv.h"
#include "testbench/unit/unit_options.h"

#include <iostream>
#include <memory>

namespace bumpsim {

namespace {

struct rotate_options {
    std::string algorithm;
    numeric_options numeric;
    std::string input, output;
};

int run_rotate(const rotate_options& o) {
    const numeric_config config = o.numeric.config();
    const auto unit = make_rotation(o.algorithm, config);

    csv_reader in(o.input);
    const polar_columns a = require_polar(in, "a");
    const polar_columns n = require_polar(in, "n");
    const auto t = find_polar(in, "t");
    std::vector<polar_columns> used{a, n};
    if (t) used.push_back(*t);

    atomic_output_file out(o.output);
    csv_row_writer rows(out.stream(), used, {"phi_r", "theta_r"});
    uint64_t calls = 0;
    while (in.next()) {
        const polar va = read_polar(in, a), vn = read_polar(in, n);
        polar vt;
        if (t) vt = read_polar(in, *t);
        const polar r = unit->rotate(va, vn, t ? &vt : nullptr);
        require_finite(std::string(unit->name()) + " rotate at " + in.where(), r.phi, r.theta);
        if (!(r.phi >= 0.0 && r.phi < two_pi && r.theta >= 0.0 && r.theta <= pi))
            throw model_bug(std::string(unit->name()) + " rotate at " + in.where() +
                            ": result out of range (" + exact_text(r.phi) + ", " +
                            exact_text(r.theta) + ")");
        rows.write(in, {r.phi, r.theta});
        ++calls;
    }
    check_table_accesses(unit->counts(), unit->tables(), unit->name());
    out.commit();

    std::cout << "rotate: " << calls << " vectors from " << o.input << " -> " << o.output << "\n"
              << "algorithm: " << unit->name() << "\n"
              << "numeric configuration: " << config.describe() << "\n"
              << "ops per call: " << counts_per_call_text(unit->counts(), calls) << "\n";
    return 0;
}

}  // namespace

void add_rotate_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<rotate_options>();
    CLI::App* cmd = app.add_subcommand(
        "rotate",
        "The vector rotation unit alone: rotate each vector A of a CSV file into the reference "
        "space of its normal N. Input columns phi_a,theta_a,phi_n,theta_n (radians), optional "
        "phi_t,theta_t (a tangent); output adds phi_r,theta_r.");
    add_algorithm_option(cmd, o->algorithm, rotation_algorithm_names());
    add_numeric_options(cmd, o->numeric, false);
    cmd->add_option("--input", o->input, "input CSV file")->required();
    cmd->add_option("--output", o->output, "output CSV file (written atomically)")->required();
    cmd->callback([&run, o] { run = [o] { return run_rotate(*o); }; });
}

}  // namespace bumpsim
