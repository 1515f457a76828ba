// `bumpsim run`: one frame through the SystemC pipeline -> DIR/frame.png, DIR/report.json and a
// summary table. `bumpsim config --dump`: every parameter of `run` with its effective value,
// unit and description.
#include "testbench/atomic_file.h"
#include "testbench/commands.h"
#include "testbench/image_files.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/report.h"
#include "testbench/scene.h"
#include "testbench/user_error.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>

#include <chrono>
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
    config_cli config;
};

parameters effective_parameters(const config_cli& cli) {
    parameters p;
    declare_pipeline_parameters(p);
    apply(p, cli);
    return p;
}

void make_output_dir(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw user_error("--out " + dir + ": cannot create the output directory" +
                         (ec ? ": " + ec.message() : std::string()));
}

image8 rgb_image(const pipeline& p) {
    image8 img(p.width(), p.height(), 3);
    const std::vector<uint8_t>& fb = p.image();
    for (size_t i = 0, n = static_cast<size_t>(p.width()) * p.height(); i < n; ++i)
        for (int c = 0; c < 3; ++c) img.values[i * 3 + c] = fb[i * 4 + c];
    return img;
}

std::string title_of(const run_options& o, const pipeline_config& c, const scene_data& s) {
    std::ostringstream t;
    t << "bumpsim run: scene " << o.scene << ", " << s.width << " x " << s.height << ", "
      << s.triangles.size() << " triangles; VRU " << c.frame.shading.rotation << ", IU "
      << c.frame.shading.illumination << ", " << c.frame.shading.numeric.describe() << "; "
      << sampling_mode_name(c.frame.texture.sampling) << " "
      << texel_format_name(c.frame.texture.normal_format) << " texels, "
      << (c.cache.enabled() ? std::to_string(c.cache.size_bytes) + "-byte cache" : std::string("no cache"))
      << "; " << c.clock_mhz << " MHz";
    return t.str();
}

int run_frame(const run_options& o) {
    using clock = std::chrono::steady_clock;
    // Everything the user can get wrong is checked before the first SystemC object.
    const parameters params = effective_parameters(o.config);
    const pipeline_config config = pipeline_config_from(params);
    const scene_data scene = make_builtin_scene(o.scene, scene_settings_from(params));
    make_output_dir(o.out);
    const std::string png = o.out + "/frame.png", json = o.out + "/report.json";

    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
    const auto t0 = clock::now();
    auto p = std::make_unique<pipeline>("pipeline", scene, config);
    const auto t1 = clock::now();
    simulate();
    const auto t2 = clock::now();
    if (!p->finished()) throw std::logic_error("the pipeline stopped before the end of the frame");

    const double elaboration = std::chrono::duration<double>(t1 - t0).count();
    const double seconds = std::chrono::duration<double>(t2 - t1).count();
    const uint64_t shaded = p->stats().value("fragments.shaded").count;
    stat_group& host = p->stats().group("host");
    host.add_real("seconds", [seconds] { return seconds; }, "s",
                  "host wall-clock time of the simulation (sc_start); not deterministic");
    host.add_real("elaboration_seconds", [elaboration] { return elaboration; }, "s",
                  "host time to build the pipeline (tables, maps, binning); not deterministic");
    host.add_real("fragments_per_second", [seconds, shaded] { return seconds > 0 ? shaded / seconds : 0.0; },
                  "fragments/s", "fragments.shaded / host.seconds; not deterministic");

    write_image_file(png, rgb_image(*p));
    atomic_output_file report(json);  // written last: its presence means a complete run
    report.stream() << report_json(p->stats(), o.scene, params.effective_json()).dump(2) << "\n";
    report.commit();

    print_summary(std::cout, p->stats(), title_of(o, config, scene));
    std::cout << "\nwrote " << png << " and " << json << "\n";
    return 0;
}

}  // namespace

void add_run_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<run_options>();
    CLI::App* cmd = app.add_subcommand(
        "run", "Render one frame through the SystemC/TLM-2.0 pipeline: DIR/frame.png, DIR/report.json "
               "and a summary (docs/pipeline.md).");
    cmd->add_option("--scene", o->scene, "built-in scene")
        ->check(CLI::IsMember(builtin_scene_names()))
        ->capture_default_str();
    cmd->add_option("--out", o->out, "output directory (created when missing)")->required();
    add_config_options(*cmd, o->config);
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
    cmd->callback([&run, cli] {
        run = [cli] {
            effective_parameters(*cli).print_dump(std::cout);
            return 0;
        };
    });
}

}  // namespace bumpsim
