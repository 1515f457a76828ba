// `bumpsim sweep SPEC --out DIR` and `bumpsim sweep-merge DIR... --out DIR` (docs/sweeps.md).
// Exit status: 0 when every point is ok (and every plot drawn), 1 when some point is an error
// row or a plot failed (the results are written all the same), 2 for bad input.
#include "testbench/commands.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/sweep_check.h"
#include "testbench/sweep/sweep_merge.h"
#include "testbench/sweep/sweep_plot.h"
#include "testbench/sweep/sweep_run.h"

#include <iostream>
#include <memory>
#include <set>

namespace bumpsim {
namespace {

struct sweep_cli {
    sweep_options options;
    std::string shard_text;
    bool plot = false;
    bool spawn_workers = false;
};

void print_outputs(const std::string& dir) {
    std::cout << "results: " << dir << "/results.csv, " << dir
              << "/results.jsonl; manifest: " << dir << "/manifest.json\n";
}

int finish(std::size_t errors, bool plot, const std::vector<plot_request>& plots,
           const std::string& dir) {
    std::size_t failed_plots = 0;
    if (plot) {
        if (plots.empty()) std::cerr << "bumpsim: --plot: the spec has no [[plot]] tables\n";
        failed_plots = run_plots(plots, dir);
    }
    return errors || failed_plots ? 1 : 0;
}

int run_sweep_command(sweep_cli& cli) {
    if (cli.options.worker.empty()) cli.options.check_settings = check_spec_parameters;
    if (!cli.shard_text.empty()) cli.options.part = parse_shard(cli.shard_text);
    const sweep_summary s = run_sweep(cli.options);
    std::cout << "sweep: " << s.points << " points";
    if (cli.options.part.count > 1) std::cout << " in shard " << cli.options.part.text();
    std::cout << ": " << s.spawned << " runs started, " << s.reused << " already done, " << s.errors
              << (s.errors == 1 ? " error row" : " error rows") << "\n";
    print_outputs(cli.options.out_dir);
    return finish(s.errors, cli.plot, s.plots, cli.options.out_dir);
}

}  // namespace

void add_sweep_command(CLI::App& app, command_runner& run) {
    auto cli = std::make_shared<sweep_cli>();
    CLI::App* cmd = app.add_subcommand(
        "sweep",
        "Run every point of a sweep spec (TOML: scene, base, [grid], [[point]], [reference], "
        "[[plot]]) as its own `bumpsim run` process, in parallel; write DIR/results.csv, "
        "DIR/results.jsonl, DIR/manifest.json and DIR/points/<id>/. Points already done are "
        "skipped. See docs/sweeps.md.");
    cmd->add_option("spec", cli->options.spec_path, "the sweep spec (TOML)")
        ->required()
        ->type_name("SPEC");
    cmd->add_option("--out", cli->options.out_dir, "output directory")
        ->required()
        ->type_name("DIR");
    cmd->add_option("--jobs,-j", cli->options.jobs,
                    "worker processes at once (default: the number of cores)")
        ->check(CLI::Range(1u, 4096u))
        ->type_name("N");
    cmd->add_option("--shard", cli->shard_text,
                    "run only the points with index % N == i (i is 0-based: 0 <= i < N); join "
                    "the shards' outputs with sweep-merge")
        ->type_name("i/N");
    cmd->add_option("--timeout", cli->options.timeout_seconds,
                    "seconds a point may run before its worker is killed and the point is an error "
                    "row (default 0: no limit)")
        ->check(CLI::Range(0.0, 1e7))
        ->type_name("SECONDS");
    cmd->add_flag("--plot", cli->plot, "draw the spec's [[plot]] tables after the sweep");
    cmd->add_option("--worker", cli->options.worker,
                    "executable run as `WORKER run ...` for each point (default: this bumpsim)")
        ->type_name("EXE");
    cmd->add_flag("--spawn-workers", cli->spawn_workers,
                  "start every point as a new process instead of forking it from this one (slower: "
                  "each pays the start-up; for comparison)");
    cmd->callback([&run, cli] {
        cli->options.fork_workers = !cli->spawn_workers;
        run = [cli] { return run_sweep_command(*cli); };
    });
}

void add_sweep_merge_command(CLI::App& app, command_runner& run) {
    struct merge_cli {
        std::vector<std::string> inputs;
        std::string out_dir;
        bool plot = false;
    };
    auto cli = std::make_shared<merge_cli>();
    CLI::App* cmd = app.add_subcommand(
        "sweep-merge",
        "Join the output directories of a sweep's shards (`bumpsim sweep --shard i/N`) into the "
        "output an unsharded sweep gives: every point once, in point order.");
    cmd->add_option("dirs", cli->inputs, "the shards' output directories")
        ->required()
        ->type_name("DIR...");
    cmd->add_option("--out", cli->out_dir, "output directory")->required()->type_name("DIR");
    cmd->add_flag("--plot", cli->plot, "draw the spec's [[plot]] tables after merging");
    cmd->callback([&run, cli] {
        run = [cli] {
            const merge_summary s = merge_sweeps(cli->inputs, cli->out_dir);
            std::cout << "sweep-merge: " << s.points << " points from " << cli->inputs.size()
                      << " shards, " << s.errors << (s.errors == 1 ? " error row" : " error rows")
                      << "\n";
            print_outputs(cli->out_dir);
            return finish(s.errors, cli->plot, s.plots, cli->out_dir);
        };
    });
}

}  // namespace bumpsim
