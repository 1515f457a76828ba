// `bumpsim run` and `bumpsim config --dump` end to end, as a user runs them (child processes:
// no SystemC in this one).
#include "testbench/scene/image_files.h"
#include "testbench/pipeline_parameters.h"
#include "tests/support/scratch_files.h"

#include <nlohmann/json.hpp>

#undef CHECK
#include <catch2/catch.hpp>

#include "tests/tlm/report_fields.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

using namespace bumpsim;
namespace fs = std::filesystem;

namespace {

struct result {
    int status = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

result run_bumpsim(const std::string& args, const fs::path& dir) {
    const std::string cmd = std::string(BUMPSIM_EXE) + " " + args + " >" + (dir / "stdout").string() + " 2>" +
                            (dir / "stderr").string();
    const int raw = std::system(cmd.c_str());
    result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(dir / "stdout");
    r.err = slurp(dir / "stderr");
    return r;
}

const char* small = "--set frame.width=64 --set frame.height=48 --set scene.map_size=64";

const nlohmann::json& at(const nlohmann::json& j, const std::string& dotted) { return test::report_field(j, dotted); }

}  // namespace

TEST_CASE("bumpsim run writes frame.png and a report with every documented field", "[cli]") {
    const test::scratch_dir scratch;  // removed with its contents at the end
    const fs::path dir = scratch.path();
    const result r = run_bumpsim(std::string("run --scene sphere ") + small + " --out " + (dir / "out").string(), dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("frame.cycles") != std::string::npos);  // the summary table
    const image8 img = read_image8_file((dir / "out" / "frame.png").string());
    CHECK(img.width == 64);
    CHECK(img.height == 48);
    const nlohmann::json j = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    for (const char* path : {"frame.width", "frame.height", "frame.cycles", "frame.sim_time_ns",
                             "fragments.generated", "fragments.shaded", "throughput.fragments_per_cycle",
                             "ops.multiplies", "ops.adds", "ops.table_accesses", "bandwidth.bytes_per_fragment",
                             "bandwidth.gbytes_per_second", "cache.hits", "cache.misses", "host.seconds",
                             "host.fragments_per_second"}) {
        INFO(path);
        CHECK(at(j, path).is_number());
        CHECK(j["legend"].contains(path));
    }
    for (int t = 0; t < table_count; ++t)
        CHECK(at(j, std::string("tables.") + table_name(static_cast<table_id>(t)) + ".accesses").is_number());
    for (const char* m : {"bvf", "texture", "framebuffer", "depth"})
        for (const char* f : {"bytes_read", "bytes_written"}) CHECK(at(j, std::string("memory.") + m + "." + f).is_number());
    for (const char* u : {"raster", "bvf", "vru", "iu"})
        for (const char* f : {"busy_cycles", "utilization"}) CHECK(at(j, std::string("units.") + u + "." + f).is_number());
    CHECK(at(j, "frame.width") == 64);
    CHECK(at(j, "configuration.vru.algorithm") == "paper");
    CHECK(at(j, "configuration.frame.width") == 64);
    CHECK(j["legend"]["frame.cycles"]["unit"] == "cycles");
    CHECK(at(j, "fragments.shaded").get<uint64_t>() > 1000);
    CHECK(at(j, "fragments.shaded") == at(j, "units.iu.pixels_written"));
}

TEST_CASE("bumpsim run twice gives the same report apart from host timing", "[cli][determinism]") {
    const test::scratch_dir scratch;  // removed with its contents at the end
    const fs::path dir = scratch.path();
    const std::string args = std::string("run --scene plane ") + small + " --set bvf.sampling=bilinear --set cache.size=2048";
    REQUIRE(run_bumpsim(args + " --out " + (dir / "a").string(), dir).status == 0);
    REQUIRE(run_bumpsim(args + " --out " + (dir / "b").string(), dir).status == 0);
    nlohmann::json a = nlohmann::json::parse(slurp(dir / "a" / "report.json"));
    nlohmann::json b = nlohmann::json::parse(slurp(dir / "b" / "report.json"));
    CHECK(a["host"] != nullptr);
    a.erase("host");
    b.erase("host");
    CHECK(a == b);
    CHECK(slurp(dir / "a" / "frame.png") == slurp(dir / "b" / "frame.png"));
    CHECK(at(a, "cache.hits").get<uint64_t>() > 0);
}

TEST_CASE("bumpsim run: bad input exits 2 with a message naming the key and writes nothing", "[cli][errors]") {
    const test::scratch_dir scratch;  // removed with its contents at the end
    const fs::path dir = scratch.path();
    std::ofstream(dir / "bad.toml") << "# a comment\n[vru]\nlatency = -3\n";
    const std::pair<std::string, std::string> cases[] = {
        {"--set vru.latency=-1", "vru.latency"},
        {"--set numeric.index_bits=3", "numeric.index_bits"},
        {"--set vru.algorithm=magic", "vru.algorithm"},
        {"--set no.such.key=1", "no.such.key"},
        {"--set cache.size=100", "cache.size"},
        {"--config " + (dir / "bad.toml").string(), "bad.toml:3"},
    };
    for (const auto& [args, named] : cases) {
        INFO(args);
        const fs::path out = dir / "out";
        const result r = run_bumpsim("run " + args + " --out " + out.string(), dir);
        CHECK(r.status == 2);
        CHECK(r.err.find(named) != std::string::npos);
        CHECK_FALSE(fs::exists(out / "frame.png"));
        CHECK_FALSE(fs::exists(out / "report.json"));
    }
}

TEST_CASE("bumpsim config --dump prints every parameter with its unit and description", "[cli][config]") {
    const test::scratch_dir scratch;  // removed with its contents at the end
    const fs::path dir = scratch.path();
    const result r = run_bumpsim("config --dump --set vru.latency=5", dir);
    REQUIRE(r.status == 0);
    parameters p;
    declare_pipeline_parameters(p);
    size_t lines = 0;
    for (const parameter* q : p.ordered()) {
        INFO(q->key);
        const size_t at_key = r.out.find("\n" + q->key + " = ");
        REQUIRE((at_key != std::string::npos || r.out.rfind(q->key + " = ", 0) == 0));
        const size_t from = at_key == std::string::npos ? 0 : at_key + 1;
        const std::string line = r.out.substr(from, r.out.find('\n', from) - from);
        CHECK(line.find(q->description) != std::string::npos);
        if (!q->unit.empty()) CHECK(line.find(q->unit) != std::string::npos);
        ++lines;
    }
    CHECK(lines > 50);
    CHECK(r.out.find("vru.latency = 5") != std::string::npos);
}

TEST_CASE("bumpsim run --set sim.timing=cycle: the same image and counts, the reference's cycles", "[cli]") {
    const test::scratch_dir scratch;
    const fs::path dir = scratch.path();
    const std::string bounded = " --set hop.bvf_vru.depth=4 --set memory.bvf.max_outstanding=2 --set memory.bvf.latency=30";
    const result lt = run_bumpsim(std::string("run --scene sphere ") + small + bounded + " --out " + (dir / "lt").string(), dir);
    REQUIRE(lt.status == 0);
    const result cyc = run_bumpsim(std::string("run --scene sphere ") + small + bounded +
                                   " --set sim.timing=cycle --out " + (dir / "cycle").string(), dir);
    INFO(cyc.err);
    REQUIRE(cyc.status == 0);
    CHECK(slurp(dir / "lt" / "frame.png") == slurp(dir / "cycle" / "frame.png"));
    const nlohmann::json a = nlohmann::json::parse(slurp(dir / "lt" / "report.json"));
    const nlohmann::json b = nlohmann::json::parse(slurp(dir / "cycle" / "report.json"));
    CHECK(at(b, "configuration.sim.timing") == "cycle");
    CHECK(at(a, "configuration.sim.timing") == "lt");
    for (const char* f : {"fragments.shaded", "memory.bvf.bytes_read", "ops.table_accesses", "units.vru.items"})
        CHECK(at(a, f) == at(b, f));
    CHECK(at(b, "frame.cycles").get<uint64_t>() > 0);
    CHECK(at(b, "memory.bvf.in_flight.max") == 2);
    const result bad = run_bumpsim(std::string("run --scene sphere ") + small + " --set sim.timing=exact --out " +
                                   (dir / "bad").string(), dir);
    CHECK(bad.status == 2);
    CHECK(bad.err.find("sim.timing") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "bad" / "report.json"));
}

