// `bumpsim bench sample`: sampled frames (sim.sample) against the whole frame, on demand (host
// times are not deterministic). For each of the seven built-in scenes:
//   - accuracy: the whole frame and one sampled frame per seed (1 .. --seeds) in one process
//     (this command again with --scene, a child per scene: SystemC elaborates once per
//     process; host.threads = 1, which changes no figure), each sampled estimate against the
//     whole frame's figure: the error in percent and whether the 95 % interval holds it;
//   - speed: `bumpsim run` of the whole frame and of the sampled frame of seed 1, each its
//     own process (default host.threads): the simulation's host time (host.seconds) and with
//     the elaboration (host.elaboration_seconds, which the sampled frame's depth pass adds to);
//     and the simulation's speed-up again with host.threads = 1 (no thread shades ahead: the
//     work's own ratio, beside what the threads make of it). Each time is the median of --runs
//     runs, the four kinds taken in turn, so that a load that comes and goes meets all alike.
// Prints a table per figure; `--json FILE` writes every seed's figures. With --scene, `--tiles`
// also writes every tile's figures: the whole frame's (from a run with every tile drawn, checked
// to be the whole frame) and each seed's drawn tiles', to take the error apart band by band.
#include "testbench/commands.h"
#include "model/errors.h"
#include "testbench/config/atomic_file.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/scene/scene_catalog.h"
#include "testbench/sweep/sweep_process.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

namespace {

namespace fs = std::filesystem;

struct sample_bench_options {
    int seeds = 100;
    double fraction = 0.1;
    int rows = 0;  // sim.sample_rows; 0 = the batch's height
    int warm_up = 0;  // sim.sample_warm_up
    int runs = 5;  // runs of each speed measurement (the median is taken)
    std::string scene;  // one scene's accuracy in this process (the children); "" = all, as children
    std::string json;
    bool tiles = false;  // also each tile's figures (the whole frame's and each seed's drawn tiles)
};

// The sampled quantities and the whole frame's statistic each estimates.
const std::pair<const char*, const char*> estimated[] = {
    {"frame_cycles", "frame.cycles"},          {"fragments_shaded", "fragments.shaded"},
    {"table_accesses", "ops.table_accesses"},  {"total_bytes", "bandwidth.total_bytes"},
    {"bvf_bytes_read", "memory.bvf.bytes_read"},
};

std::vector<std::string> base_sets(const sample_bench_options& o) {
    return {"sim.sample=" + std::to_string(o.fraction), "sim.sample_rows=" + std::to_string(o.rows),
            "sim.sample_warm_up=" + std::to_string(o.warm_up)};
}

// Each drawn tile's figures in a sampled run (`all`: every tile, the run drawing them all):
// the tile, its depth tests and, per quantity, its contribution; and each quantity's part booked whole.
nlohmann::json tile_figures(frame_sampler& s, bool all) {
    nlohmann::json t;
    for (int tile = 0; tile < s.sample().tile_count(); ++tile) {
        if (!all && !s.sample().chosen(tile)) continue;
        t["tile"].push_back(tile);
        t["depth_tests"].push_back(s.known_figures().depth_tests[static_cast<size_t>(tile)]);
        t["visible"].push_back(s.known_figures().visible[static_cast<size_t>(tile)]);
        t["depth_bytes"].push_back(s.known_figures().depth_bytes[static_cast<size_t>(tile)]);
        for (size_t q = 0; q < s.estimates().size(); ++q) t["q" + std::to_string(q)].push_back(s.tile_value(q, tile));
    }
    for (size_t q = 0; q < s.estimates().size(); ++q) t["whole"].push_back(s.booked_whole(q));
    std::vector<int> certain;
    for (const tile_stratum& h : s.sample().strata())
        if (static_cast<int>(h.chosen.size()) == h.size) certain.insert(certain.end(), h.chosen.begin(), h.chosen.end());
    t["certain"] = certain;
    return t;
}

// One scene: the whole frame and a sampled one per seed in one simulation; the figures as JSON.
nlohmann::json scene_accuracy(const sample_bench_options& o) {
    std::vector<std::unique_ptr<scene_data>> scenes;
    std::vector<std::unique_ptr<pipeline>> runs;
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
    const int runs_total = o.seeds + (o.tiles ? 2 : 1);
    for (int seed = 0; seed < runs_total; ++seed) {  // seed 0: the whole frame; o.seeds + 1: every tile drawn
        parameters params;
        declare_pipeline_parameters(params);
        params.set("host.threads=1");
        if (seed == o.seeds + 1) {
            params.set("sim.sample=0.999999");
            params.set("sim.sample_rows=" + std::to_string(o.rows));
        } else if (seed > 0) {
            for (const std::string& s : base_sets(o)) params.set(s);
            params.set("sim.sample_seed=" + std::to_string(seed));
        }
        scenes.push_back(std::make_unique<scene_data>(resolve_scene(o.scene, params)));
        runs.push_back(std::make_unique<pipeline>(("p" + std::to_string(seed)).c_str(), *scenes.back(),
                                                  pipeline_config_from(params)));
    }
    simulate();
    nlohmann::json j;
    for (const auto& [name, path] : estimated) j["truth"][name] = runs[0]->stats().value(path).as_double();
    for (int seed = 1; seed <= o.seeds; ++seed) {
        pipeline& p = *runs[static_cast<size_t>(seed)];
        if (!p.finished()) throw model_bug("bench sample: a pipeline did not finish its frame");
        nlohmann::json s;
        for (const auto& [name, path] : estimated) {
            const std::string g = std::string("sample.") + name + ".";
            s[name] = {p.stats().value(g + "estimate").as_double(), p.stats().value(g + "low").as_double(),
                       p.stats().value(g + "high").as_double()};
        }
        if (o.tiles) s["tiles"] = tile_figures(*p.sampler(), false);
        j["seeds"].push_back(s);
    }
    if (o.tiles) {
        pipeline& all = *runs.back();
        if (all.stats().value("frame.cycles").as_double() != j["truth"]["frame_cycles"].get<double>())
            throw model_bug("bench sample: the run with every tile drawn is not the whole frame");
        j["tiles"] = tile_figures(*all.sampler(), true);
    }
    return j;
}

nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw model_bug("bench sample: no " + path.string());
    return nlohmann::json::parse(in);
}

