#include "testbench/sweep/sweep_run.h"

#include "testbench/scene/image_compare.h"
#include "testbench/scene/image_files.h"
#include "testbench/sweep/sweep_pool.h"
#include "testbench/sweep/sweep_process.h"
#include "model/errors.h"

#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>
#include <thread>

#ifndef BUMPSIM_VERSION
#define BUMPSIM_VERSION "unknown"
#endif
#ifndef BUMPSIM_GIT_REVISION
#define BUMPSIM_GIT_REVISION "unknown"
#endif

namespace bumpsim {
namespace {

namespace fs = std::filesystem;

nlohmann::ordered_json settings_json(const std::vector<setting>& settings) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& [key, value] : settings) {
        switch (value.index()) {
            case 0:
                j[key] = std::get<int64_t>(value);
                break;
            case 1:
                j[key] = std::get<double>(value);
                break;
            case 2:
                j[key] = std::get<bool>(value);
                break;
            default:
                j[key] = std::get<std::string>(value);
        }
    }
    return j;
}

// null for "", else the text.
nlohmann::ordered_json nullable(const std::string& text) {
    return text.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(text);
}

std::string run_dir(const std::string& out_dir, const std::string& id) {
    return out_dir + "/points/" + id;
}

std::vector<std::string> worker_argv(const std::string& worker, const run_settings& run,
                                     const std::string& dir) {
    std::vector<std::string> argv = {worker, "run"};
    if (!run.scene.empty()) argv.insert(argv.end(), {"--scene", run.scene});
    if (!run.base_path.empty()) argv.insert(argv.end(), {"--config", run.base_path});
    // The sweep keeps every core busy with points: one thread per point, unless the spec says.
    argv.insert(argv.end(), {"--set", "host.threads=1"});
    for (const auto& [key, value] : run.sets)
        argv.insert(argv.end(), {"--set", key + "=" + value_text(value)});
    argv.insert(argv.end(), {"--out", dir});
    return argv;
}

std::string why_failed(const std::map<std::string, job_result>& ran, const std::string& id) {
    const auto it = ran.find(id);
    return it != ran.end() && !it->second.error.empty() ? it->second.error
                                                        : "no complete report.json";
}

sweep_row point_row(const sweep_spec& spec, const sweep_point& p, const std::string& out_dir,
                    const std::map<std::string, job_result>& ran) {
    sweep_row row;
    row.index = p.index;
    row.id = p.id;
    row.swept = p.swept;
    const std::string dir = run_dir(out_dir, p.id);
    const auto report = read_report(dir);
    if (!report) {
        clear_figures(row, spec.has_reference);
        row.error = why_failed(ran, p.id);
        return row;
    }
    take_figures(row, *report);
    row.ok = true;
    if (!spec.has_reference) return row;
    row.figures["psnr_db"] = nullptr;
    row.figures["max_error"] = nullptr;
    const std::string ref_dir = run_dir(out_dir, p.reference_id);
    if (!read_report(ref_dir)) {
        row.ok = false;
        row.error =
            "reference run " + p.reference_id + " failed: " + why_failed(ran, p.reference_id);
        return row;
    }
    try {  // over R, G, B in 8-bit levels; PSNR null when identical (never infinite)
        const std::string frame = dir + "/frame.png", reference = ref_dir + "/frame.png";
        const image_comparison c =
            compare_rgb8(read_image8_file(frame), read_image8_file(reference), frame, reference);
        if (c.psnr_db) row.figures["psnr_db"] = *c.psnr_db;
        row.figures["max_error"] = static_cast<int64_t>(c.max_error);
    } catch (const user_error& error) {
        row.ok = false;
        row.error = error.what();
    }
    return row;
}

}  // namespace

