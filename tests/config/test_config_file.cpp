// The parameter registry with TOML files: syntax, layering, errors with file:line:col, the
// dump and the round trip of to_toml through load_file.
#include <catch2/catch.hpp>

#include "tests/config/config_test_support.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

using namespace bumpsim;
using bumpsim::test::error_of;
using bumpsim::test::example_parameters;
using bumpsim::test::temp_file;
using Catch::Matchers::Contains;

namespace {
// The message of loading `text` as a file, with the file's path replaced by "FILE".
std::string load_error(const std::string& text) {
    const temp_file file(text);
    parameters p = example_parameters();
    std::string message = error_of([&] { p.load_file(file.path()); });
    for (auto at = message.find(file.path()); at != std::string::npos;
         at = message.find(file.path()))
        message.replace(at, file.path().size(), "FILE");
    return message;
}
}  // namespace

TEST_CASE("a file overrides the defaults it names, comments allowed", "[config]") {
    const temp_file file(
        "# an architect's what-if\n"
        "vru.latency = 6   # cycles\n"
        "\n"
        "[tables]  # (a [vru] header here would redefine the table vru.latency made)\n"
        "entry_bits = 12\n");
    parameters p = example_parameters();
    p.load_file(file.path());
    CHECK(p.get_int("vru.latency") == 6);
    CHECK(p.get_int("tables.entry_bits") == 12);
    CHECK(p.get_int("vru.lanes") == 1);  // not in the file: still the default
    CHECK(p.get("vru.latency").source == file.path() + ":2");
    CHECK(p.get("tables.entry_bits").source == file.path() + ":5");
    CHECK(p.get("vru.lanes").source == "default");
}

TEST_CASE("dotted keys, tables, sub-tables and inline tables set the same parameters", "[config]") {
    const char* forms[] = {
        "bvf.cache.size = 64\nbvf.cache.enabled = false\nquantum = 9\n",
        "quantum = 9\n[bvf]\ncache.size = 64\ncache.enabled = false\n",
        "quantum = 9\n[bvf.cache]\nsize = 64\nenabled = false\n",
        "quantum = 9\nbvf = { cache = { size = 64, enabled = false } }\n",
    };
    for (const char* text : forms) {
        INFO(text);
        const temp_file file(text);
        parameters p = example_parameters();
        p.load_file(file.path());
        CHECK(p.get_int("bvf.cache.size") == 64);
        CHECK_FALSE(p.get_bool("bvf.cache.enabled"));
        CHECK(p.get_int("quantum") == 9);
    }
}

TEST_CASE("layers: defaults, then the file, then --set in order", "[config]") {
    const temp_file file("vru.latency = 5\nvru.lanes = 2\nclock.frequency = 800\n");
    parameters p = example_parameters();
    config_cli cli;
    cli.file = file.path();
    cli.sets = {"vru.lanes=3", "vru.lanes=4"};
    apply(p, cli);
    CHECK(p.get_int("tables.entry_bits") == 8);     // default
    CHECK(p.get_int("vru.latency") == 5);           // file
    CHECK(p.get_real("clock.frequency") == 800.0);  // file, an integer for a real
    CHECK(p.get_int("vru.lanes") == 4);             // last --set
    CHECK(p.get("vru.lanes").source == "--set");
    // A second file is one more layer over the first.
    const temp_file second("vru.latency = 7\n");
    p.load_file(second.path());
    CHECK(p.get_int("vru.latency") == 7);
    CHECK(p.get_int("vru.lanes") == 4);
}

TEST_CASE("file errors name the file, line, column and key", "[config]") {
    CHECK_THAT(load_error("quantum = 2\nvru.latncy = 4\n"),
               Contains("FILE:2:5: unknown key \"vru.latncy\" (did you mean vru.latency?)"));
    CHECK_THAT(load_error("[vruu]\nlatency = 4\n"),
               Contains("FILE:2:1: unknown key \"vruu.latency\" (did you mean vru.latency?)"));
    CHECK_THAT(load_error("[nothing]\n"), Contains("FILE:1:2: unknown key \"nothing\""));
    CHECK_THAT(load_error("[vru]\nlatency = \"four\"\n"),
               Contains("FILE:2:11: vru.latency: expected an integer, got the string \"four\""));
    CHECK_THAT(load_error("vru.latency = 4.0\n"),
               Contains("FILE:1:15: vru.latency: expected an integer, got the real number 4.0"));
    CHECK_THAT(load_error("vru.latency = [1, 2]\n"), Contains("expected an integer, got an array"));
    CHECK_THAT(load_error("vru.latency = { a = 1 }\n"),
               Contains("expected an integer, got a table"));
    CHECK_THAT(load_error("material.ks = 1979-05-27\n"), Contains("got a date"));
    CHECK_THAT(
        load_error("bvf.cache.enabled = 1\n"),
        Contains("bvf.cache.enabled: expected a boolean (true or false), got the integer 1"));
    CHECK_THAT(load_error("vru.algorithm = 3\n"), Contains("expected one of paper, exact-angular"));
    CHECK_THAT(
        load_error("\n\nvru.latency = -1\n"),
        Contains("FILE:3:15: vru.latency = -1 is out of range: must be in [0, 1000] (cycles)"));
    CHECK_THAT(load_error("[vru]\nlanes = 0\n"),
               Contains("FILE:2:9: vru.lanes = 0 is out of range: must be in [1, 64]"));
    CHECK_THAT(load_error("tables.entry_bits = 3\n"), Contains("must be in [4, 16] (bits)"));
    CHECK_THAT(load_error("material.ks = nan\n"),
               Contains("material.ks: nan is not a finite number"));
    CHECK_THAT(load_error("vru.algorithm = \"kim\"\n"),
               Contains("FILE:1:17: vru.algorithm: unknown choice \"kim\"; the choices are "
                        "paper, exact-angular, cartesian, reference"));
}

