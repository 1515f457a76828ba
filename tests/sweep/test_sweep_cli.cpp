// `bumpsim sweep` and `bumpsim sweep-merge` end to end: exit statuses, messages, --plot.
#include "sweep_test_support.h"

#include "testbench/sweep/sweep_process.h"
#include "testbench/sweep/sweep_results.h"
#include "testbench/sweep/sweep_spec.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <thread>
#include <sstream>

using namespace bumpsim;
using namespace bumpsim::test;
namespace fs = std::filesystem;

namespace {

struct outcome {
    int exit_status;
    std::string out, err;
};

outcome bumpsim_cli(const scratch_dir& dir, std::vector<std::string> args) {
    args.insert(args.begin(), BUMPSIM_EXE);
    const int status = run_process(args, dir / "cli.out", dir / "cli.err");
    REQUIRE(WIFEXITED(status));
    return {WEXITSTATUS(status), read_file(dir / "cli.out"), read_file(dir / "cli.err")};
}

// A run's text without its host figures (host.seconds, ...: not deterministic) and with the
// sweep's output directory `out` written as DIR.
// AddressSanitizer's note on SystemC's coroutine stacks (tests/fuzz/README.md, "Sanitizer build"):
// printed by a forked worker built with ASan, not by a spawned one; not the model's output.
bool is_sanitizer_stack_note(const std::string& line) {
    return line.find("ASan is ignoring requested __asan_handle_no_return") != std::string::npos ||
           line == "False positive error reports may follow" ||
           line.rfind("For details see https://github.com/google/sanitizers/issues/189", 0) == 0;
}

std::string without_host(const std::string& text, const std::string& out) {
    std::istringstream in(text);
    std::string result;
    for (std::string line; std::getline(in, line);) {
        if (line.find("host.") != std::string::npos || is_sanitizer_stack_note(line)) continue;
        for (size_t at; (at = line.find(out)) != std::string::npos;) line.replace(at, out.size(), "DIR");
        result += line + "\n";
    }
    return result;
}

}  // namespace

TEST_CASE("bumpsim sweep: exit 2 with a message for a bad spec or option") {
    scratch_dir dir;
    write_text(dir / "bad.toml", "scene = \"plane\"\nfoo = 1\n");
    auto r = bumpsim_cli(dir, {"sweep", dir / "bad.toml", "--out", dir / "out"});
    CHECK(r.exit_status == 2);
    CHECK_THAT(r.err, Catch::Contains(dir / "bad.toml" + ":2:1: foo: unknown sweep key"));
    CHECK_FALSE(fs::exists(dir / "out/results.csv"));

    write_text(dir / "spec.toml", "[grid]\n\"fake.level\" = [1, 2]\n");
    r = bumpsim_cli(dir, {"sweep", dir / "spec.toml", "--out", dir / "out", "--shard", "2/2"});
    CHECK(r.exit_status == 2);
    CHECK_THAT(r.err, Catch::Contains("--shard 2/2: i must be less than N"));
    r = bumpsim_cli(dir, {"sweep", dir / "spec.toml", "--out", dir / "out", "--jobs", "0"});
    CHECK(r.exit_status == 2);
    r = bumpsim_cli(dir, {"sweep-merge", dir / "nowhere", "--out", dir / "merged"});
    CHECK(r.exit_status == 2);
    CHECK_THAT(r.err, Catch::Contains("nowhere/manifest.json: cannot open"));
}