nlohmann::ordered_json manifest_head(const sweep_spec& spec) {
    nlohmann::ordered_json head;
    head["tool"] = "bumpsim";
    head["version"] = BUMPSIM_VERSION;
    head["git_revision"] = BUMPSIM_GIT_REVISION;
    auto& s = head["spec"];
    s["path"] = spec.path;
    s["hash"] = spec.hash;
    s["scene"] = spec.scene;
    s["base"] = nullable(spec.base_path);
    s["base_hash"] = nullable(spec.base_hash);
    s["set"] = settings_json(spec.fixed);
    s["swept_keys"] = spec.swept_keys;
    s["reference"] = spec.has_reference
                         ? nlohmann::ordered_json{{"set", settings_json(spec.reference_set)}}
                         : nlohmann::ordered_json();
    s["plots"] = nlohmann::ordered_json::array();
    for (const plot_request& p : spec.plots)
        s["plots"].push_back({{"x", p.x},
                              {"y", p.y},
                              {"y2", p.y2},
                              {"group", p.group},
                              {"preset", p.preset},
                              {"title", p.title},
                              {"file", p.file}});
    s["text"] = spec.text;
    return head;
}

results_layout layout_of_manifest(const nlohmann::ordered_json& manifest) {
    results_layout layout;
    const auto& spec = manifest.at("spec");
    layout.swept_keys = spec.at("swept_keys").get<std::vector<std::string>>();
    layout.has_reference = !spec.at("reference").is_null();
    return layout;
}

std::vector<plot_request> plots_of_manifest(const nlohmann::ordered_json& manifest) {
    std::vector<plot_request> plots;
    for (const auto& p : manifest.at("spec").at("plots"))
        plots.push_back({p.at("x"), p.at("y"), p.at("y2"), p.at("group"), p.at("preset"),
                         p.at("title"), p.at("file")});
    return plots;
}

sweep_summary run_sweep(const sweep_options& options) {
    const sweep_spec spec = load_sweep_spec(options.spec_path, options.check_settings);
    const std::string worker = options.worker.empty() ? self_executable() : options.worker;
    if (::access(worker.c_str(), X_OK) != 0)
        throw user_error("--worker " + worker + ": not an executable file");
    std::error_code ec;
    fs::create_directories(options.out_dir + "/points", ec);
    if (ec)
        throw user_error(options.out_dir + ": cannot create the output directory: " + ec.message());

    // The runs this shard needs, each once: its points, and their references.
    sweep_summary summary;
    summary.plots = spec.plots;
    std::vector<worker_job> jobs;
    std::set<std::string> planned;
    auto plan = [&](const std::string& id, const run_settings& run) {
        if (!planned.insert(id).second) return;
        const std::string dir = run_dir(options.out_dir, id);
        if (read_report(dir)) {
            ++summary.reused;
            return;
        }
        jobs.push_back({id, worker_argv(worker, run, dir), dir});
    };
    for (const sweep_point& p : spec.points) {
        if (!options.part.holds(p.index)) continue;
        ++summary.points;
        if (spec.has_reference) plan(p.reference_id, p.reference);
        plan(p.id, p.run);
    }
    const unsigned cores = std::thread::hardware_concurrency();
    const unsigned parallel = options.jobs ? options.jobs : (cores ? cores : 1);
    const auto ran = run_jobs(jobs, parallel, options.progress, options.fork_workers, options.timeout_seconds);
    summary.spawned = jobs.size();

    std::vector<sweep_row> rows;
    nlohmann::ordered_json manifest = manifest_head(spec);
    manifest["shard"] = options.part.text();
    auto& points = manifest["points"] = nlohmann::ordered_json::array();
    for (const sweep_point& p : spec.points) {
        nlohmann::ordered_json entry = {{"index", p.index},
                                        {"id", p.id},
                                        {"parameters", settings_json(p.swept)},
                                        {"settings", p.run.canonical_text()},
                                        {"reference", nullable(p.reference_id)},
                                        {"in_shard", options.part.holds(p.index)},
                                        {"status", nullptr},
                                        {"config_hash", nullptr}};
        if (options.part.holds(p.index)) {
            rows.push_back(point_row(spec, p, options.out_dir, ran));
            summary.errors += rows.back().ok ? 0 : 1;
            entry["status"] = rows.back().ok ? "ok" : "error";
            if (const auto report = read_report(run_dir(options.out_dir, p.id)))
                if (const auto hash = config_hash(*report)) entry["config_hash"] = *hash;
        }
        points.push_back(entry);
    }
    const results_layout layout{spec.swept_keys, spec.has_reference};
    write_results(options.out_dir, layout, rows);
    write_json_file(options.out_dir + "/manifest.json", manifest);
    return summary;
}

}  // namespace bumpsim