TEST_CASE("every error of a file is reported, in line order, and none of it is applied",
          "[config]") {
    const temp_file file(
        "vru.latency = 9\n"                 // valid, but must not be applied
        "vru.lanes = 0\n"                   // out of range
        "zzz = 1\n"                         // unknown
        "[bvf]\nbytes_per_cycle = 'x'\n");  // wrong type
    parameters p = example_parameters();
    const std::string message = error_of([&] { p.load_file(file.path()); });
    const auto lanes = message.find(file.path() + ":2:");
    const auto zzz = message.find(file.path() + ":3:");
    const auto bvf = message.find(file.path() + ":5:");
    REQUIRE(lanes != std::string::npos);
    REQUIRE(zzz != std::string::npos);
    REQUIRE(bvf != std::string::npos);
    CHECK(lanes < zzz);
    CHECK(zzz < bvf);
    CHECK(p.get_int("vru.latency") == 4);
    CHECK(p.get("vru.latency").source == "default");
}

TEST_CASE("malformed TOML is toml++'s message at file:line:col", "[config]") {
    const std::string message = load_error("quantum = 3\nvru.latency = = 4\n");
    CHECK_THAT(message, Contains("FILE:2:15: "));
    CHECK(message.size() > std::string("FILE:2:15: ").size() + 5);  // then toml++'s description
    CHECK_THAT(load_error("vru.latency = 4\nvru.latency = 5\n"),
               Contains("FILE:2:15: Error while parsing key-value pair: cannot redefine"));
    CHECK_THAT(load_error("[vru\n"), Contains("FILE:1:5: "));
}

TEST_CASE("nesting past the limit is refused before the parser recurses into it", "[config]") {
    std::string deep_header = "[a";
    for (int i = 0; i < 50000; ++i) deep_header += ".a";
    CHECK_THAT(load_error(deep_header + "]\nx = 1\n"), Contains("FILE:1:") && Contains("nested deeper than 64 levels"));
    CHECK_THAT(load_error("x = " + std::string(100, '[') + std::string(100, ']') + "\n"),
               Contains("FILE:1:") && Contains("nested deeper than 64 levels"));
    // Numbers, strings and comments with dots and brackets are not nesting.
    CHECK_THAT(load_error("# [[[[.......]]]]\nvru.latency = \"" + std::string(80, '[') + "\"\n"),
               Contains("expected an integer, got the string"));
}

TEST_CASE("a quoted key with a dot is explained, not suggested as itself", "[config]") {
    CHECK_THAT(load_error("\"vru.latency\" = 4\n"),
               Contains("FILE:1:1: \"vru.latency\" is quoted") && !Contains("did you mean"));
}

TEST_CASE("a file that cannot be read is an error naming it", "[config]") {
    parameters p = example_parameters();
    const std::string missing =
        (std::filesystem::temp_directory_path() / "bumpsim_config_test_no_such_file.toml").string();
    CHECK_THAT(error_of([&] { p.load_file(missing); }),
               Contains(missing + ": cannot open: No such file or directory"));
    const std::string dir = std::filesystem::temp_directory_path().string();
    CHECK_THAT(error_of([&] { p.load_file(dir); }), Contains(dir + ": is a directory"));
}

TEST_CASE("an empty file and a file of comments change nothing", "[config]") {
    for (const char* text : {"", "# nothing here\n\n"}) {
        const temp_file file(text);
        parameters p = example_parameters();
        p.load_file(file.path());
        CHECK(p.get_int("vru.latency") == 4);
        CHECK(p.get("vru.latency").source == "default");
    }
}