void run_child(const std::vector<std::string>& args, const fs::path& dir, const std::string& what) {
    std::vector<std::string> argv = {self_executable()};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string err = (dir / (what + ".stderr")).string();
    const int status = run_process(argv, (dir / (what + ".stdout")).string(), err);
    if (!exited_successfully(status))
        throw user_error("bench sample: " + what + " failed (" + describe_status(status) + "): " + file_tail(err));
}

// host.seconds and host.elaboration_seconds of a `bumpsim run` with `sets`.
std::pair<double, double> run_seconds(const std::string& scene, const std::vector<std::string>& sets,
                                      const fs::path& dir, const std::string& what) {
    std::vector<std::string> args = {"run", "--scene", scene, "--out", (dir / what).string()};
    for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
    run_child(args, dir, what);
    const nlohmann::json r = read_json(dir / what / "report.json");
    return {r["host"]["seconds"].get<double>(), r["host"]["elaboration_seconds"].get<double>()};
}

int run_sample_bench(const sample_bench_options& o) {
    if (!o.scene.empty()) {  // a child: one scene's accuracy, to --json
        atomic_output_file out(o.json);
        out.stream() << scene_accuracy(o).dump() << "\n";
        out.commit();
        return 0;
    }
    std::unique_ptr<atomic_output_file> json_out;  // first: a bad path fails before the minutes of runs
    if (!o.json.empty()) json_out = std::make_unique<atomic_output_file>(o.json);
    std::string pattern = (fs::temp_directory_path() / "bumpsim-bench-sample-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw user_error("bench sample: cannot create a folder in " + fs::temp_directory_path().string());
    const fs::path dir = pattern;
    struct remove_dir {
        fs::path p;
        ~remove_dir() {
            std::error_code ec;
            fs::remove_all(p, ec);
        }
    } cleanup{dir};

    const auto t0 = std::chrono::steady_clock::now();
    nlohmann::ordered_json all;
    std::printf("Sampled frames: %.0f %% of the tiles (bands of %d pixel rows; 0 = one row of batches; %d warm-up "
                "tiles), %d seeds per scene, against the whole frame; host seconds the median of %d runs\n\n",
                100 * o.fraction, o.rows, o.warm_up, o.seeds, o.runs);
    std::printf("| scene | whole frame s | sampled s | speed-up | with elaboration | frame.cycles | mean error %% "
                "| max error %% | interval holds it | mean half-width %% | bytes: max error %%, held | "
                "table accesses: max error %%, held | speed-up, 1 thread |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& scene : scene_names()) {
        if (scene.rfind("fig", 0) != 0) continue;  // the seven figures (plane and sphere are aliases)
        const fs::path child_json = dir / (scene + ".json");
        run_child({"bench", "sample", "--scene", scene, "--seeds", std::to_string(o.seeds), "--fraction",
                   std::to_string(o.fraction), "--rows", std::to_string(o.rows), "--warm-up", std::to_string(o.warm_up),
                   "--json", child_json.string()},
                  dir, scene);
        const nlohmann::json j = read_json(child_json);
        std::vector<std::string> sampled_sets = base_sets(o);
        sampled_sets.push_back("sim.sample_seed=1");
        std::vector<std::string> sampled_one_sets = sampled_sets;
        sampled_one_sets.push_back("host.threads=1");
        const std::vector<std::string> kinds[] = {{}, sampled_sets, {"host.threads=1"}, sampled_one_sets};
        std::vector<double> seconds[4], elaboration[4];
        for (int r = 0; r < o.runs; ++r)
            for (int k = 0; k < 4; ++k) {
                const auto t = run_seconds(scene, kinds[k], dir, scene + "_" + std::to_string(k));
                seconds[k].push_back(t.first);
                elaboration[k].push_back(t.second);
            }
        const auto median_of = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
        };
        const std::pair<double, double> whole{median_of(seconds[0]), median_of(elaboration[0])},
            sampled{median_of(seconds[1]), median_of(elaboration[1])};
        const double whole_one = median_of(seconds[2]), sampled_one = median_of(seconds[3]);
        const double one_thread = sampled_one > 0 ? whole_one / sampled_one : 0.0;

        struct figure {
            double mean_error = 0, max_error = 0, mean_half = 0;
            int held = 0;
        };
        const auto summarise = [&](const char* name) {
            figure f;
            const double truth = j["truth"][name].get<double>();
            for (const nlohmann::json& s : j["seeds"]) {
                const double e = s[name][0].get<double>(), lo = s[name][1].get<double>(), hi = s[name][2].get<double>();
                const double err = truth > 0 ? 100.0 * std::abs(e - truth) / truth : 0.0;
                f.mean_error += err / o.seeds;
                f.max_error = std::max(f.max_error, err);
                f.mean_half += (truth > 0 ? 100.0 * (hi - lo) / 2 / truth : 0.0) / o.seeds;
                f.held += lo <= truth && truth <= hi ? 1 : 0;
            }
            return f;
        };
        const figure cycles = summarise("frame_cycles"), bytes = summarise("total_bytes"),
                     tables = summarise("table_accesses");
        std::printf("| %s | %.3f | %.3f | %.1fx | %.1fx | %.0f | %.2f | %.2f | %d / %d | %.2f | %.2f, %d | %.2f, %d | %.1fx |\n",
                    scene.c_str(), whole.first, sampled.first, sampled.first > 0 ? whole.first / sampled.first : 0.0,
                    whole.first + whole.second > 0 && sampled.first + sampled.second > 0
                        ? (whole.first + whole.second) / (sampled.first + sampled.second) : 0.0,
                    j["truth"]["frame_cycles"].get<double>(), cycles.mean_error, cycles.max_error, cycles.held,
                    o.seeds, cycles.mean_half, bytes.max_error, bytes.held, tables.max_error, tables.held, one_thread);
        std::fflush(stdout);
        nlohmann::ordered_json& s = all["scenes"][scene];
        s["whole_seconds"] = whole.first;
        s["whole_elaboration_seconds"] = whole.second;
        s["sampled_seconds"] = sampled.first;
        s["sampled_elaboration_seconds"] = sampled.second;
        s["whole_seconds_one_thread"] = whole_one;
        s["sampled_seconds_one_thread"] = sampled_one;
        s["runs"] = {{"whole_seconds", seconds[0]}, {"sampled_seconds", seconds[1]},
                     {"whole_seconds_one_thread", seconds[2]}, {"sampled_seconds_one_thread", seconds[3]}};
        s["accuracy"] = j;
    }
    std::printf("\nbench sample: %.0f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (json_out) {
        json_out->stream() << all.dump(1) << "\n";
        json_out->commit();
    }
    return 0;
}

}  // namespace

