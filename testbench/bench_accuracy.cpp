// `bumpsim bench accuracy`: run time against error, on demand. Every design preset x table width
// (numeric.index_bits) and float mode x scene: the error taken apart against `ideal`
// (testbench/error_decomposition.h: total, interpolation, algorithm, quantisation) and the
// design against `reference` (algorithm + quantisation: the shading error of the architecture),
// the host time of one frame (CPU time of the rendering thread, the least over --loops frames), the ROM bits, the operations per fragment and the hardware cost
// (model/cost). Frames are rendered by the bare loop (model/render/reference_loop.h), the
// SystemC pipeline's images bit for bit, one after the other on one thread. A CSV (--csv, atomic)
// and a table on stdout; README "Run time against error" has the command and the full run's time.
#include "model/cost/design_inventory.h"
#include "model/errors.h"
#include "model/render/reference_loop.h"
#include "testbench/bench_support.h"
#include "testbench/commands.h"
#include "testbench/config/atomic_file.h"
#include "testbench/config/presets.h"
#include "testbench/cost_stats.h"
#include "testbench/error_decomposition.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/scene/scene_catalog.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace bumpsim {

namespace {

using steady = std::chrono::steady_clock;

struct accuracy_options {
    std::string csv;
    int size = 256;  // frames of size x size pixels
    std::string widths = "6,7,8,9,10,11,12,13,14";
    std::string designs;  // empty: every preset but reference and ideal
    std::string scenes;   // empty: the built-in scenes and the dense meshes
    int loops = 3;        // frames per timing, the fastest counts
    bool quick = false;
};

const char* const dense_scenes[] = {"scenes/fig11a_dense.toml", "scenes/fig12a_dense.toml"};

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) items.push_back(item);
    return items;
}

std::vector<int> parse_widths(const std::string& text) {
    std::vector<int> widths;
    for (const std::string& item : split_list(text)) {
        char* end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (*end || v < 4 || v > 16)
            throw user_error("bench accuracy: --widths: '" + item + "' is not a table width in 4..16");
        widths.push_back(static_cast<int>(v));
    }
    return widths;
}

// A design is float only when its preset sets float mode (visa): it gets the float row alone.
bool float_only(const preset& p) {
    return std::find(p.overrides.begin(), p.overrides.end(), "numeric.float_mode=true") != p.overrides.end();
}

struct frame {
    reference_result result;
    image8 rgb;
    double seconds = 0;  // the least CPU time of this thread over the loops
};

struct configured {
    parameters params;
    pipeline_config config;
};

configured configure(const std::string& preset, const std::vector<std::string>& extra, int size) {
    config_cli cli;
    cli.sets = extra;
    cli.sets.push_back("frame.width=" + std::to_string(size));
    cli.sets.push_back("frame.height=" + std::to_string(size));
    configured c{effective_parameters(cli, preset), {}};
    c.config = pipeline_config_from(c.params);
    return c;
}

frame render(const scene_data& scene, const pipeline_config& config, int loops) {
    frame f;
    f.seconds = 1e300;
    for (int i = 0; i < loops; ++i) {
        const double t0 = thread_cpu_seconds();
        f.result = render_reference(scene, config.frame);
        f.seconds = std::min(f.seconds, thread_cpu_seconds() - t0);
    }
    f.rgb = image8(f.result.width, f.result.height, 3);
    for (size_t i = 0, n = static_cast<size_t>(f.result.width) * f.result.height; i < n; ++i)
        for (int c = 0; c < 3; ++c) f.rgb.values[i * 3 + c] = f.result.rgba[i * 4 + c];
    return f;
}

// The columns of one error pair, in CSV order.
const char* const figure_columns[] = {"psnr_db", "mean", "p99_9", "max", "within_1"};

std::string figures_csv(const level_errors& e) {
    char text[160];
    std::snprintf(text, sizeof text, "%s,%.9g,%d,%d,%.9g",
                  e.psnr_db ? std::to_string(*e.psnr_db).c_str() : "", e.mean, e.p99_9, e.max, e.within_1_level);
    return text;
}

// The pairs of one row: the four parts of error_parts, then the design against reference.
constexpr int row_pairs = 5;
const char* const shading_pair = "shading";  // design vs reference: algorithm + quantisation