TEST_CASE("bumpsim run --set raster.hierarchical_depth=true: the same image, its counts reported only then", "[cli][hiz]") {
    const test::scratch_dir scratch;
    const fs::path dir = scratch.path();
    // a wall and, drawn after it, a larger plane behind it (bench skips' "hidden plane")
    const std::string plane = "[[object]]\ntype = \"plane\"\nmaterial = \"grid\"\nsegments = [4, 4]\n";
    std::ofstream(dir / "hidden.toml")
        << "name = \"hidden\"\n[camera]\nposition = [0.0, 0.0, 3.0]\ntarget = [0.0, 0.0, 0.0]\nup = [0.0, 1.0, 0.0]\n"
           "fov_y = 50.0\nwidth = 64\nheight = 64\n[[light]]\ntype = \"directional\"\ndirection = [0.25, 0.55, 0.8]\n"
           "[[material]]\nname = \"grid\"\nka = 0.1\nkd = 0.6\nks = 0.3\nshininess = 16.0\n"
           "bump_map = { procedural = \"grid\", size = 64, cells = 8 }\n"
        << plane << "name = \"wall\"\nsize = [3.1, 3.1]\n" << plane
        << "name = \"behind\"\nsize = [8.4, 8.4]\ntranslate = [0.0, 0.0, -1.0]\n";
    const std::string run = "run --scene " + (dir / "hidden.toml").string() + " --out ";
    REQUIRE(run_bumpsim(run + (dir / "off").string(), dir).status == 0);
    REQUIRE(run_bumpsim(run + (dir / "on").string() + " --set raster.hierarchical_depth=true", dir).status == 0);
    const result cyc =
        run_bumpsim(run + (dir / "cycle").string() + " --set raster.hierarchical_depth=true --set sim.timing=cycle", dir);
    INFO(cyc.err);
    REQUIRE(cyc.status == 0);
    CHECK(slurp(dir / "off" / "frame.png") == slurp(dir / "on" / "frame.png"));
    CHECK(slurp(dir / "off" / "frame.png") == slurp(dir / "cycle" / "frame.png"));
    const nlohmann::json off = nlohmann::json::parse(slurp(dir / "off" / "report.json"));
    const nlohmann::json on = nlohmann::json::parse(slurp(dir / "on" / "report.json"));
    const nlohmann::json cycle = nlohmann::json::parse(slurp(dir / "cycle" / "report.json"));
    // off: the report as before the test existed
    CHECK_FALSE(off["configuration"]["raster"].contains("hierarchical_depth"));
    CHECK_FALSE(off["units"]["raster"].contains("tiles_culled"));
    CHECK_FALSE(off["units"]["raster"].contains("fragments_culled"));
    CHECK(at(on, "configuration.raster.hierarchical_depth") == true);
    CHECK(on["legend"]["units.raster.tiles_culled"]["unit"] == "tiles");
    CHECK(on["legend"]["units.raster.fragments_culled"]["unit"] == "fragments");
    // every sample of the plane behind the wall skipped (the wall covers the screen)
    const uint64_t shaded = at(off, "fragments.shaded");
    CHECK(shaded == 64 * 64);
    CHECK(at(on, "units.raster.fragments_culled").get<uint64_t>() == at(off, "fragments.generated").get<uint64_t>() - shaded);
    CHECK(at(on, "fragments.generated") == shaded);
    for (const char* f : {"fragments.shaded", "fragments.depth_updates", "memory.bvf.bytes_read", "ops.table_accesses",
                          "units.vru.items", "memory.depth.bytes_written"})
        CHECK(at(on, f) == at(off, f));
    CHECK(at(on, "frame.cycles").get<uint64_t>() < at(off, "frame.cycles").get<uint64_t>());
    // the cycle-stepped reference sees the same depth tests
    CHECK(at(cycle, "fragments.generated") == at(on, "fragments.generated"));
    CHECK(at(cycle, "units.raster.fragments_culled") == at(on, "units.raster.fragments_culled"));
    const result bad = run_bumpsim(run + (dir / "bad").string() + " --set raster.hierarchical_depth=sometimes", dir);
    CHECK(bad.status == 2);
    CHECK(bad.err.find("raster.hierarchical_depth") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "bad" / "report.json"));
}