TEST_CASE("bumpsim sweep: exit 0 when every point is ok and 1 with error rows and shards merge") {
    scratch_dir dir;
    write_text(dir / "spec.toml", "[grid]\n\"fake.level\" = [1, 2, 3]\n");
    auto r = bumpsim_cli(dir, {"sweep", dir / "spec.toml", "--out", dir / "out", "--worker",
                               FAKE_WORKER, "--jobs", "2"});
    CHECK(r.exit_status == 0);
    CHECK_THAT(r.out,
               Catch::Contains("sweep: 3 points: 3 runs started, 0 already done, 0 error rows"));
    CHECK(r.err.empty());  // no progress line when stderr is not a terminal

    for (const char* part : {"0/2", "1/2"}) {
        r = bumpsim_cli(dir,
                        {"sweep", dir / "spec.toml", "--out", dir / ("s" + std::string(1, part[0])),
                         "--worker", FAKE_WORKER, "--shard", part});
        CHECK(r.exit_status == 0);
    }
    r = bumpsim_cli(dir, {"sweep-merge", dir / "s0", dir / "s1", "--out", dir / "merged"});
    CHECK(r.exit_status == 0);
    CHECK_THAT(r.out, Catch::Contains("sweep-merge: 3 points from 2 shards, 0 error rows"));
    CHECK(csv_without_host(dir / "merged/results.csv") ==
          csv_without_host(dir / "out/results.csv"));

    write_text(dir / "failing.toml", "[grid]\n\"fake.level\" = [1, 999]\n");
    r = bumpsim_cli(dir,
                    {"sweep", dir / "failing.toml", "--out", dir / "f", "--worker", FAKE_WORKER});
    CHECK(r.exit_status == 1);
    CHECK_THAT(r.out, Catch::Contains("1 error row"));
}

TEST_CASE("bumpsim sweep --plot draws the spec's plots") {
    if (!fs::exists("/usr/bin/python3")) FAIL("/usr/bin/python3 is missing (setup.sh installs it)");
    scratch_dir dir;
    write_text(dir / "spec.toml", R"(
[grid]
"fake.level" = [10, 20, 40]
group = ["a", "b"]
[reference]
set = { "fake.level" = 0 }
[[plot]]
x = "fake.level"
y = "frame.cycles"
group = "group"
file = "cycles.png"
[[plot]]
preset = "image-error"
x = "fake.level"
)");
    const auto r = bumpsim_cli(
        dir, {"sweep", dir / "spec.toml", "--out", dir / "out", "--worker", FAKE_WORKER, "--plot"});
    INFO(r.err);
    CHECK(r.exit_status == 0);
    for (const char* file : {"out/cycles.png", "out/plot-2.png"}) {
        INFO(file);
        REQUIRE(fs::exists(dir / file));
        CHECK(read_file(dir / file).substr(0, 8) == "\x89PNG\r\n\x1a\n");
    }
    CHECK_THAT(r.out, Catch::Contains("plot: " + dir / "out/cycles.png"));
}

TEST_CASE("bumpsim sweep runs real bumpsim run workers on tiny frames") {
    scratch_dir dir;
    write_text(dir / "spec.toml", R"(
scene = "plane"
[set]
"frame.width" = 16
"frame.height" = 16
[grid]
"vru.algorithm" = ["paper", "cartesian"]
[[point]]
"cache.size" = 256
"cache.line" = 128
[reference]
set = { "vru.algorithm" = "reference" }
)");
    const auto r = bumpsim_cli(dir, {"sweep", dir / "spec.toml", "--out", dir / "out"});
    INFO(r.out << r.err);
    CHECK(r.exit_status == 1);  // the out-of-range point
    CHECK_THAT(r.out, Catch::Contains("sweep: 3 points: 5 runs started"));
    const auto rows = read_results_jsonl(dir / "out/results.jsonl");
    REQUIRE(rows.size() == 3);
    for (int i : {0, 1}) {
        INFO("point " << i);
        CHECK(rows[i].ok);
        CHECK(rows[i].figures["frame.cycles"].get<int64_t>() > 0);
        CHECK(rows[i].figures["ops.table_accesses"].get<int64_t>() > 0);
        CHECK(rows[i].figures["max_error"].is_number_integer());
        CHECK(rows[i].host["host.seconds"].is_number());
    }
    // The Cartesian unit reads fewer tables than the paper's angular one.
    CHECK(rows[1].figures["ops.table_accesses"] < rows[0].figures["ops.table_accesses"]);
    // The cost columns: the Cartesian VRU (multipliers, dividers, square roots) is the larger,
    // and both cost energy per fragment (docs/cost_model.md).
    CHECK(rows[1].figures["cost.area"].get<double>() > rows[0].figures["cost.area"].get<double>());
    CHECK(rows[0].figures["cost.energy.per_fragment"].get<double>() > 0.0);
    // Each value alone is valid (checked before the sweep), together they are not: the run says so.
    CHECK_FALSE(rows[2].ok);
    CHECK_THAT(rows[2].error, Catch::Contains("exit status 2"));
    CHECK_THAT(rows[2].error, Catch::Contains("cache.size"));
    const auto manifest = read_json_file(dir / "out/manifest.json");
    CHECK(manifest["points"][0]["config_hash"].is_string());
    CHECK(manifest["points"][0]["config_hash"] != manifest["points"][1]["config_hash"]);
}

