// `bumpsim bench`: how fast the model is, measured on demand (never in a test: timings are not
// deterministic). `bumpsim bench speed` (the default) prints, in one run:
//   - the bare loop of the numeric core (model/render/reference_loop.h) per preset, float and
//     bit-accurate, in this process, on the bench frame: the frame's setup, the first frame
//     and the steady state (the fastest of --loops further frames) timed apart;
//   - the SystemC pipeline on the same frame with 1 host thread and with one per core, and its
//     ratio to the bare loop (each a `bumpsim run` process of its own: SystemC elaborates once
//     per process);
//   - the pipeline's fragment rate at 256^2, 1024^2 and 4096^2 and its peak memory at each;
//   - sweep points per second (100 points of 256 x 256, `bumpsim sweep`);
//   - the start-up time of one process (`bumpsim --help`).
// `bumpsim bench timing` is in testbench/bench_timing.cpp, `bumpsim bench accuracy` in
// testbench/bench_accuracy.cpp.
// Rates compare within one run (the machine may be shared); `--json FILE` writes them all.
#include "testbench/commands.h"
#include "testbench/bench_skips.h"
#include "testbench/bench_support.h"
#include "model/errors.h"
#include "model/render/reference_loop.h"
#include "testbench/config/atomic_file.h"
#include "testbench/config/presets.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/scene/scene_catalog.h"
#include "testbench/sweep/sweep_process.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

