// `bumpsim tables`: every ROM of a numeric configuration as a Verilog $readmemh file.
#include "tables/hex_export.h"
#include "tables/table_set.h"
#include "testbench/config/atomic_file.h"
#include "testbench/commands.h"
#include "testbench/unit/unit_options.h"
#include "model/errors.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace bumpsim {

namespace {

struct tables_options {
    int index_bits = 10;
    int entry_bits = 16;
    int light_index_bits = 0;
    phong_params phong;
    std::string out_dir;
};

int run_tables(const tables_options& o) {
    numeric_config config;
    config.index_bits = o.index_bits;
    config.entry_bits = o.entry_bits;
    config.light_index_bits = o.light_index_bits;
    const table_set tables(config, o.phong);

    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if (ec || !fs::is_directory(o.out_dir))
        throw user_error(o.out_dir + ": cannot create output directory" +
                         (ec ? ": " + ec.message() : std::string()));

    std::cout << "tables: " << config.describe() << " -> " << o.out_dir << "/\n";
    int name_width = 0;
    for (int i = 0; i < table_count; ++i)
        name_width = std::max(name_width,
                              static_cast<int>(tables[static_cast<table_id>(i)].name().size()));
    for (int i = 0; i < table_count; ++i) {
        const lookup_table& t = tables[static_cast<table_id>(i)];
        const std::string path = (fs::path(o.out_dir) / (t.name() + ".hex")).string();
        atomic_output_file out(path);
        write_readmemh(out.stream(), t);
        out.commit();
        char line[64];
        std::snprintf(line, sizeof line, "  %-*s %6u x %-7s ", name_width, t.name().c_str(),
                      t.index().size(), t.entry_format().describe().c_str());
        std::cout << line << path << "\n";
    }
    return 0;
}

}  // namespace

void add_tables_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<tables_options>();
    CLI::App* cmd = app.add_subcommand(
        "tables",
        "Write the contents of every ROM table as a Verilog $readmemh file DIR/<table>.hex, "
        "with a header comment giving function, domain, index format and entry format.");
    cmd->add_option("--index-bits", o->index_bits, "table address width, 4..16")
        ->required()
        ->check(CLI::Range(4, 16));
    cmd->add_option("--entry-bits", o->entry_bits, "table entry width, 8..32")
        ->check(CLI::Range(8, 32))
        ->capture_default_str();
    cmd->add_option("--light-index-bits", o->light_index_bits,
                    "address width of the diffuse and specular light tables, 4..16 (default: "
                    "--index-bits)")
        ->check(CLI::Range(4, 16));
    add_phong_options(cmd, o->phong);
    cmd->add_option("--out", o->out_dir, "output directory (created if needed)")->required();
    cmd->callback([&run, o] { run = [o] { return run_tables(*o); }; });
}

}  // namespace bumpsim