TEST_CASE("forked workers give the outputs of spawned ones: rows, frames, reports, error rows") {
    scratch_dir dir;
    write_text(dir / "spec.toml", R"(
scene = "fig14"
[set]
"frame.width" = 24
"frame.height" = 16
[grid]
"vru.algorithm" = ["paper", "exact-angular"]
[[point]]
"cache.size" = 256
"cache.line" = 128
[reference]
set = { "vru.algorithm" = "reference" }
)");
    const auto forked = bumpsim_cli(dir, {"sweep", dir / "spec.toml", "--out", dir / "forked"});
    const auto spawned =
        bumpsim_cli(dir, {"sweep", dir / "spec.toml", "--out", dir / "spawned", "--spawn-workers"});
    INFO(forked.out << forked.err << spawned.out << spawned.err);
    CHECK(forked.exit_status == 1);  // the out-of-range point, in both
    CHECK(spawned.exit_status == 1);
    CHECK(forked.out.substr(0, forked.out.find('\n')) == spawned.out.substr(0, spawned.out.find('\n')));
    CHECK(csv_without_host(dir / "forked/results.csv") == csv_without_host(dir / "spawned/results.csv"));
    const auto rows = read_results_jsonl(dir / "forked/results.jsonl");
    REQUIRE(rows.size() == 3);
    CHECK(rows[0].ok);
    CHECK(rows[1].ok);
    CHECK_THAT(rows[2].error, Catch::Contains("exit status 2"));
    CHECK_THAT(rows[2].error, Catch::Contains("cache.size"));
    for (const auto& point : fs::directory_iterator(dir / "forked/points")) {
        const std::string id = point.path().filename().string();
        INFO("point " << id);
        const std::string other = dir / ("spawned/points/" + id);
        REQUIRE(fs::exists(other));
        for (const char* file : {"stdout.txt", "stderr.txt", "frame.png"}) {
            const std::string a = (point.path() / file).string(), b = other + "/" + file;
            CHECK(fs::exists(a) == fs::exists(b));
            if (fs::exists(a) && fs::exists(b)) CHECK(without_host(read_file(a), dir / "forked") ==
                                                  without_host(read_file(b), dir / "spawned"));
        }
        if (fs::exists(point.path() / "report.json")) {
            auto a = read_json_file((point.path() / "report.json").string()),
                 b = read_json_file(other + "/report.json");
            a.erase("host");
            b.erase("host");
            CHECK(a == b);
        }
    }
}

TEST_CASE("bumpsim sweep checks every key, value, base file and plot preset before it makes or runs anything") {
    scratch_dir dir;
    struct bad_spec {
        std::string text, message;
    };
    write_text(dir / "bad_base.toml", "[vru]\nlanes = 0\n");
    const bad_spec specs[] = {
        {"[grid]\n\"vru.lanse\" = [1, 2]\n", "unknown key"},
        {"[grid]\n\"vru.lanes\" = [1, 0]\n", "vru.lanes"},
        {"[grid]\n\"bvf.tile_size\" = [4, 3]\n", "must be a power of two"},
        {"base = \"bad_base.toml\"\n[grid]\n\"vru.lanes\" = [1, 2]\n", "base: "},
        {"[grid]\n\"vru.lanes\" = [1, 2]\n[[plot]]\nx = \"vru.lanes\"\npreset = \"speed\"\n",
         "unknown plot preset 'speed'"},
    };
    for (const bad_spec& b : specs) {
        INFO(b.text);
        write_text(dir / "spec.toml", b.text);
        const auto r = bumpsim_cli(dir, {"sweep", dir / "spec.toml", "--out", dir / "out"});
        CHECK(r.exit_status == 2);
        CHECK_THAT(r.err, Catch::Contains(b.message));
        CHECK_FALSE(fs::exists(dir / "out"));
    }
}

