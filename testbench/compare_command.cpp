// `bumpsim compare`: one scene rendered by two configurations (presets or TOML files) in one
// simulation, and the two frames compared through OpenImageIO: DIR/a.png, DIR/b.png, DIR/diff.png
// (false colour), DIR/montage.png (a | b | diff), DIR/a_report.json, DIR/b_report.json and,
// written last, DIR/compare.json (docs/compare.md).
#include "testbench/cost_stats.h"
#include "testbench/error_decomposition.h"
#include "testbench/config/atomic_file.h"
#include "model/errors.h"
#include "testbench/commands.h"
#include "testbench/frame_progress.h"
#include "testbench/frame_run.h"
#include "testbench/scene/image_compare.h"
#include "testbench/scene/image_files.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/report.h"
#include "testbench/config/presets.h"
#include "testbench/scene/scene_catalog.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <variant>

namespace bumpsim {

namespace {

struct compare_options {
    std::string scene = "plane";
    std::string a = "paper", b = "reference";
    std::string out;
    std::vector<std::string> sets;  // applied to both sides, after the preset or file
    double diff_scale = 32.0;
    bool list_presets = false, list_scenes = false;
    bool decompose = false;  // --decompose: --a against the ideal, the error taken apart
    bool b_given = false;
};

// One side of the comparison, fully resolved and validated before any SystemC object exists.
struct side {
    std::string name;   // "a" or "b": the option, the module name, the file prefix
    std::string spec;   // what the user gave: a preset name or a file
    std::string option;  // the option that gave it, for messages ("--a")
    std::vector<std::string> extra;  // applied after the --sets (--decompose: the design in float mode)
    const preset* from_preset = nullptr;
    parameters params;
    pipeline_config config;
    scene_data scene;