TEST_CASE("to_toml round trips every value through load_file, deterministically", "[config]") {
    parameters p = example_parameters();
    p.set("vru.latency=0");
    p.set("quantum=9223372036854775807");
    p.set("clock.frequency=333.3333333333333");
    p.set("material.ks=0.1");
    p.set("bvf.bytes_per_cycle=1e300");
    p.set("bvf.cache.enabled=false");  // bvf.cache split by bvf.latency in the file
    p.set("bvf.latency=77");
    p.set("vru.algorithm=exact-angular");
    p.set("scene.bump_map=dir with space/\"q\"\\b\tü.png");
    const std::string toml = p.to_toml();
    CHECK(toml == p.to_toml());

    const temp_file file(toml);
    parameters q = example_parameters();
    q.load_file(file.path());
    for (const parameter* a : p.ordered()) {
        INFO(a->key);
        CHECK(q.get(a->key).value == a->value);
        CHECK(q.get(a->key).source.rfind(file.path() + ":", 0) == 0);  // every key in the file
    }
    CHECK(q.effective_json() == p.effective_json());
    CHECK(q.to_toml() == toml);
    CHECK(q.get_real("clock.frequency") == 333.3333333333333);
    CHECK(q.get_string("scene.bump_map") == "dir with space/\"q\"\\b\tü.png");
}

TEST_CASE("to_toml documents each key and groups tables", "[config]") {
    const std::string toml = example_parameters().to_toml();
    CHECK_THAT(toml, Contains("# temporal decoupling quantum (cycles, >= 1)\nquantum = 1000\n"));
    CHECK_THAT(toml,
               Contains("\n[vru]\n# pipeline latency of the rotation unit (cycles, [0, 1000])\n"
                        "latency = 4\n"));
    CHECK_THAT(toml,
               Contains("# vector rotation algorithm (paper|exact-angular|cartesian|reference)\n"
                        "algorithm = \"paper\"\n"));
    CHECK_THAT(toml, Contains("[bvf]\n"));
    CHECK_THAT(toml, Contains("cache.size = 4096\n"));
    CHECK_THAT(toml, Contains("frequency = 500.0\n"));
    CHECK(toml.find("quantum = ") < toml.find("[vru]"));  // a key without a table comes first
}

TEST_CASE("the dump lists every key with value, unit, description, constraint and source",
          "[config]") {
    const temp_file file("[vru]\nlanes = 2\n");
    parameters p = example_parameters();
    p.load_file(file.path());
    p.set("vru.latency=3");
    std::ostringstream out;
    p.print_dump(out);
    const std::string dump = out.str();
    for (const parameter* a : p.ordered()) {
        INFO(a->key);
        const auto line_start = dump.find(a->key + " = ");
        REQUIRE(line_start != std::string::npos);
        const std::string line = dump.substr(line_start, dump.find('\n', line_start) - line_start);
        CHECK_THAT(line, Contains(a->description));
        CHECK_THAT(line, Contains(a->unit));
        CHECK_THAT(line, Contains(constraint_text(*a)));
        CHECK_THAT(line, Contains(a->source));
    }
    CHECK_THAT(dump, Contains("vru.latency = 3"));
    CHECK_THAT(dump,
               Contains("# cycles; pipeline latency of the rotation unit; [0, 1000]; --set\n"));
    CHECK_THAT(dump,
               Contains("# parallel lanes of the rotation unit; [1, 64]; " + file.path() + ":2\n"));
    CHECK_THAT(dump, Contains("# MHz; clock frequency; [1.0, 10000.0]; default\n"));
    CHECK_THAT(dump, Contains("vru.algorithm = \"paper\""));
    // Presentation order: ungrouped first, groups in order of first declaration, declaration
    // order within a group (vru.interval was declared last but belongs to vru).
    const std::vector<std::string> order{
        "quantum",       "vru.latency",       "vru.lanes",           "vru.algorithm",
        "vru.interval",  "clock.frequency",   "bvf.bytes_per_cycle", "bvf.cache.size",
        "bvf.latency",   "bvf.cache.enabled", "tables.entry_bits",   "material.ks",
        "scene.bump_map"};
    std::size_t previous = 0;
    for (const auto& key : order) {
        INFO(key);
        const auto at = dump.find(key + " = ");
        CHECK(at >= previous);
        previous = at;
    }
    CHECK_THAT(dump, Contains("\n\nclock.frequency"));  // a blank line between groups
    // The dump is itself a TOML file that load_file accepts.
    const temp_file dumped(dump);
    parameters q = example_parameters();
    q.load_file(dumped.path());
    CHECK(q.effective_json() == p.effective_json());
}
