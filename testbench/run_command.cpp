// `bumpsim run`: one frame through the SystemC pipeline -> DIR/frame.png, DIR/report.json and a
// summary table. `bumpsim config --dump`: every parameter of `run` with its effective value,
// unit and description.
#include "testbench/cost_stats.h"
#include "testbench/commands.h"
#include "testbench/fragment_capture.h"
#include "testbench/frame_run.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/config/presets.h"
#include "testbench/report.h"
#include "testbench/scene/scene_catalog.h"
#include "testbench/trace_outputs.h"
#include "model/errors.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace bumpsim {

namespace {

struct run_options {
    std::string scene = "plane";
    std::string out;
    std::string preset;  // "" or a preset name (testbench/config/presets.h), applied before --config
    config_cli config;
    fragment_capture_options capture;  // --fragments-csv, --fragments-rect, --record-fragments
    trace_options traces;              // --vcd, --perfetto, --stl (docs/traces.md)
};

std::string title_of(const run_options& o, const pipeline_config& c, const scene_data& s) {
    std::ostringstream t;
    t << "bumpsim run: scene " << o.scene << ", " << s.width << " x " << s.height << ", "
      << s.triangles.size() << " triangles; " << describe_pipeline(c);
    return t.str();
}

int run_frame(const run_options& o) {
    // Everything the user can get wrong is checked before the first SystemC object.
    const parameters params = effective_parameters(o.config, o.preset);
    const pipeline_config config = pipeline_config_from(params);
    const scene_data scene = resolve_scene(o.scene, params);
    require_distinct_frame_outputs(o.out, {o.capture.outputs(), o.traces.outputs()});
    fragment_capture capture(o.capture, scene, config, params, o.scene);
    frame_traces traces(o.traces, {o.scene, config.clock_mhz, params.effective_json()});
    make_output_dir(o.out);

    const auto p = simulate_frame([&] { return capture.make_pipeline(scene, config); },
                                  [&](pipeline& built) { traces.attach(built); });
    add_cost_stats(*p, config, unit_costs_from(params));
    finish_frame(o.out, *p, capture, traces, o.scene, params.effective_json(), title_of(o, config, scene));
    return 0;
}

}  // namespace

void add_run_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<run_options>();
    CLI::App* cmd = app.add_subcommand(
        "run", "Render one frame through the SystemC/TLM-2.0 pipeline: DIR/frame.png, DIR/report.json "
               "and a summary (docs/pipeline.md).");
    cmd->add_option("--scene", o->scene, "built-in scene name or scene file (docs/scenes.md)")
        ->capture_default_str();
    cmd->add_option("--out", o->out, "output directory (created when missing)")->required();
    cmd->add_option("--preset", o->preset, "start from a named configuration (bumpsim compare --list-presets), "
                                           "then --config and --set");
    add_config_options(*cmd, o->config);
    add_fragment_capture_options(*cmd, o->capture);
    add_trace_options(*cmd, o->traces);
    cmd->callback([&run, o] { run = [o] { return run_frame(*o); }; });
}

void add_config_command(CLI::App& app, command_runner& run) {
    auto cli = std::make_shared<config_cli>();
    auto dump = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand(
        "config", "The configuration of `bumpsim run`: --dump prints every parameter with its "
                  "effective value, unit, description, range and source (valid TOML).");
    cmd->add_flag("--dump", *dump, "print the effective configuration")->required();
    add_config_options(*cmd, *cli);
    // `dump` is captured so that it lives as long as the option that writes to it.
    cmd->callback([&run, cli, dump] {
        run = [cli] {
            effective_parameters(*cli).print_dump(std::cout);
            return 0;
        };
    });
}

}  // namespace bumpsim
