// `bumpsim bench skips`: what the work a scene does not need costs, on demand (host times are
// not deterministic). Each case is two `bumpsim run` processes on the same machine in one run
// (one host thread each, the least CPU time of --repeats), the frame with the work and the frame
// without:
//   - objects without bump maps (`scene.bump_map = false`: no fetch, no rotation) against the
//     same scene with its maps (target >= 2x);
//   - a plane covering 10 % of the screen against one covering all of it (target >= 5x: empty
//     screen blocks cost nothing);
//   - `material.ks = 0` (no H interpolated, rotated or shaded) against the scene's ks (>= 1.6x);
//   - a wall with a plane hidden behind it against the wall alone: what occluded fragments cost
//     (their depth test only);
//   - the same wall and hidden plane without and with the hierarchical depth test
//     (raster.hierarchical_depth, docs/pipeline.md): the hidden plane's blocks skipped.
// Two times per run, each the least of the repeats: the CPU time of the whole process (user +
// system: start-up, scene, maps, tables, simulation, image), which a loaded machine disturbs
// less, and the elaboration + simulation from report.json's `host` (wall time, without the
// process's fixed start-up, scene and image costs).
#include "testbench/bench_skips.h"
#include "model/numeric/polar.h"
#include "testbench/bench_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

namespace {

namespace fs = std::filesystem;

struct skips_options {
    int size = 512;   // frame edge, pixels
    int repeats = 3;  // runs per side, the fastest counts
};

// A plane facing the camera, `edge` world units square at z = `z`, seen from z = 3 with a 50
// degree field of view: at z = 0 the screen is 2 x 3 tan(25 deg) = 2.80 units across.
std::string facing_plane(const std::string& name, double edge, double z) {
    return "[[object]]\ntype = \"plane\"\nname = \"" + name + "\"\nmaterial = \"grid\"\nsize = [" +
           std::to_string(edge) + ", " + std::to_string(edge) + "]\nsegments = [4, 4]\nuv_repeat = 3.0\n" +
           "translate = [0.0, 0.0, " + std::to_string(z) + "]\n";
}

std::string scene_with(const std::vector<std::string>& objects) {
    std::string s = "name = \"skips\"\n[camera]\nposition = [0.0, 0.0, 3.0]\ntarget = [0.0, 0.0, 0.0]\n"
                    "up = [0.0, 1.0, 0.0]\nfov_y = 50.0\nwidth = 512\nheight = 512\n"
                    "[[light]]\ntype = \"directional\"\ndirection = [0.25, 0.55, 0.8]\n"
                    "[[material]]\nname = \"grid\"\nka = 0.1\nkd = 0.6\nks = 0.3\nshininess = 16.0\n"
                    "bump_map = { procedural = \"grid\", size = 256, cells = 8 }\n";
    for (const std::string& o : objects) s += o;
    return s;
}

fs::path write_scene(const fs::path& dir, const std::string& name, const std::string& text) {
    const fs::path p = dir / (name + ".toml");
    std::ofstream(p) << text;
    return p;
}

struct frame_side {
    std::string scene;
    std::vector<std::string> sets;  // key=value
};

struct side_figure {
    double cpu = 1e300;  // the least CPU time of a run (user + system, the whole process)
    double simulation = 1e300;  // the least elaboration + simulation (wall) of a run, from report.json
    uint64_t fragments = 0;  // shaded
    uint64_t generated = 0;  // depth-tested
};

side_figure time_side(const skips_options& o, const frame_side& side, const fs::path& dir, const std::string& name) {
    std::vector<std::string> args = {"run", "--scene", side.scene, "--set", "host.threads=1",
                                     "--set", "frame.width=" + std::to_string(o.size),
                                     "--set", "frame.height=" + std::to_string(o.size)};
    for (const std::string& s : side.sets) {
        args.push_back("--set");
        args.push_back(s);
    }
    const fs::path out = dir / name;
    args.push_back("--out");
    args.push_back(out.string());
    side_figure f;
    for (int i = 0; i < o.repeats; ++i) {
        const child_run c = run_child(args, dir, name);
        const nlohmann::json r = read_json(out / "report.json");
        f.cpu = std::min(f.cpu, c.cpu_seconds);
        f.simulation =
            std::min(f.simulation, r["host"]["seconds"].get<double>() + r["host"]["elaboration_seconds"].get<double>());
        f.fragments = r["fragments"]["shaded"].get<uint64_t>();
        f.generated = r["fragments"]["generated"].get<uint64_t>();
        fs::remove_all(out);
    }
    return f;
}

struct skip_case {
    std::string name;
    frame_side with, without;  // the work done, and skipped
    double target;             // the ratio asked for; 0: none
};

int run_skips_bench(const skips_options& o) {
    scratch_dir dir;
    const double across = 2.0 * 3.0 * std::tan(25.0 * pi / 180.0);  // screen width at z = 0
    const fs::path full = write_scene(dir.path, "full", scene_with({facing_plane("wall", 1.1 * across, 0.0)}));
    const fs::path tenth =
        write_scene(dir.path, "tenth", scene_with({facing_plane("wall", across * std::sqrt(0.1), 0.0)}));
    const fs::path hidden = write_scene(
        dir.path, "hidden", scene_with({facing_plane("wall", 1.1 * across, 0.0), facing_plane("behind", 3.0 * across, -1.0)}));
    const std::vector<skip_case> cases = {
        {"objects without bump maps (fig11a)", {"fig11a", {}}, {"fig11a", {"scene.bump_map=false"}}, 2.0},
        {"10 % of the screen covered", {full.string(), {}}, {tenth.string(), {}}, 5.0},
        {"ks = 0 (fig11a)", {"fig11a", {}}, {"fig11a", {"material.ks=0"}}, 1.6},
        {"a plane hidden behind a wall", {hidden.string(), {}}, {full.string(), {}}, 0.0},
        {"hidden plane, hierarchical depth test", {hidden.string(), {}},
         {hidden.string(), {"raster.hierarchical_depth=true"}}, 0.0},
    };
    std::printf("bumpsim bench skips: %d x %d, host.threads = 1, least of %d runs; cpu = CPU time of the whole "
                "`bumpsim run` process, sim = its elaboration + simulation (wall)\n\n",
                o.size, o.size, o.repeats);
    std::printf("  %-36s %10s %10s %7s %7s %10s %10s %7s %7s %9s %9s %7s\n", "case", "tests", "shaded", "cpu", "sim",
                "tests", "shaded", "cpu", "sim", "ratio cpu", "ratio sim", "target");
    std::printf("  %-36s %s %s\n", "", "----------- with the work -----------", "--------- without the work ----------");
    for (size_t i = 0; i < cases.size(); ++i) {
        const skip_case& c = cases[i];
        const side_figure w = time_side(o, c.with, dir.path, "with" + std::to_string(i));
        const side_figure wo = time_side(o, c.without, dir.path, "without" + std::to_string(i));
        const std::string target = c.target > 0 ? ">= " + std::to_string(c.target).substr(0, 3) : "-";
        std::printf("  %-36s %10llu %10llu %7.3f %7.3f %10llu %10llu %7.3f %7.3f %9.2f %9.2f %7s\n", c.name.c_str(),
                    static_cast<unsigned long long>(w.generated), static_cast<unsigned long long>(w.fragments), w.cpu,
                    w.simulation, static_cast<unsigned long long>(wo.generated),
                    static_cast<unsigned long long>(wo.fragments), wo.cpu, wo.simulation,
                    w.cpu / wo.cpu, w.simulation / wo.simulation, target.c_str());
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

void add_bench_skips_command(CLI::App& bench, command_runner& run) {
    auto o = std::make_shared<skips_options>();
    CLI::App* cmd = bench.add_subcommand(
        "skips", "What skipped work saves: objects without bump maps, 10 % screen coverage, ks = 0, a hidden plane (and the "
                 "hierarchical depth test); "
                 "each the ratio of two runs' host times");
    cmd->add_option("--size", o->size, "frame: SIZE x SIZE pixels")->check(CLI::Range(16, 4096))->capture_default_str();
    cmd->add_option("--repeats", o->repeats, "runs per side (the fastest counts)")->check(CLI::Range(1, 100))->capture_default_str();
    cmd->callback([&run, o] { run = [o] { return run_skips_bench(*o); }; });
}

}  // namespace bumpsim
