// `bumpsim replay FILE [--config F] [--set key=value]... --out DIR`: a recorded fragment
// stream (`bumpsim run --record-fragments FILE`) through the pipeline again, with the recorded
// configuration changed by --config and --set, without rasterizing: DIR/frame.png and
// DIR/report.json as `run` writes them. The keys that shape the fragments must stay as
// recorded (docs/replay.md).
#include "testbench/cost_stats.h"
#include "testbench/commands.h"
#include "testbench/fragment_capture.h"
#include "traces/fragment_record.h"
#include "testbench/frame_run.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/report.h"
#include "testbench/scene/scene_catalog.h"
#include "testbench/scene/scene.h"
#include "testbench/trace_outputs.h"
#include "model/errors.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <unistd.h>

namespace bumpsim {

namespace {

struct replay_options {
    std::string record;
    std::string out;
    config_cli config;
    fragment_capture_options capture;
    trace_options traces;
};

// The keys the fragments and their recorded depth tests depend on (besides scene.*, and material.ks
// through whether it is 0).
const std::set<std::string>& fragment_keys() {
    static const std::set<std::string> keys{
        "frame.width",          "frame.height",          "raster.batch",          "raster.span_length",
        "raster.tile_size",     "raster.interpolation",  "raster.subpixel_bits",  "raster.cull_backfaces",
        "raster.vectors",       "raster.hierarchical_depth", "light.viewer"};
    return keys;
}

bool shapes_fragments(const std::string& key) { return fragment_keys().count(key) || key.rfind("scene.", 0) == 0; }

// The recorded configuration (TOML text) as a layer over the defaults. load_file reads a file:
// the text goes through a temporary one, removed at once.
void load_recorded_configuration(parameters& p, const std::string& text, const std::string& record) {
    std::string name = (std::filesystem::temp_directory_path() / "bumpsim_replay_config.XXXXXX").string();
    const int fd = mkstemp(name.data());
    if (fd < 0) throw user_error("cannot create a temporary file for " + record + "'s configuration");
    close(fd);
    struct remover {
        std::string path;
        ~remover() { std::remove(path.c_str()); }
    } remove_it{name};
    {
        std::ofstream tmp(name, std::ios::binary);
        tmp << text;
        if (!tmp.flush()) throw user_error("cannot write a temporary file for " + record + "'s configuration");
    }
    try {
        p.load_file(name);
    } catch (const user_error& e) {
        throw user_error(record + ": its recorded configuration does not load in this bumpsim (record it "
                                  "again): " + e.what());
    }
}

// A replay keeps every key that shapes the fragments as recorded.
void check_fragment_keys(const parameters& recorded, const parameters& now, const std::string& record) {
    const std::string remedy = ": a replay cannot change the fragments (frame.*, raster.batch, "
                               "raster.span_length, raster.tile_size, raster.interpolation, raster.subpixel_bits, "
                               "raster.cull_backfaces, raster.vectors, raster.hierarchical_depth, light.viewer, scene.*, material.ks to or from 0); run `bumpsim run "
                               "--record-fragments` with it instead";
    for (const parameter* p : now.ordered()) {
        if (!shapes_fragments(p->key)) continue;
        const std::string was = toml_value_text(recorded.get(p->key).value), is = toml_value_text(p->value);
        if (was != is)
            throw user_error(p->key + " = " + is + " (" + p->source + "; " + record + " has " + was + ")" + remedy);
    }
    const double was_ks = recorded.get_real("material.ks"), ks = now.get_real("material.ks");
    if ((was_ks == 0.0) != (ks == 0.0))
        throw user_error("material.ks = " + toml_value_text(ks) + " (" + now.get("material.ks").source + "; " +
                         record + " has " + toml_value_text(was_ks) + ") switches the specular path " +
                         (ks == 0.0 ? "off" : "on") + remedy);
}

std::string title_of(const replay_options& o, const recorded_source& r, const pipeline_config& c) {
    std::ostringstream t;
    const fragment_record_header& h = r.header();
    t << "bumpsim replay: " << o.record << " (" << r.fragment_count() << " fragments), scene " << h.scene << ", "
      << h.width << " x " << h.height << "; " << describe_pipeline(c);
    return t.str();
}

int replay_frame(const replay_options& o) {
    // Everything is checked before the first SystemC object: the file, the configuration, the
    // scene it names.
    auto source = std::make_unique<recorded_source>(o.record);
    const fragment_record_header& h = source->header();
    parameters recorded;
    declare_pipeline_parameters(recorded);
    load_recorded_configuration(recorded, h.configuration, o.record);
    parameters params = recorded;
    apply(params, o.config);
    check_fragment_keys(recorded, params, o.record);
    const pipeline_config config = pipeline_config_from(params);
    if (config.cycle_timing)  // the reference rasterizes the scene itself (tlm/cycle_reference.h)
        throw user_error("sim.timing = \"cycle\" (" + params.get("sim.timing").source +
                         ") is not available for replay: the cycle-stepped reference takes its fragments "
                         "from the raster core; replay with sim.timing = \"lt\"");
    if (!is_builtin_scene(h.scene) && !std::filesystem::exists(h.scene))
        throw user_error(o.record + ": the scene it was recorded from, \"" + h.scene +
                         "\", is neither a built-in scene nor a file here (replay from the folder it was "
                         "recorded in)");
    const scene_data scene = resolve_scene(h.scene, params);
    if (scene_fingerprint(scene) != h.scene_hash || static_cast<uint32_t>(config.frame.raster.block_width) != h.block_width ||
        static_cast<uint32_t>(config.frame.raster.block_height) != h.block_height)
        throw user_error(o.record + ": the scene \"" + h.scene +
                         "\" built now is not the one recorded (its file, maps or geometry changed); record it again");
    source->check_scene(scene, o.record);
    const std::string title = title_of(o, *source, config);
    require_distinct_frame_outputs(o.out, {o.capture.outputs(), o.traces.outputs(), {{"the record", o.record, ""}}});
    fragment_capture capture(o.capture, scene, config, params, h.scene);
    frame_traces traces(o.traces, {h.scene, config.clock_mhz, params.effective_json()});
    make_output_dir(o.out);

    const auto p = simulate_frame([&] { return capture.make_pipeline(scene, config, std::move(source)); },
                                  [&](pipeline& built) { traces.attach(built); }, "replay");
    add_cost_stats(*p, config, unit_costs_from(params));
    finish_frame(o.out, *p, capture, traces, h.scene, params.effective_json(), title);
    return 0;
}

}  // namespace

void add_replay_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<replay_options>();
    CLI::App* cmd = app.add_subcommand(
        "replay", "Feed a recorded fragment stream (bumpsim run --record-fragments FILE) through the pipeline "
                  "with a changed configuration, without rasterizing: DIR/frame.png, DIR/report.json "
                  "(docs/replay.md).");
    cmd->add_option("FILE", o->record, "fragment record written by `bumpsim run --record-fragments`")->required();
    cmd->add_option("--out", o->out, "output directory (created when missing)")->required();
    add_config_options(*cmd, o->config);
    add_fragment_capture_options(*cmd, o->capture);
    add_trace_options(*cmd, o->traces);
    cmd->callback([&run, o] { run = [o] { return replay_frame(*o); }; });
}

}  // namespace bumpsim
