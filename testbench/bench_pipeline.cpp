// bumpsim_bench: the SystemC pipeline against the bare loop of the numeric core
// (model/render/reference_loop.h) on the same frame, in one process: both rates in fragments per
// second and their ratio. Run on demand (not a test: timings are not deterministic).
//
//   bumpsim_bench [--scene NAME|FILE.toml] [--config FILE] [--set key=value ...] [--loops N]
#include "model/render/reference_loop.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/scene/scene_catalog.h"
#include "model/errors.h"
#include "tlm/pipeline.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    using namespace bumpsim;
    CLI::App app{"bumpsim_bench: SystemC pipeline vs bare loop, fragments per second"};
    std::string scene_name = "plane";
    int loops = 3;
    config_cli cli;
    app.add_option("--scene", scene_name, "built-in scene name or scene file");
    app.add_option("--loops", loops, "bare-loop repetitions (the fastest counts)")->check(CLI::Range(1, 100));
    add_config_options(app, cli);
    CLI11_PARSE(app, argc, argv);
    try {
        parameters params;
        declare_pipeline_parameters(params);
        apply(params, cli);
        const pipeline_config config = pipeline_config_from(params);
        const scene_data scene = resolve_scene(scene_name, params);

        // The bare loop: rasterizer core, sampling, rotation, illumination, framebuffer.
        double loop_seconds = 1e300;
        reference_result ref;
        for (int i = 0; i < loops; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            ref = render_reference(scene, config.frame);
            loop_seconds = std::min(loop_seconds, seconds_since(t0));
        }

        // The SystemC pipeline: elaboration (tables, maps, binning) and simulation.
        setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
        const auto t0 = std::chrono::steady_clock::now();
        pipeline p("pipeline", scene, config);
        const double elaboration = seconds_since(t0);
        const auto t1 = std::chrono::steady_clock::now();
        simulate();
        const double sim_seconds = seconds_since(t1);
        const double systemc_seconds = elaboration + sim_seconds;

        const double fragments = static_cast<double>(ref.raster.fragments_shaded);
        const bool same = p.image() == ref.rgba;
        std::printf("scene %s, %d x %d, %.0f fragments shaded, %llu frame cycles\n", scene_name.c_str(),
                    scene.width, scene.height, fragments,
                    static_cast<unsigned long long>(p.frame_cycles()));
        std::printf("bare loop   %8.3f s  %12.0f fragments/s  (best of %d)\n", loop_seconds,
                    fragments / loop_seconds, loops);
        std::printf("SystemC     %8.3f s  %12.0f fragments/s  (elaboration %.3f s + simulation %.3f s)\n",
                    systemc_seconds, fragments / systemc_seconds, elaboration, sim_seconds);
        std::printf("ratio       %8.3f    (SystemC rate / bare-loop rate; goal >= 0.5)\n",
                    loop_seconds / systemc_seconds);
        std::printf("images      %s\n", same ? "identical" : "DIFFER (a bug)");
        return same ? 0 : 70;
    } catch (const user_error& e) {
        std::cerr << "bumpsim_bench: " << e.what() << "\n";
        return exit_user_error;
    }
}
