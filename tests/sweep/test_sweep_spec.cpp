// Sweep spec expansion: grid order and sizes, ranges, listed points, identity, spec errors.
#include "sweep_test_files.h"

#include "model/errors.h"
#include "testbench/sweep/sweep_spec.h"

#include <catch2/catch.hpp>

using namespace bumpsim;
using bumpsim::test::error_of;

namespace {

sweep_spec parse(const std::string& text) { return parse_sweep_spec(text, "spec.toml"); }

std::vector<parameter_value> values_of(const sweep_spec& spec, const std::string& key) {
    std::vector<parameter_value> values;
    for (const sweep_point& p : spec.points)
        for (const auto& [k, v] : p.swept)
            if (k == key && std::find(values.begin(), values.end(), v) == values.end())
                values.push_back(v);
    return values;
}

std::vector<parameter_value> ints(std::initializer_list<int64_t> list) {
    return {list.begin(), list.end()};
}
std::vector<parameter_value> reals(std::initializer_list<double> list) {
    return {list.begin(), list.end()};
}

}  // namespace

TEST_CASE("grid: cartesian product, keys in file order, last key fastest") {
    const sweep_spec spec = parse(R"(
scene = "plane"
[grid]
"vru.lanes" = [1, 2]
bvf.latency = [10, 20, 30]
"a.flag" = [true, false]
)");
    REQUIRE(spec.points.size() == 12);
    CHECK(spec.swept_keys == std::vector<std::string>{"vru.lanes", "bvf.latency", "a.flag"});
    const std::vector<setting> first = {
        {"vru.lanes", int64_t{1}}, {"bvf.latency", int64_t{10}}, {"a.flag", true}};
    CHECK(spec.points[0].swept == first);
    CHECK(spec.points[1].swept[2].second == parameter_value(false));
    CHECK(spec.points[2].swept[1].second == parameter_value(int64_t{20}));
    const std::vector<setting> last = {
        {"vru.lanes", int64_t{2}}, {"bvf.latency", int64_t{30}}, {"a.flag", false}};
    CHECK(spec.points[11].swept == last);
    for (std::size_t i = 0; i < spec.points.size(); ++i) CHECK(spec.points[i].index == i);
    // The run settings are sorted by key and carry the scene.
    CHECK(spec.points[0].run.scene == "plane");
    CHECK(spec.points[0].run.sets.front().first == "a.flag");
}

TEST_CASE("grid sizes multiply and grid.x tables and quoted keys mean the same") {
    const sweep_spec spec = parse(R"(
[grid.vru]
lanes = [1, 2]
latency = [1, 2, 3]
[grid.bvf]
"cache.size" = [0, 1024, 2048, 4096]
)");
    CHECK(spec.points.size() == 24);
    CHECK(spec.swept_keys ==
          std::vector<std::string>{"vru.lanes", "vru.latency", "bvf.cache.size"});
}

TEST_CASE("ranges by step: integers exact, reals rounded to the decimals written") {
    const sweep_spec spec = parse(R"(
[grid]
x = { from = 0.0, to = 1.0, step = 0.1 }
n = { from = 1, to = 8, step = 3 }
d = { from = 8, to = 1, step = -2 }
s = { from = -0.3, to = 0.3, step = 0.1 }
)");
    const auto x = values_of(spec, "x");
    REQUIRE(x.size() == 11);
    CHECK(std::get<double>(x[3]) == 0.3);  // not 0.30000000000000004
    CHECK(std::get<double>(x[7]) == 0.7);
    CHECK(std::get<double>(x[10]) == 1.0);
    CHECK(values_of(spec, "n") == ints({1, 4, 7}));
    CHECK(values_of(spec, "d") == ints({8, 6, 4, 2}));
    CHECK(values_of(spec, "s") == reals({-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3}));
    CHECK(spec.points.size() == 11 * 3 * 4 * 7);
}

TEST_CASE("ranges by count: integers when the steps are whole, else reals") {
    const parameter_value zero{int64_t{0}}, ten{int64_t{10}}, one{int64_t{1}};
    const parameter_value three{int64_t{3}}, five{int64_t{5}};
    CHECK(range_values(zero, ten, nullptr, &three, "x") == ints({0, 5, 10}));
    CHECK(range_values(zero, one, nullptr, &three, "x") == reals({0.0, 0.5, 1.0}));
    CHECK(range_values(parameter_value(0.0), parameter_value(1.0), nullptr, &five, "x") ==
          reals({0.0, 0.25, 0.5, 0.75, 1.0}));
    const parameter_value count{int64_t{1}};
    CHECK(range_values(five, five, nullptr, &count, "x") == ints({5}));
    // The end is reached despite binary rounding: 0.1 * 3 steps from 0 to 0.3.
    const parameter_value step{0.1};
    CHECK(range_values(zero, parameter_value(0.3), &step, nullptr, "x").size() == 4);
}