struct cost_figures {
    double area = 0, rom_bits = 0;
};

cost_figures cost_of(const configured& c) {
    const design_inventory inv = inventory_of(design_choice_from(c.config));
    const unit_costs costs = unit_costs_from(c.params);
    cost_figures f;
    for (const unit_inventory* u : {&inv.vru, &inv.iu}) {
        f.area += area_of(*u, costs).total();
        for (const rom_instance& r : u->roms) f.rom_bits += r.bits();
    }
    return f;
}

std::string header() {
    std::string h = "design,width,scene,pixels,fragments,seconds_per_frame,rom_bits,area_mul32,"
                    "multiplies_per_fragment,adds_per_fragment,divides_per_fragment,square_roots_per_fragment,"
                    "table_reads_per_fragment";
    std::vector<std::string> pairs;
    for (const error_part& p : error_parts) pairs.push_back(p.name);
    pairs.push_back(shading_pair);
    for (const std::string& p : pairs)
        for (const char* c : figure_columns) h += "," + p + "_" + c;
    return h;
}

int run_accuracy_bench(const accuracy_options& in) {
    accuracy_options o = in;
    if (o.quick) {
        o.size = std::min(o.size, 128);
        o.widths = "8,10,12";
    }
    const std::vector<int> widths = parse_widths(o.widths);
    std::vector<const preset*> designs;
    for (const std::string& name : split_list(o.designs)) {
        const preset* p = find_preset(name);
        if (!p) throw user_error("bench accuracy: --designs: unknown preset '" + name + "' (one of: " +
                                 preset_names_text() + ")");
        designs.push_back(p);
    }
    if (designs.empty())
        for (const preset& p : presets())
            if (p.name != "reference" && p.name != "ideal") designs.push_back(&p);
    std::vector<std::string> scene_args = split_list(o.scenes);
    if (scene_args.empty()) {
        scene_args = scene_names();
        if (!o.quick) scene_args.insert(scene_args.end(), std::begin(dense_scenes), std::end(dense_scenes));
    }
    // Everything that can be wrong is checked before the minutes of rendering: the scenes (each
    // loaded once, at the frame size) and the CSV's path.
    const configured reference = configure("reference", {}, o.size), ideal = configure("ideal", {}, o.size);
    std::vector<scene_data> scenes;
    for (const std::string& s : scene_args) scenes.push_back(resolve_scene(s, reference.params));
    std::unique_ptr<atomic_output_file> csv;
    if (!o.csv.empty()) csv = std::make_unique<atomic_output_file>(o.csv);

    std::printf("bumpsim bench accuracy: %zu designs x (%zu widths + float) x %zu scenes, %d x %d, one thread\n",
                designs.size(), widths.size(), scenes.size(), o.size, o.size);
    std::printf("  errors in 8-bit levels (a pixel's error: the largest over R, G, B); total against ideal, "
                "shading against reference\n\n");
    std::printf("  %-14s %5s %-14s %9s %9s %8s %9s %8s %9s %8s\n", "design", "width", "scene", "s/frame", "area",
                "total dB", "total<=1", "shade dB", "shade<=1", "shade max");
    std::ostringstream rows;
    rows << header() << "\n";
    const auto started = steady::now();
    for (size_t si = 0; si < scenes.size(); ++si) {
        const scene_data& scene = scenes[si];
        const std::string& scene_name = scene_args[si];
        // Scenes are resolved against each side's parameters, as compare does (the frame size
        // and the scene keys are the same for every side here).
        const frame ideal_frame = render(scene, ideal.config, 1);
        const frame reference_frame = render(scene, reference.config, 1);
        for (const preset* d : designs) {
            const std::vector<std::string> float_extra = decompose_side_extra(design_float);
            const configured float_config = configure(d->name, float_extra, o.size);
            const frame float_frame = render(scene, float_config.config, o.loops);
            std::vector<std::optional<int>> row_widths = {std::nullopt};  // float first
            if (!float_only(*d))
                for (int w : widths) row_widths.push_back(w);
            for (const std::optional<int>& w : row_widths) {
                const configured c = w ? configure(d->name, {"numeric.index_bits=" + std::to_string(*w)}, o.size)
                                       : float_config;
                const frame design_frame = w ? render(scene, c.config, o.loops) : float_frame;
                const image8* side[decompose_sides] = {&design_frame.rgb, &float_frame.rgb, &reference_frame.rgb,
                                                       &ideal_frame.rgb};
                level_errors figures[row_pairs];
                for (int i = 0; i < 4; ++i)
                    figures[i] = level_error_figures(*side[error_parts[i].a], *side[error_parts[i].b],
                                                     decompose_side_names[error_parts[i].a],
                                                     decompose_side_names[error_parts[i].b]);
                figures[4] = level_error_figures(design_frame.rgb, reference_frame.rgb, "design", "reference");
                const cost_figures cost = cost_of(c);
                op_counts ops = design_frame.result.rotation_ops;
                ops += design_frame.result.illumination_ops;
                const double fragments = static_cast<double>(std::max<uint64_t>(1, design_frame.result.raster.fragments_shaded));
                char line[400];
                std::snprintf(line, sizeof line, "%s,%s,%s,%lld,%llu,%.6f,%.0f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f",
                              d->name.c_str(), w ? std::to_string(*w).c_str() : "float", scene_name.c_str(),
                              static_cast<long long>(scene.width) * scene.height,
                              static_cast<unsigned long long>(design_frame.result.raster.fragments_shaded),
                              design_frame.seconds, cost.rom_bits, cost.area, ops.multiplies / fragments,
                              ops.adds / fragments, ops.divides / fragments, ops.square_roots / fragments,
                              ops.table_accesses() / fragments);
                rows << line;
                for (const level_errors& e : figures) rows << "," << figures_csv(e);
                rows << "\n";
                const auto db = [](const level_errors& e) { return e.psnr_db ? *e.psnr_db : 999.0; };
                std::printf("  %-14s %5s %-14s %9.4f %9.3f %8.2f %8.3f%% %8.2f %8.3f%% %8d\n", d->name.c_str(),
                            w ? std::to_string(*w).c_str() : "float",
                            std::filesystem::path(scene_name).stem().string().c_str(), design_frame.seconds,
                            cost.area, db(figures[0]), 100.0 * figures[0].within_1_level, db(figures[4]),
                            100.0 * figures[4].within_1_level, figures[4].max);
                std::fflush(stdout);
            }
        }
    }
    const double total = std::chrono::duration<double>(steady::now() - started).count();
    std::printf("\n%.1f s in all (999 dB: identical)\n", total);
    if (csv) {
        csv->stream() << rows.str();
        csv->commit();
        std::printf("CSV: %s\n", o.csv.c_str());
    }
    return 0;
}

}  // namespace