    std::string label() const {
        return from_preset ? spec : std::filesystem::path(spec).stem().string();
    }
};

void resolve(side& s, const compare_options& o) {
    declare_pipeline_parameters(s.params);
    const std::string option = s.option.empty() ? "--" + s.name : s.option;
    if (!is_utf8(s.spec))  // its name goes into compare.json
        throw user_error(option + " " + s.spec + ": the path is not valid UTF-8; rename the file or give it by another path");
    s.from_preset = find_preset(s.spec);
    if (s.from_preset) {
        apply_preset(s.params, s.spec, option);
    } else {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(s.spec, ec))
            throw user_error(option + " " + s.spec + ": neither a preset (" + preset_names_text() +
                             ") nor a configuration file");
        s.params.load_file(s.spec);
    }
    for (const std::string& assignment : o.sets) s.params.set(assignment);
    for (const std::string& assignment : s.extra) s.params.set(assignment);
    s.config = pipeline_config_from(s.params);
    s.scene = resolve_scene(o.scene, s.params);
}

// The keys whose effective values differ, in presentation order.
struct difference {
    std::string key;
    parameter_value a, b;
};
std::vector<difference> differences(const parameters& a, const parameters& b) {
    std::vector<difference> d;
    for (const parameter* p : a.ordered()) {
        const parameter& q = b.get(p->key);
        if (p->value != q.value) d.push_back({p->key, p->value, q.value});
    }
    return d;
}

// The temporal-decoupling quantum is one global value in SystemC (tlm_global_quantum): two
// pipelines with different quanta run with the last one's. Results do not depend on it; only
// units.raster.quantum_syncs of side a does, which the warning says.
void warn_about_quantum(const side& a, const side& b) {
    const double qa = a.params.get_int("sim.quantum") / a.params.get_real("clock.mhz");
    const double qb = b.params.get_int("sim.quantum") / b.params.get_real("clock.mhz");
    if (qa != qb)
        std::cerr << "bumpsim: warning: a and b have different quanta (sim.quantum / clock.mhz); SystemC keeps "
                     "one, b's: a's units.raster.quantum_syncs differs from a separate run (no other figure does)\n";
}

nlohmann::ordered_json json_of(const parameter_value& v) {
    return std::visit([](const auto& x) { return nlohmann::ordered_json(x); }, v);
}

const char* const headline[] = {"frame.cycles",         "fragments.shaded", "throughput.fragments_per_cycle",
                                "ops.multiplies",       "ops.adds",         "ops.table_accesses",
                                "bandwidth.bytes_per_fragment"};

std::string text_of(const stat_value& v) {
    std::ostringstream s;
    if (v.integral)
        s << v.count;
    else
        s << std::setprecision(4) << v.real;
    return s.str();
}

nlohmann::ordered_json side_json(const side& s, const pipeline& p) {
    nlohmann::ordered_json j;
    j["label"] = s.label();
    if (s.from_preset) {
        j["preset"] = s.spec;
        j["description"] = s.from_preset->description;
    } else {
        j["file"] = s.spec;
    }
    j["image"] = s.name + ".png";
    j["report"] = s.name + "_report.json";
    for (const char* path : headline) j[path] = stat_json(p.stats().value(path));
    return j;
}

nlohmann::ordered_json compare_json(const compare_options& o, const side& a, const pipeline& pa, const side& b,
                                    const pipeline& pb, const std::vector<difference>& diffs,
                                    const image_comparison& c) {
    nlohmann::ordered_json j;
    j["scene"] = o.scene;
    j["width"] = c.width;
    j["height"] = c.height;
    j["a"] = side_json(a, pa);
    j["b"] = side_json(b, pb);
    j["sets"] = o.sets;
    nlohmann::ordered_json& d = j["configuration_differences"];
    d = nlohmann::ordered_json::object();
    for (const difference& k : diffs)
        d[k.key] = {{"a", json_of(k.a)}, {"b", json_of(k.b)}};
    put_error_figures(j, c, "max_error_at");
    j["pixels"] = static_cast<uint64_t>(c.width) * c.height;
    j["error_unit"] = "8-bit levels over R, G, B (OpenImageIO ImageBufAlgo::compare)";
    j["difference_image"] = {{"file", "diff.png"}, {"full_scale_levels", o.diff_scale}};
    j["montage"] = "montage.png";
    return j;
}

void print_table(std::ostream& out, const compare_options& o, const side& a, const pipeline& pa, const side& b,
                 const pipeline& pb, const std::vector<difference>& diffs, const image_comparison& c) {
    out << "bumpsim compare: scene " << o.scene << ", " << c.width << " x " << c.height << "\n";
    const auto what = [](const side& s) { return s.from_preset ? "preset " + s.spec : "file " + s.spec; };
    out << "  a = " << what(a) << "\n  b = " << what(b) << "\n";
    if (!o.sets.empty()) {
        out << "  both:";
        for (const std::string& s : o.sets) out << " --set " << s;
        out << "\n";
    }
    size_t width = 0;
    for (const char* path : headline) width = std::max(width, std::string(path).size());
    for (const difference& d : diffs) width = std::max(width, d.key.size());
    const auto row = [&](const std::string& k, const std::string& va, const std::string& vb) {
        out << "  " << std::left << std::setw(static_cast<int>(width)) << k << "  " << std::right << std::setw(18)
            << va << "  " << std::setw(18) << vb << "\n";
    };
    out << "\n";
    row("", "a (" + a.label() + ")", "b (" + b.label() + ")");
    out << "  configuration" << (diffs.empty() ? ": the same\n" : " (the keys that differ):\n");
    for (const difference& d : diffs) row(d.key, toml_value_text(d.a), toml_value_text(d.b));
    out << "  statistics:\n";
    for (const char* path : headline) row(path, text_of(pa.stats().value(path)), text_of(pb.stats().value(path)));
    out << "\n  image: " << summary(c);
    if (!c.identical())
        out << "; " << c.pixels_differing << " of " << static_cast<uint64_t>(c.width) * c.height
            << " pixels differ";
    out << "\n";
}

void list_presets(std::ostream& out) {
    for (const preset& p : presets()) {
        out << p.name << ": " << p.description << "\n   ";
        for (const std::string& o : p.overrides) out << " " << o;
        out << "\n";
    }
}

// --decompose (docs/compare.md, "The error taken apart"): the design of --a at its own settings,
// the same design in float mode, `reference` and `ideal`, in one simulation; each part of the
// error is one pair of them (testbench/error_decomposition.h).
int run_decompose(const compare_options& o) {
    if (o.b_given) throw user_error("compare --decompose: the design is --a; --b is not used (the other sides are "
                                    "the design in float mode, reference and ideal)");
    side sides[decompose_sides];
    for (int i = 0; i < decompose_sides; ++i) {
        sides[i].name = decompose_side_names[i];
        sides[i].option = i <= design_float ? "--a" : "--decompose";
        sides[i].spec = i <= design_float ? o.a : decompose_side_names[i];
        sides[i].extra = decompose_side_extra(static_cast<decompose_side>(i));
    }
    for (side& s : sides) resolve(s, o);
    const auto size_of = [](const side& s) {
        return std::to_string(s.scene.width) + " x " + std::to_string(s.scene.height);
    };
    for (const side& s : sides)
        if (s.scene.width != sides[design].scene.width || s.scene.height != sides[design].scene.height)
            throw user_error("compare --decompose: the design renders " + size_of(sides[design]) + " pixels and " +
                             s.name + " " + size_of(s) + ": give the frame size with --set frame.width=... "
                             "--set frame.height=..., which all sides take");
    make_output_dir(o.out);
    std::error_code ec;
    std::filesystem::remove(o.out + "/compare.json", ec);

    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
    using clock = std::chrono::steady_clock;
    std::vector<std::unique_ptr<pipeline>> pipelines;
    std::vector<double> elaboration;
    for (const side& s : sides) {
        const auto t0 = clock::now();
        pipelines.push_back(std::make_unique<pipeline>(s.name.c_str(), s.scene, s.config));
        elaboration.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    }
    const auto t0 = clock::now();
    {
        const frame_progress progress("compare", {pipelines[0].get(), pipelines[1].get(), pipelines[2].get(),
                                                  pipelines[3].get()});
        simulate();
    }
    const double simulation = std::chrono::duration<double>(clock::now() - t0).count();
    std::vector<image8> images;
    for (int i = 0; i < decompose_sides; ++i) {
        pipeline& p = *pipelines[i];
        if (!p.finished()) throw model_bug("a pipeline stopped before the end of its frame");
        add_host_stats(p, elaboration[i], simulation);
        add_cost_stats(p, sides[i].config, unit_costs_from(sides[i].params));
        write_run_outputs(o.out, p, o.scene, sides[i].params.effective_json(), sides[i].name + ".png",
                          sides[i].name + "_report.json");
        images.push_back(rgb_image(p));
    }

    nlohmann::ordered_json j;
    j["scene"] = o.scene;
    j["width"] = images[design].width;
    j["height"] = images[design].height;
    j["design"] = side_json(sides[design], *pipelines[design]);
    j["sets"] = o.sets;
    for (int i = 0; i < decompose_sides; ++i)
        j["sides"][sides[i].name] = {{"image", sides[i].name + ".png"}, {"report", sides[i].name + "_report.json"}};
    std::cout << "bumpsim compare --decompose: scene " << o.scene << ", " << images[design].width << " x "
              << images[design].height << ", design " << sides[design].label() << "\n\n";
    std::cout << "  part            pair                         PSNR dB     mean   p99.9    max  within 1\n";
    for (const error_part& part : error_parts) {
        const level_errors e = level_error_figures(images[part.a], images[part.b], decompose_side_names[part.a],
                                                   decompose_side_names[part.b]);
        nlohmann::ordered_json pj;
        pj["a"] = decompose_side_names[part.a];
        pj["b"] = decompose_side_names[part.b];
        pj["what"] = part.what;
        const nlohmann::ordered_json figures = level_errors_json(e);
        for (const auto& [key, value] : figures.items()) pj[key] = value;
        j["parts"][part.name] = pj;
        char line[200];
        const std::string pair = std::string(decompose_side_names[part.a]) + " vs " + decompose_side_names[part.b];
        char psnr[32] = "identical";
        if (e.psnr_db) std::snprintf(psnr, sizeof psnr, "%.2f", *e.psnr_db);
        std::snprintf(line, sizeof line, "  %-15s %-27s %9s %8.4f %7d %6d %8.4f%%\n", part.name, pair.c_str(),
                      psnr, e.mean, e.p99_9, e.max, 100.0 * e.within_1_level);
        std::cout << line;
    }
    j["error_unit"] = "8-bit levels: a pixel's error is the largest |a - b| over R, G, B; psnr_db over every channel";
    atomic_output_file json(o.out + "/compare.json");
    json.stream() << j.dump(2) << "\n";
    json.commit();
    std::cout << "\nwrote " << o.out << "/{design, design_float, reference, ideal}{.png, _report.json}, compare.json\n";
    return 0;
}

int run_compare(const compare_options& o) {
    if (o.list_presets || o.list_scenes) {
        if (o.list_presets) list_presets(std::cout);
        if (o.list_scenes)
            for (const std::string& s : scene_names()) std::cout << s << "\n";
        return 0;
    }
    if (o.out.empty()) throw user_error("compare: --out DIR is required");
    if (!(std::isfinite(o.diff_scale) && o.diff_scale > 0.0))  // CLI11's PositiveNumber lets nan through
        throw user_error("--diff-scale " + std::to_string(o.diff_scale) + ": must be a finite number of levels > 0");
    if (o.decompose) return run_decompose(o);
    // Everything the user can get wrong is checked before the first SystemC object.
    side a, b;
    a.name = "a";
    a.spec = o.a;
    b.name = "b";
    b.spec = o.b;
    resolve(a, o);
    resolve(b, o);
    if (a.scene.width != b.scene.width || a.scene.height != b.scene.height)
        throw user_error("compare: a renders " + std::to_string(a.scene.width) + " x " +
                         std::to_string(a.scene.height) + " pixels and b " + std::to_string(b.scene.width) + " x " +
                         std::to_string(b.scene.height) + ": the frames must have the same size");
    make_output_dir(o.out);
    // compare.json marks a complete comparison: an old one must not vouch for new files.
    std::error_code ec;
    std::filesystem::remove(o.out + "/compare.json", ec);
    warn_about_quantum(a, b);

    // Both pipelines in one simulation: SystemC elaborates once per process, and each pipeline
    // keeps its own time (tlm/pipeline.h).
    using clock = std::chrono::steady_clock;
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
    const auto t0 = clock::now();
    auto pa = std::make_unique<pipeline>("a", a.scene, a.config);
    const auto t1 = clock::now();
    auto pb = std::make_unique<pipeline>("b", b.scene, b.config);
    const auto t2 = clock::now();
    {
        const frame_progress progress("compare", {pa.get(), pb.get()});  // on a terminal only
        simulate();
    }
    const auto t3 = clock::now();
    if (!pa->finished() || !pb->finished())
        throw model_bug("a pipeline stopped before the end of its frame");
    const double simulation = std::chrono::duration<double>(t3 - t2).count();  // one sc_start for both
    add_host_stats(*pa, std::chrono::duration<double>(t1 - t0).count(), simulation);
    add_host_stats(*pb, std::chrono::duration<double>(t2 - t1).count(), simulation);
    add_cost_stats(*pa, a.config, unit_costs_from(a.params));
    add_cost_stats(*pb, b.config, unit_costs_from(b.params));

    write_run_outputs(o.out, *pa, o.scene, a.params.effective_json(), "a.png", "a_report.json");
    write_run_outputs(o.out, *pb, o.scene, b.params.effective_json(), "b.png", "b_report.json");
    const image8 ia = rgb_image(*pa), ib = rgb_image(*pb);
    const image_comparison c = compare_rgb8(ia, ib, "a", "b");
    const image8 diff = difference_image(ia, ib, o.diff_scale);
    write_image_file(o.out + "/diff.png", diff);
    write_image_file(o.out + "/montage.png", montage(ia, ib, diff));
    const std::vector<difference> diffs = differences(a.params, b.params);
    atomic_output_file json(o.out + "/compare.json");
    json.stream() << compare_json(o, a, *pa, b, *pb, diffs, c).dump(2) << "\n";
    json.commit();

    print_table(std::cout, o, a, *pa, b, *pb, diffs, c);
    std::cout << "\nwrote " << o.out << "/{a.png, b.png, diff.png, montage.png, a_report.json, b_report.json, "
              << "compare.json}\n";
    return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<compare_options>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Render one scene with two configurations (presets or TOML files) in one simulation and "
                   "compare the frames: DIR/a.png, b.png, diff.png, montage.png, a_report.json, "
                   "b_report.json, compare.json (docs/compare.md).");
    cmd->add_option("--scene", o->scene, "built-in scene name or scene file (docs/scenes.md)")
        ->capture_default_str();
    cmd->add_option("--a", o->a, "side a: a preset (--list-presets) or a TOML configuration file")
        ->capture_default_str();
    CLI::Option* b = cmd->add_option("--b", o->b, "side b: a preset (--list-presets) or a TOML configuration file")
                         ->capture_default_str();
    cmd->add_flag("--decompose", o->decompose,
                  "the design of --a against the ideal preset, the error taken apart: interpolation (reference vs "
                  "ideal), algorithm (float mode vs reference), quantisation (bit-accurate vs float mode)");
    cmd->add_option("--out", o->out, "output directory (created when missing); required");
    cmd->add_option("--set", o->sets, "override one parameter of both sides, after the preset or file (repeatable)")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
    cmd->add_option("--diff-scale", o->diff_scale, "difference image: levels shown as full scale (yellow)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_flag("--list-presets", o->list_presets, "print the presets with their overrides and exit");
    cmd->add_flag("--list-scenes", o->list_scenes, "print the built-in scene names, one per line, and exit");
    cmd->callback([&run, o, b] {
        o->b_given = b->count() > 0;
        run = [o] { return run_compare(*o); };
    });
}

}  // namespace bumpsim
