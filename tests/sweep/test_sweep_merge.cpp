// sweep-merge: shards joined equal the unsharded run (host figures aside); its mistakes.
#include "sweep_test_support.h"

#include "testbench/sweep/sweep_merge.h"
#include "testbench/sweep/sweep_results.h"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace bumpsim;
using namespace bumpsim::test;
namespace fs = std::filesystem;

namespace {

// Seven points, one of them failing, with a reference: every kind of row.
const char* const spec_text = R"(
[grid]
"fake.level" = [0, 3, 300, 9]
other = [1.5, 2.5]
[[point]]
"fake.level" = 7
[reference]
set = { "fake.level" = 0 }
)";

std::vector<std::string> shard_dirs(const scratch_dir& dir, std::size_t n) {
    std::vector<std::string> dirs;
    for (std::size_t i = 0; i < n; ++i) {
        dirs.push_back(dir / ("shard" + std::to_string(i)));
        sweep_with_fake(dir / "spec.toml", dirs.back(),
                        parse_shard(std::to_string(i) + "/" + std::to_string(n)));
    }
    return dirs;
}

}  // namespace

TEST_CASE("merged shards equal the unsharded run, host figures aside") {
    scratch_dir dir;
    write_text(dir / "spec.toml", spec_text);
    const sweep_summary whole = sweep_with_fake(dir / "spec.toml", dir / "whole");
    REQUIRE(whole.points == 9);
    CHECK(whole.errors == 2);
    const std::string expected = csv_without_host(dir / "whole/results.csv");
    for (std::size_t n : {2u, 3u, 4u}) {
        INFO("N = " << n);
        scratch_dir part;
        write_text(part / "spec.toml", spec_text);
        auto dirs = shard_dirs(part, n);
        std::size_t rows_in_shards = 0;
        for (const auto& d : dirs)
            rows_in_shards += read_results_jsonl(d + "/results.jsonl").size();
        CHECK(rows_in_shards == 9);    // every point in exactly one shard
        dirs.push_back(dirs.front());  // a shard given twice: the same results, fine
        const merge_summary merged = merge_sweeps(dirs, part / "merged");
        CHECK(merged.points == 9);
        CHECK(merged.errors == 2);
        CHECK(csv_without_host(part / "merged/results.csv") == expected);
        CHECK(read_file(part / "merged/results.csv") != read_file(dir / "whole/results.csv"));
        const auto a = read_results_jsonl(dir / "whole/results.jsonl");
        const auto b = read_results_jsonl(part / "merged/results.jsonl");
        REQUIRE(a.size() == b.size());
        for (std::size_t i = 0; i < a.size(); ++i) CHECK(same_result(a[i], b[i]));
        // The points' directories come along, references included.
        for (const auto& entry : fs::directory_iterator(dir / "whole/points"))
            CHECK(fs::exists(
                part / ("merged/points/" + entry.path().filename().string() + "/stdout.txt")));
        const auto manifest = read_json_file(part / "merged/manifest.json");
        CHECK(manifest["shard"].is_null());
        CHECK(manifest["points"][8]["in_shard"] == true);
        CHECK(manifest["points"][8]["config_hash"] ==
              read_json_file(dir / "whole/manifest.json")["points"][8]["config_hash"]);
    }
}

TEST_CASE("sweep-merge refuses missing points, differing duplicates and foreign shards") {
    scratch_dir dir;
    write_text(dir / "spec.toml", spec_text);
    const auto dirs = shard_dirs(dir, 3);

    CHECK_THAT(error_of([&] {
                   merge_sweeps({dirs[0], dirs[2]}, dir / "m1");
               }),
               Catch::Contains("3 of 9 points are in none of the shards: 1, 4, 7"));

    // The same point with another result in a second copy of shard 0.
    fs::copy(dirs[0], dir / "copy", fs::copy_options::recursive);
    auto rows = read_results_jsonl(dir / "copy/results.jsonl");
    rows[1].figures["frame.cycles"] = 1;
    write_text(dir / "copy/results.jsonl", results_jsonl(rows));
    CHECK_THAT(
        error_of([&] {
            merge_sweeps({dirs[0], dirs[1], dirs[2], dir / "copy"}, dir / "m2");
        }),
        Catch::Contains("point 3 (" + rows[1].id + ") differs from the same point in " + dirs[0]));
    // Host figures may differ.
    rows = read_results_jsonl(dirs[0] + "/results.jsonl");
    rows[1].host["host.seconds"] = 12345.0;
    write_text(dir / "copy/results.jsonl", results_jsonl(rows));
    CHECK(merge_sweeps({dirs[0], dirs[1], dirs[2], dir / "copy"}, dir / "m3").points == 9);

    write_text(dir / "other.toml", "[grid]\n\"fake.level\" = [1, 2]\n");
    sweep_with_fake(dir / "other.toml", dir / "other");
    CHECK_THAT(error_of([&] {
                   merge_sweeps({dirs[0], dir / "other"}, dir / "m4");
               }),
               Catch::Contains("a shard of another sweep"));
    CHECK_THAT(error_of([&] { merge_sweeps({dir / "nothing"}, dir / "m5"); }),
               Catch::Contains("nothing/manifest.json: cannot open"));
    CHECK_FALSE(fs::exists(dir / "m1/results.csv"));  // no output from a refused merge
}