TEST_CASE("bumpsim sweep --timeout stops a hung worker, and an integer range past 2^63 has no overflow") {
    scratch_dir dir;
    write_text(dir / "spec.toml", "[grid]\n\"fake.fail\" = [\"hang\", \"none\"]\n");
    const auto r = bumpsim_cli(dir, {"sweep", dir / "spec.toml", "--out", dir / "out", "--worker", FAKE_WORKER,
                                     "--timeout", "0.5"});
    CHECK(r.exit_status == 1);
    const auto rows = read_results_jsonl(dir / "out/results.jsonl");
    REQUIRE(rows.size() == 2);
    CHECK_FALSE(rows[0].ok);
    CHECK_THAT(rows[0].error, Catch::Contains("--timeout of 0.5 s"));
    CHECK(rows[1].ok);

    write_text(dir / "huge.toml",
               "[grid]\n\"fake.level\" = { from = -9223372036854775807, to = 9223372036854775807, step = 1 }\n");
    const auto h = bumpsim_cli(dir, {"sweep", dir / "huge.toml", "--out", dir / "h", "--worker", FAKE_WORKER});
    CHECK(h.exit_status == 2);
    CHECK_THAT(h.err, Catch::Contains("more than"));
    CHECK_THAT(h.err, Catch::Contains("values"));
}

TEST_CASE("an interrupted sweep ends its workers and has made only the folders of the points it started") {
    scratch_dir dir;
    write_text(dir / "spec.toml", "[set]\n\"fake.fail\" = \"hang\"\n[grid]\n\"fake.level\" = [1, 2, 3, 4, 5, 6]\n");
    const pid_t sweep = spawn_process({BUMPSIM_EXE, "sweep", dir / "spec.toml", "--out", dir / "out", "--worker",
                                       FAKE_WORKER, "--jobs", "2"},
                                      dir / "cli.out", dir / "cli.err");
    // Wait until both workers have started (each writes its pid), then stop the sweep alone.
    std::vector<pid_t> workers;
    for (int i = 0; i < 400 && workers.size() < 2; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
        workers.clear();
        if (fs::exists(dir / "out/points"))
            for (const auto& point : fs::directory_iterator(dir / "out/points"))
                if (fs::exists(point.path() / "pid.txt")) {
                    const std::string text = read_file(point.path() / "pid.txt");
                    if (!text.empty() && text.back() == '\n') workers.push_back(std::stoi(text));
                }
    }
    REQUIRE(workers.size() == 2);
    ::kill(sweep, SIGTERM);
    int status = 0;
    REQUIRE(::waitpid(sweep, &status, 0) == sweep);
    CHECK(WIFSIGNALED(status));
    size_t folders = 0;
    for (const auto& point : fs::directory_iterator(dir / "out/points")) folders += point.is_directory() ? 1 : 0;
    CHECK(folders == 2);  // not six
    for (pid_t w : workers) {
        bool gone = false;
        for (int i = 0; i < 200 && !gone; ++i) {
            gone = ::kill(w, 0) != 0 && errno == ESRCH;
            if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        CHECK(gone);
    }
}

TEST_CASE("the plot presets a spec may name are the plot script's") {
    const std::string script = read_file(std::string(BUMPSIM_SOURCE_DIR) + "/traces/analysis/plot_sweep.py");
    const size_t begin = script.find("PRESETS = {"), end = script.find("\n}\n", begin);
    REQUIRE(begin != std::string::npos);
    REQUIRE(end != std::string::npos);
    std::vector<std::string> in_script;
    std::istringstream lines(script.substr(begin, end - begin));
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("    \"", 0) == 0) in_script.push_back(line.substr(5, line.find('"', 5) - 5));
    CHECK(in_script == plot_preset_names());
}