namespace bumpsim {

namespace {

namespace fs = std::filesystem;
using steady = std::chrono::steady_clock;

struct speed_options {
    std::string scene = "plane";
    int size = 512;          // the bench frame: size x size
    int loops = 3;           // bare-loop repetitions, the fastest counts
    std::string sizes = "256,1024,4096";
    int sweep_points = 100;  // 0: no sweep figure
    std::string json;
    std::string presets;      // bare-loop presets, comma-separated (empty: every preset)
    bool bare_only = false;   // the bare loop alone (profiling the numeric core)
};

parameters bench_parameters(const std::string& preset, bool float_mode, int size) {
    config_cli cli;
    cli.sets = {std::string("numeric.float_mode=") + (float_mode ? "true" : "false"),
                "frame.width=" + std::to_string(size), "frame.height=" + std::to_string(size)};
    return effective_parameters(cli, preset);
}

// The bare loop's figures: the frame's setup (model/render/reference_loop.h: triangle setup,
// maps encoded, the units' algorithms), the first frame (which also generates every ROM it
// reads), and the steady state: the fastest of `loops` further frames, the per-fragment work.
struct loop_figure {
    std::string preset;
    bool float_mode;
    uint64_t fragments;
    double setup_seconds, first_frame_seconds, seconds;
};

loop_figure time_bare_loop(const speed_options& o, const std::string& preset, bool float_mode) {
    const parameters params = bench_parameters(preset, float_mode, o.size);
    const pipeline_config config = pipeline_config_from(params);
    const scene_data scene = resolve_scene(o.scene, params);
    loop_figure f{preset, float_mode, 0, 0.0, 0.0, 1e300};
    auto t0 = steady::now();
    reference_renderer renderer(scene, config.frame);
    f.setup_seconds = seconds_since(t0);
    t0 = steady::now();
    const reference_result first = renderer.render();
    f.first_frame_seconds = seconds_since(t0);
    f.fragments = first.raster.fragments_shaded;
    for (int i = 0; i < o.loops; ++i) {
        t0 = steady::now();
        const reference_result r = renderer.render();
        f.seconds = std::min(f.seconds, seconds_since(t0));
        if (r.rgba != first.rgba || !(r.rotation_ops == first.rotation_ops) ||
            !(r.illumination_ops == first.illumination_ops))
            throw model_bug("bench: the bare loop's frames differ from one render to the next");
    }
    return f;
}

struct pipeline_figure {
    int size, threads;
    uint64_t fragments;
    double seconds;      // elaboration + simulation, from the child's report.json
    double sim_seconds;  // the simulation alone (host.seconds)
    double wall_seconds, peak_mib;  // the whole process: start-up, scene, elaboration, simulation, outputs
    int resolved_threads;
    double cpu_seconds;      // the whole process's CPU time (all threads)
    nlohmann::json waits;    // the report's host.waits: where the threads were blocked
};

pipeline_figure time_pipeline(const speed_options& o, int size, int threads, const fs::path& dir) {
    const std::string name = "run_" + std::to_string(size) + "_t" + std::to_string(threads);
    const fs::path out = dir / name;
    const child_run c = run_child({"run", "--scene", o.scene, "--set", "frame.width=" + std::to_string(size),
                                   "--set", "frame.height=" + std::to_string(size), "--set",
                                   "host.threads=" + std::to_string(threads), "--out", out.string()},
                                  dir, name);
    const nlohmann::json report = read_json(out / "report.json");
    pipeline_figure f{size, threads, report["fragments"]["shaded"].get<uint64_t>(),
                      report["host"]["seconds"].get<double>() +
                          report["host"]["elaboration_seconds"].get<double>(),
                      report["host"]["seconds"].get<double>(), c.wall_seconds, c.peak_mib, report["host"]["threads"].get<int>(),
                      c.cpu_seconds, report["host"].value("waits", nlohmann::json::object())};
    fs::remove_all(out);
    return f;
}

double rate(uint64_t fragments, double seconds) { return seconds > 0 ? fragments / seconds : 0.0; }

int run_speed_bench(const speed_options& o) {
    std::vector<int> sizes;
    {
        std::stringstream ss(o.sizes);
        std::string item;
        while (std::getline(ss, item, ',')) {
            char* end = nullptr;
            const long v = std::strtol(item.c_str(), &end, 10);
            if (item.empty() || *end || v < 16 || v > 4096)
                throw user_error("bench: --sizes: '" + item + "' is not a frame size in 16..4096");
            sizes.push_back(static_cast<int>(v));
        }
    }
    // Checked before anything runs: the presets, the scene, and the JSON output's path.
    if (!o.presets.empty()) {
        std::stringstream ss(o.presets);
        std::string item;
        while (std::getline(ss, item, ',')) {
            bool known = false;
            for (const preset& p : presets()) known = known || p.name == item;
            if (!known) throw user_error("bench: --presets: '" + item + "' is not a built-in preset");
        }
    }
    (void)resolve_scene(o.scene, bench_parameters("paper", false, o.size));
    std::unique_ptr<atomic_output_file> json_out;  // created first: a bad path fails before the minutes of timing
    if (!o.json.empty()) json_out = std::make_unique<atomic_output_file>(o.json);
    scratch_dir dir;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    nlohmann::ordered_json j;
    j["scene"] = o.scene;
    j["frame"] = std::to_string(o.size) + "x" + std::to_string(o.size);
    j["cores"] = cores;

    std::printf("bumpsim bench speed: scene %s, %d x %d, %u cores\n\n", o.scene.c_str(), o.size, o.size, cores);
    std::printf("bare loop (this process, one thread; setup and first frame once, then the best of %d frames)\n",
                o.loops);
    std::printf("  %-15s %-6s %12s %9s %11s %10s %14s\n", "preset", "mode", "fragments", "setup s",
                "1st frame s", "frame s", "M fragments/s");
    double paper_bit_rate = 0;
    for (const preset& p : presets()) {
        if (!o.presets.empty() && ("," + o.presets + ",").find("," + p.name + ",") == std::string::npos) continue;
        for (bool float_mode : {true, false}) {
            const loop_figure f = time_bare_loop(o, p.name, float_mode);
            const double r = rate(f.fragments, f.seconds);
            if (p.name == "paper" && !float_mode) paper_bit_rate = r;
            std::printf("  %-15s %-6s %12llu %9.4f %11.4f %10.4f %14.3f\n", p.name.c_str(),
                        float_mode ? "float" : "bit", static_cast<unsigned long long>(f.fragments),
                        f.setup_seconds, f.first_frame_seconds, f.seconds, r * 1e-6);
            std::fflush(stdout);
            j["bare_loop"].push_back({{"preset", p.name}, {"mode", float_mode ? "float" : "bit"},
                                      {"fragments", f.fragments}, {"setup_seconds", f.setup_seconds},
                                      {"first_frame_seconds", f.first_frame_seconds}, {"seconds", f.seconds},
                                      {"fragments_per_second", r}});
        }
    }
    if (o.bare_only) {
        if (json_out) {
            json_out->stream() << j.dump(2) << "\n";
            json_out->commit();
        }
        return 0;
    }

    std::printf("\nSystemC pipeline, preset paper, bit-accurate (a `bumpsim run` process each; "
                "elaboration + simulation)\n");
    std::printf("  (M fragments/s of elaboration + simulation; sim: of the simulation alone; process: of the "
                "whole process's wall time, start-up, scene and frame.png included)\n");
    std::printf("  %-11s %8s %12s %10s %14s %10s %10s %10s %10s\n", "frame", "threads", "fragments", "seconds",
                "M fragments/s", "sim", "process", "vs bare", "peak MiB");
    auto print_pipeline = [&](const pipeline_figure& f) {
        const double r = rate(f.fragments, f.seconds);
        const double sim = rate(f.fragments, f.sim_seconds), process = rate(f.fragments, f.wall_seconds);
        const std::string frame = std::to_string(f.size) + "x" + std::to_string(f.size);
        std::printf("  %-11s %8d %12llu %10.3f %14.3f %10.3f %10.3f %10.3f %10.1f\n", frame.c_str(),
                    f.resolved_threads, static_cast<unsigned long long>(f.fragments), f.seconds, r * 1e-6,
                    sim * 1e-6, process * 1e-6, f.size == o.size && paper_bit_rate > 0 ? r / paper_bit_rate : 0.0,
                    f.peak_mib);
        std::fflush(stdout);
        j["pipeline"].push_back({{"frame", frame}, {"threads", f.resolved_threads}, {"fragments", f.fragments},
                                 {"seconds", f.seconds}, {"fragments_per_second", r},
                                 {"sim_seconds", f.sim_seconds}, {"sim_fragments_per_second", sim},
                                 {"wall_seconds", f.wall_seconds}, {"process_fragments_per_second", process},
                                 {"peak_mib", f.peak_mib}});
        return r;
    };
    const pipeline_figure single = time_pipeline(o, o.size, 1, dir.path), threaded = time_pipeline(o, o.size, 0, dir.path);
    const double one = print_pipeline(single);
    const double all = print_pipeline(threaded);
    std::printf("  ratios: 1 thread / bare loop %.3f; %u threads / 1 thread %.3f\n", one / paper_bit_rate,
                cores, all / one);
    // Where the threads waited (host.waits, model/render/block_shading.h) and how busy the cores
    // were: figures a loaded machine disturbs less than the seconds above.
    const nlohmann::json& w = threaded.waits;
    const auto figure = [&w](const char* key) { return w.value(key, 0.0); };
    std::printf("  %d threads: the SystemC thread shaded %.0f of %.0f ranges itself, waited %.0f times (%.3f s); the "
                "workers waited for a slot %.0f times (%.3f s); CPU / wall of the process %.2f (1 thread: %.2f)\n",
                threaded.resolved_threads, figure("sim_thread_ranges"), figure("sim_thread_ranges") + figure("worker_ranges"),
                figure("sim_thread"), figure("sim_thread_seconds"), figure("workers"), figure("workers_seconds"),
                threaded.cpu_seconds / threaded.wall_seconds, single.cpu_seconds / single.wall_seconds);
    j["threads_waits"] = w;
    j["cpu_over_wall"] = {{"one_thread", single.cpu_seconds / single.wall_seconds},
                          {"all_cores", threaded.cpu_seconds / threaded.wall_seconds}};
    j["ratios"] = {{"pipeline_1_thread_over_bare_loop", one / paper_bit_rate},
                   {"pipeline_all_cores_over_1_thread", all / one}};

    std::printf("\nfragment rate against frame size (all cores)\n");
    double lo = 1e300, hi = 0, sim_lo = 1e300, sim_hi = 0;
    for (int size : sizes) {
        const pipeline_figure f = time_pipeline(o, size, 0, dir.path);
        const double r = print_pipeline(f), sim = rate(f.fragments, f.sim_seconds);
        lo = std::min(lo, r);
        hi = std::max(hi, r);
        sim_lo = std::min(sim_lo, sim);
        sim_hi = std::max(sim_hi, sim);
    }
    std::printf("  fastest / slowest rate: %.3f (sim alone: %.3f)\n", lo > 0 ? hi / lo : 0.0,
                sim_lo > 0 ? sim_hi / sim_lo : 0.0);
    j["size_flatness"] = lo > 0 ? hi / lo : 0.0;
    j["size_flatness_sim"] = sim_lo > 0 ? sim_hi / sim_lo : 0.0;

    if (o.sweep_points > 0) {
        const fs::path spec = dir.path / "sweep.toml";
        std::ofstream(spec) << "scene = \"" << o.scene << "\"\n[set]\n\"frame.width\" = 256\n\"frame.height\" = 256\n"
                            << "[grid]\n\"vru.latency\" = { from = 1, to = " << o.sweep_points << ", step = 1 }\n";
        const child_run c = run_child({"sweep", spec.string(), "--out", (dir.path / "sweep").string()}, dir.path, "sweep");
        const double pps = o.sweep_points / c.wall_seconds;
        std::printf("\nsweep: %d points of 256 x 256 in %.2f s: %.2f points/s (workers: one per core)\n",
                    o.sweep_points, c.wall_seconds, pps);
        j["sweep"] = {{"points", o.sweep_points}, {"seconds", c.wall_seconds}, {"points_per_second", pps}};
    }

    std::vector<double> starts;
    for (int i = 0; i < 5; ++i) starts.push_back(run_child({"--help"}, dir.path, "help").wall_seconds);
    std::sort(starts.begin(), starts.end());
    std::printf("start-up: `bumpsim --help` %.3f s (median of 5; min %.3f)\n", starts[2], starts[0]);
    j["startup_seconds"] = {{"median", starts[2]}, {"min", starts[0]}};

    if (json_out) {
        json_out->stream() << j.dump(2) << "\n";
        json_out->commit();
    }
    return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, command_runner& run) {
    CLI::App* bench = app.add_subcommand(
        "bench", "Benchmarks, run on demand (timings vary with the machine's load): `bench speed` (the "
                 "default), `timing`, `skips`, `accuracy` and `sample`, each described below");
    bench->require_subcommand(0, 1);
    auto o = std::make_shared<speed_options>();
    CLI::App* speed = bench->add_subcommand(
        "speed", "Fragment rates: bare loop per preset (float, bit-accurate), the pipeline with 1 thread and all "
                 "cores, against frame size, peak memory, sweep points/s, start-up");
    for (CLI::App* cmd : {bench, speed}) {
        cmd->add_option("--scene", o->scene, "built-in scene or scene file")->capture_default_str();
        cmd->add_option("--size", o->size, "bench frame: SIZE x SIZE pixels")->check(CLI::Range(16, 4096))->capture_default_str();
        cmd->add_option("--loops", o->loops, "bare-loop frames after the first (the fastest counts)")->check(CLI::Range(1, 100))->capture_default_str();
        cmd->add_option("--sizes", o->sizes, "frame sizes of the rate-against-size rows, comma-separated")->capture_default_str();
        cmd->add_option("--sweep-points", o->sweep_points, "points of the sweep figure (0: none)")->check(CLI::Range(0, 10000))->capture_default_str();
        cmd->add_option("--presets", o->presets, "bare-loop presets, comma-separated (default: every preset)");
        cmd->add_flag("--bare-only", o->bare_only, "time the bare loop only");
        cmd->add_option("--json", o->json, "also write every figure as JSON to FILE")->type_name("FILE");
    }
    bench->callback([&run, o, bench] {
        if (bench->get_subcommands().empty()) run = [o] { return run_speed_bench(*o); };
    });
    speed->callback([&run, o] { run = [o] { return run_speed_bench(*o); }; });
    add_bench_timing_command(*bench, run);  // testbench/bench_timing.cpp
    add_bench_skips_command(*bench, run);   // testbench/bench_skips.cpp
    add_bench_accuracy_command(*bench, run);  // testbench/bench_accuracy.cpp
    add_bench_sample_command(*bench, run);  // testbench/bench_sample.cpp
}

}  // namespace bumpsim