TEST_CASE("listed points follow the grid's and their keys join the columns") {
    const sweep_spec spec = parse(R"(
[grid]
"vru.latency" = [1, 2]
[[point]]
"vru.algorithm" = "cartesian"
[[point]]
"vru.latency" = 8
"vru.algorithm" = "exact-angular"
)");
    REQUIRE(spec.points.size() == 4);
    CHECK(spec.swept_keys == std::vector<std::string>{"vru.latency", "vru.algorithm"});
    CHECK(spec.points[2].swept ==
          std::vector<setting>{{"vru.algorithm", std::string("cartesian")}});
    CHECK(spec.points[3].swept.size() == 2);
    CHECK(spec.points[3].index == 3);
}

TEST_CASE("point identity: FNV-1a of the settings, independent of the order written") {
    CHECK(fnv1a64("") == 0xcbf29ce484222325ULL);
    CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
    CHECK(hex64(0xaf63dc4c8601ec8cULL) == "af63dc4c8601ec8c");
    const sweep_spec ab = parse("[[point]]\na = 1\nb = \"x\"\n");
    const sweep_spec ba = parse("[[point]]\nb = \"x\"\na = 1\n");
    CHECK(ab.points[0].id == ba.points[0].id);
    CHECK(ab.points[0].id.size() == 16);
    CHECK(parse("[[point]]\na = 4\n").points[0].id != parse("[[point]]\na = 4.0\n").points[0].id);
    CHECK(parse("scene = \"plane\"\n[[point]]\na = 4\n").points[0].id !=
          parse("scene = \"sphere\"\n[[point]]\na = 4\n").points[0].id);
}

TEST_CASE("the base configuration counts by its content, relative to the spec") {
    bumpsim::test::scratch_dir dir;
    bumpsim::test::write_text(dir / "base.toml", "vru.latency = 4\n");
    bumpsim::test::write_text(dir / "spec.toml", "base = \"base.toml\"\n[[point]]\na = 1\n");
    const sweep_spec first = load_sweep_spec(dir / "spec.toml");
    CHECK(first.base_path == dir / "base.toml");
    CHECK(first.points[0].run.base_path == dir / "base.toml");
    bumpsim::test::write_text(dir / "base.toml", "vru.latency = 5\n");
    CHECK(load_sweep_spec(dir / "spec.toml").points[0].id != first.points[0].id);
}

TEST_CASE("a reference overrides the point's settings and shared references have one id") {
    const sweep_spec spec = parse(R"(
[set]
"frame.width" = 32
[grid]
"vru.algorithm" = ["paper", "cartesian"]
"tables.bits" = [8, 10]
[reference]
set = { "vru.algorithm" = "reference" }
)");
    REQUIRE(spec.points.size() == 4);
    CHECK(spec.has_reference);
    // Points differing only in the algorithm share their reference.
    CHECK(spec.points[0].reference_id == spec.points[2].reference_id);
    CHECK(spec.points[0].reference_id != spec.points[1].reference_id);
    const auto& sets = spec.points[0].reference.sets;
    CHECK(std::find(sets.begin(), sets.end(), setting{"vru.algorithm", std::string("reference")}) !=
          sets.end());
    CHECK(std::find(sets.begin(), sets.end(), setting{"frame.width", int64_t{32}}) != sets.end());
}

TEST_CASE("plots name result columns") {
    const sweep_spec spec = parse(R"(
[grid]
"tables.bits" = [8, 10]
[reference]
set = { "vru.algorithm" = "reference" }
[[plot]]
x = "tables.bits"
y = "psnr_db"
y2 = "host.seconds"
[[plot]]
preset = "throughput"
x = "tables.bits"
file = "t.png"
)");
    REQUIRE(spec.plots.size() == 2);
    CHECK(spec.plots[0].file == "plot-1.png");
    CHECK(spec.plots[0].y2 == "host.seconds");
    CHECK(spec.plots[1].file == "t.png");
    CHECK(spec.plots[1].preset == "throughput");
}

