// `bumpsim shade`: the illumination unit alone, on vectors from a CSV file.
#include "model/illumination.h"
#include "testbench/config/atomic_file.h"
#include "testbench/commands.h"
#include "model/errors.h"
#include "testbench/unit/op_report.h"
#include "testbench/unit/polar_csv.h"
#include "testbench/unit/unit_options.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace bumpsim {

namespace {

struct shade_options {
    std::string algorithm;
    numeric_options numeric;
    phong_params phong;
    illumination_options unit;
    bool no_specular = false;
    std::string input, output;
};

std::string phong_text(const phong_params& p) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "Ia %.6g, Ii %.6g, ka %.6g, kd %.6g, ks %.6g, n %.6g",
                  p.ambient_intensity, p.light_intensity, p.ka, p.kd, p.ks, p.shininess);
    return buf;
}

int run_shade(const shade_options& o) {
    const numeric_config config = o.numeric.config();
    const auto unit = make_illumination(o.algorithm, config, o.phong, o.unit);

    csv_reader in(o.input);
    const polar_columns l = require_polar(in, "l");
    std::optional<polar_columns> h;
    if (!o.no_specular) h = require_polar(in, "h");
    const polar_columns np = require_polar(in, "np");
    std::vector<polar_columns> used{l};
    if (h) used.push_back(*h);
    used.push_back(np);

    atomic_output_file out(o.output);
    csv_row_writer rows(out.stream(), used,
                        {"n_dot_l", "n_dot_h", "diffuse", "specular", "intensity", "level"});
    uint64_t calls = 0;
    while (in.next()) {
        const polar vl = read_polar(in, l);
        polar vh;
        if (h) vh = read_polar(in, *h);
        const polar vn = read_polar(in, np);
        const shade_result r = unit->shade(vl, h ? &vh : nullptr, vn);
        require_finite(std::string(unit->name()) + " shade at " + in.where(), r.n_dot_l,
                       r.n_dot_h, r.diffuse, r.specular, r.intensity);
        rows.write(in, {r.n_dot_l, r.n_dot_h, r.diffuse, r.specular, r.intensity,
                        static_cast<double>(to_8bit(r.intensity))});
        ++calls;
    }
    check_table_accesses(unit->counts(), unit->tables(), unit->name());
    out.commit();

    std::cout << "shade: " << calls << " pixels from " << o.input << " -> " << o.output << "\n"
              << "algorithm: " << unit->name()
              << (o.unit.printed_e8_sign ? " (eqs. 28/29 with the printed sign, erratum E8)" : "")
              << (o.no_specular ? ", no specular path" : "") << "\n"
              << "numeric configuration: " << config.describe() << "\n"
              << "Phong: " << phong_text(o.phong) << "\n"
              << "ops per call: " << counts_per_call_text(unit->counts(), calls) << "\n";
    return 0;
}

}  // namespace

void add_shade_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<shade_options>();
    CLI::App* cmd = app.add_subcommand(
        "shade",
        "The illumination unit alone: shade each pixel of a CSV file. Input columns "
        "phi_l,theta_l,phi_h,theta_h,phi_np,theta_np (radians, reference space); output adds "
        "n_dot_l,n_dot_h,diffuse,specular,intensity,level (level = 8-bit output).");
    add_algorithm_option(cmd, o->algorithm, illumination_algorithm_names());
    add_numeric_options(cmd, o->numeric, true);
    add_phong_options(cmd, o->phong);
    cmd->add_flag("--printed-e8-sign", o->unit.printed_e8_sign,
                  "paper only: eqs. 28/29 as printed, with the sin-sin term's sign flipped (E8)");
    cmd->add_flag("--no-specular", o->no_specular,
                  "skip the specular path (phi_h, theta_h are then not needed)");
    cmd->add_option("--input", o->input, "input CSV file")->required();
    cmd->add_option("--output", o->output, "output CSV file (written atomically)")->required();
    cmd->callback([&run, o] { run = [o] { return run_shade(*o); }; });
}

}  // namespace bumpsim