void add_bench_accuracy_command(CLI::App& bench, command_runner& run) {
    auto o = std::make_shared<accuracy_options>();
    CLI::App* cmd = bench.add_subcommand(
        "accuracy", "Run time against error: every design preset x table width and float mode x scene, the error "
                    "taken apart against ideal, the design against reference, host time per frame, ROM bits, "
                    "operations per fragment, hardware cost");
    cmd->add_option("--csv", o->csv, "write every row to FILE (written whole at the end, atomically)")->type_name("FILE");
    cmd->add_option("--size", o->size, "frames of SIZE x SIZE pixels")->check(CLI::Range(16, 4096))->capture_default_str();
    cmd->add_option("--widths", o->widths, "table widths (numeric.index_bits), comma-separated; float mode is always a row")
        ->capture_default_str();
    cmd->add_option("--designs", o->designs, "presets, comma-separated (default: every preset but reference and ideal)");
    cmd->add_option("--scenes", o->scenes, "scenes, comma-separated (default: the built-in scenes, then "
                                           "scenes/fig11a_dense.toml and scenes/fig12a_dense.toml, from the repository root)");
    cmd->add_option("--loops", o->loops, "frames per timing (the least CPU time of the thread counts)")->check(CLI::Range(1, 100))->capture_default_str();
    cmd->add_flag("--quick", o->quick, "frames of at most 128 x 128, widths 8, 10, 12, the built-in scenes only");
    cmd->callback([&run, o] { run = [o] { return run_accuracy_bench(*o); }; });
}

}  // namespace bumpsim