TEST_CASE("spec mistakes name the file, line, column and key") {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"scene = \"plane\"\nfoo = 1\n[grid]\na = [1]\n", "spec.toml:2:1: foo: unknown sweep key"},
        {"[grid]\na = []\n", "spec.toml:2:5: [grid] a: empty list"},
        {"[grid]\na = { from = 1, to = 8, step = 0 }\n", "spec.toml:2:5: [grid] a: step = 0"},
        {"[grid]\na = { from = 1, to = 8, step = -1 }\n",
         "[grid] a: from 1 to 8 by -1 gives no values"},
        {"[grid]\na = { from = 1.0, to = 8.0, step = -1.5 }\n", "gives no values"},
        {"[grid]\na = { from = 1, to = 8 }\n",
         "[grid] a: a range needs exactly one of step and count"},
        {"[grid]\na = { from = 1, to = 8, step = 1, count = 8 }\n",
         "exactly one of step and count"},
        {"[grid]\na = { from = 1, to = 8, stpe = 1 }\n",
         "spec.toml:2:25: [grid] a.stpe: unknown range key"},
        {"[grid]\na = { from = 1, to = 8, count = 0 }\n", "count = 0 gives no values"},
        {"[grid]\na = { from = 1, to = 8, count = 2.5 }\n", "count must be an integer"},
        {"[grid]\na = { from = \"x\", to = 8, step = 1 }\n", "[grid] a.from: expected a number"},
        {"[grid]\na = { from = 0.0, to = 1.0, step = 1e-9 }\n", "more than 100000 values"},
        {"[grid]\na = [1, 1]\n", "[grid] a: the list gives 1 twice"},
        {"[grid]\na = 5\n", "[grid] a: expected a list [a, b, ...] or a range"},
        {"[grid]\na = [[1], [2]]\n", "a list element must be a number"},
        {"[grid]\na = [nan]\n", "not a finite number"},
        {"[grid]\n\"a b\" = [1]\n", "[grid] a b: not a configuration key"},
        {"[grid]\n\"a.b\" = [1]\na.b = [2]\n", "[grid] a.b: given twice"},
        {"scene = \"plane\"\n", "spec.toml: no points"},
        {"scene = 3\n[grid]\na = [1]\n", "spec.toml:1:1: scene: expected a string"},
        {"[set]\na = 1\n[grid]\na = [1, 2]\n", "spec.toml:4:1: [grid] a: also in [set]"},
        {"[grid]\na = [1]\n[[point]]\na = 1\n",
         "spec.toml:3:1: [[point]] #1: the same settings as point 0"},
        {"[[point]]\n", "[[point]] #1: a point without settings"},
        {"point = 3\n", "point: expected tables written as [[point]]"},
        {"[grid]\na = [1]\n[reference]\nset = {}\n", "[reference] set: empty"},
        {"[grid]\na = [1]\n[reference]\nalgorithm = \"x\"\n", "[reference] algorithm: unknown key"},
        {"[grid]\na = [1]\n[[plot]]\nx = \"a\"\ny = \"frame.cycels\"\n",
         "spec.toml:5:1: [[plot]] #1 y: \"frame.cycels\" is not a result column"},
        {"[grid]\na = [1]\n[[plot]]\nx = \"a\"\ny = \"psnr_db\"\n", "is not a result column"},
        {"[grid]\na = [1]\n[[plot]]\ny = \"frame.cycles\"\n", "[[plot]] #1: needs x"},
        {"[grid]\na = [1]\n[[plot]]\nx = \"a\"\ny = \"frame.cycles\"\nfile = \"../p.png\"\n",
         "[[plot]] #1 file: a .png file name"},
        {"[grid]\na = [1]\n[[plot]]\nx = \"a\"\ny = \"frame.cycles\"\ncolour = \"red\"\n",
         "[[plot]] #1 colour: unknown plot key"},
        {"base = \"missing.toml\"\n[grid]\na = [1]\n", "spec.toml:1:1: base: "},
        {"[grid\na = [1]\n", "spec.toml:1:"},
    };
    for (const auto& [text, expected] : cases) {
        INFO(text);
        CHECK_THAT(error_of([&] { parse(text); }), Catch::Contains(expected));
    }
    CHECK_THAT(error_of([] { load_sweep_spec("/nonexistent/spec.toml"); }),
               Catch::Contains("/nonexistent/spec.toml: cannot open"));
}

TEST_CASE("sweep spec: the settings are checked once each, before the grid is expanded", "[sweep][spec]") {
    std::vector<setting> checked;
    std::string base_seen = "unset";
    const setting_check record = [&](const std::string& base, const std::vector<setting>& settings) {
        base_seen = base;
        checked = settings;
    };
    const sweep_spec spec = parse_sweep_spec(
        "[set]\n\"frame.width\" = 32\n[grid]\na = [1, 2]\nb = { from = 1, to = 3, step = 1 }\n"
        "[[point]]\na = 1\nc = \"x\"\n",
        "spec.toml", record);
    CHECK(base_seen.empty());
    // frame.width, a = 1, a = 2, b = 1..3, c = "x": the point's a = 1 is not tried twice
    REQUIRE(checked.size() == 7);
    CHECK(checked[0].first == "frame.width");
    CHECK(checked[6].first == "c");
    CHECK(spec.points.size() == 7);

    // a refused setting names the file; a grid at the size limit is never expanded
    const setting_check refuse = [](const std::string&, const std::vector<setting>&) {
        throw user_error("--set a=1: unknown key \"a\"");
    };
    try {
        (void)parse_sweep_spec("[grid]\na = { from = 1, to = 1000, step = 1 }\nb = { from = 1, to = 1000, step = 1 }\n",
                               "big.toml", refuse);
        FAIL("no error");
    } catch (const user_error& e) {
        CHECK(std::string(e.what()) == "big.toml: --set a=1: unknown key \"a\"");
    }
}
