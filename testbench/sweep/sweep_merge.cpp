#include "testbench/sweep/sweep_merge.h"

#include "testbench/sweep/sweep_results.h"
#include "testbench/sweep/sweep_run.h"
#include "model/errors.h"

#include <filesystem>
#include <optional>

namespace bumpsim {
namespace {

namespace fs = std::filesystem;

struct shard_output {
    std::string dir;
    nlohmann::ordered_json manifest;
    std::vector<sweep_row> rows;
};

std::vector<std::string> point_ids(const nlohmann::ordered_json& manifest) {
    std::vector<std::string> ids;
    for (const auto& p : manifest.at("points")) ids.push_back(p.at("id"));
    return ids;
}

shard_output read_shard(const std::string& dir) {
    shard_output s{dir, read_json_file(dir + "/manifest.json"), {}};
    try {
        (void)layout_of_manifest(s.manifest);
        (void)point_ids(s.manifest);
    } catch (const nlohmann::json::exception&) {
        throw user_error(dir + "/manifest.json: not a sweep manifest");
    }
    s.rows = read_results_jsonl(dir + "/results.jsonl");
    return s;
}

// Copies DIR/points/<id> for every run the shard made (its points and their references).
void copy_runs(const shard_output& s, const std::string& out_dir) {
    std::error_code ec;
    if (fs::equivalent(s.dir, out_dir, ec)) return;
    for (const auto& p : s.manifest.at("points")) {
        if (!p.value("in_shard", false)) continue;
        std::vector<std::string> ids = {p.at("id")};
        if (p.at("reference").is_string()) ids.push_back(p.at("reference"));
        for (const std::string& id : ids) {
            const fs::path from = fs::path(s.dir) / "points" / id;
            const fs::path to = fs::path(out_dir) / "points" / id;
            if (!fs::is_directory(from) || fs::exists(to)) continue;
            fs::create_directories(to.parent_path(), ec);
            fs::copy(from, to, fs::copy_options::recursive, ec);
            if (ec)
                throw user_error(to.string() + ": cannot copy " + from.string() + ": " +
                                 ec.message());
        }
    }
}

}  // namespace

merge_summary merge_sweeps(const std::vector<std::string>& inputs, const std::string& out_dir) {
    if (inputs.empty()) throw user_error("sweep-merge: no shard directories given");
    std::vector<shard_output> shards;
    for (const std::string& dir : inputs) shards.push_back(read_shard(dir));
    const shard_output& first = shards.front();
    const std::vector<std::string> ids = point_ids(first.manifest);
    for (const shard_output& s : shards) {
        const auto& spec = s.manifest.at("spec");
        const auto& first_spec = first.manifest.at("spec");
        if (spec.at("hash") != first_spec.at("hash") || point_ids(s.manifest) != ids)
            throw user_error(s.dir + ": a shard of another sweep than " + first.dir +
                             " (spec hash " + spec.at("hash").get<std::string>() + " vs " +
                             first_spec.at("hash").get<std::string>() + ", or other points)");
    }

    std::vector<std::optional<sweep_row>> merged(ids.size());
    std::vector<const shard_output*> source(ids.size(), nullptr);
    for (const shard_output& s : shards) {
        for (const sweep_row& row : s.rows) {
            const std::string where = s.dir + "/results.jsonl: point " + std::to_string(row.index);
            if (row.index >= ids.size() || ids[row.index] != row.id)
                throw user_error(where + " (" + row.id + ") is not in the manifest's point list");
            if (!merged[row.index]) {
                merged[row.index] = row;
                source[row.index] = &s;
            } else if (!same_result(*merged[row.index], row)) {
                throw user_error(where + " (" + row.id + ") differs from the same point in " +
                                 source[row.index]->dir + " (host figures aside)");
            }
        }
    }
    std::string missing;
    std::size_t missing_count = 0;
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (!merged[i] && ++missing_count <= 10)
            missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    if (missing_count)
        throw user_error(
            "sweep-merge: " + std::to_string(missing_count) + " of " + std::to_string(ids.size()) +
            " points are in none of the shards: " + missing + (missing_count > 10 ? ", ..." : "") +
            " (shard i/N holds the points with index % N == i)");

    std::error_code ec;
    fs::create_directories(fs::path(out_dir) / "points", ec);
    if (ec) throw user_error(out_dir + ": cannot create the output directory: " + ec.message());
    for (const shard_output& s : shards) copy_runs(s, out_dir);

    merge_summary summary;
    summary.plots = plots_of_manifest(first.manifest);
    std::vector<sweep_row> rows;
    nlohmann::ordered_json manifest = first.manifest;
    manifest["shard"] = nullptr;
    manifest["merged_from"] = inputs;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        rows.push_back(*merged[i]);
        summary.errors += rows.back().ok ? 0 : 1;
        const auto& from = source[i]->manifest.at("points").at(i);
        auto& entry = manifest["points"][i];
        entry["in_shard"] = true;
        entry["status"] = rows.back().ok ? "ok" : "error";
        entry["config_hash"] = from.value("config_hash", nlohmann::ordered_json());
    }
    summary.points = rows.size();
    write_results(out_dir, layout_of_manifest(first.manifest), rows);
    write_json_file(out_dir + "/manifest.json", manifest);
    return summary;
}

}  // namespace bumpsim