void add_bench_sample_command(CLI::App& bench, command_runner& run) {
    auto o = std::make_shared<sample_bench_options>();
    CLI::App* cmd = bench.add_subcommand(
        "sample", "Sampled frames (sim.sample) against the whole frame on the seven built-in scenes: speed-up, "
                  "error of the estimates over many seeds and how often their 95 % interval holds the truth");
    cmd->add_option("--seeds", o->seeds, "sampled frames per scene (seeds 1 .. N)")->check(CLI::Range(1, 10000))->capture_default_str();
    cmd->add_option("--fraction", o->fraction, "sim.sample: the fraction of tiles")->check(CLI::Range(1e-6, 1.0))->capture_default_str();
    cmd->add_option("--rows", o->rows, "sim.sample_rows: pixel rows per tile (0: the batch's height)")->check(CLI::Range(0, 4096))->capture_default_str();
    cmd->add_option("--warm-up", o->warm_up, "sim.sample_warm_up: warm-up tiles before each drawn tile")->check(CLI::Range(0, 16))->capture_default_str();
    cmd->add_option("--runs", o->runs, "runs of each speed measurement, the median taken")->check(CLI::Range(1, 100))->capture_default_str();
    cmd->add_option("--scene", o->scene, "one scene's accuracy only, written to --json (what each child runs)");
    cmd->add_flag("--tiles", o->tiles, "with --scene: also each tile's figures, the whole frame's and each seed's drawn tiles");
    cmd->add_option("--json", o->json, "also write every figure as JSON to FILE")->type_name("FILE");
    cmd->callback([&run, o] {
        if (!o->scene.empty() && o->json.empty()) throw user_error("bench sample: --scene needs --json FILE");
        run = [o] { return run_sample_bench(*o); };
    });
}

}  // namespace bumpsim
