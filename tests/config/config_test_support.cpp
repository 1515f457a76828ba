#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "tests/config/config_test_support.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

namespace bumpsim::test {

parameters example_parameters() {
    const double unbounded = std::numeric_limits<double>::infinity();
    const int64_t int_max = std::numeric_limits<int64_t>::max();
    parameters p;
    p.declare_int("vru.latency", 4, "cycles", "pipeline latency of the rotation unit", 0, 1000);
    p.declare_int("vru.lanes", 1, "", "parallel lanes of the rotation unit", 1, 64);
    p.declare_choice("vru.algorithm", "paper", {"paper", "exact-angular", "cartesian", "reference"},
                     "vector rotation algorithm");
    p.declare_real("clock.frequency", 500.0, "MHz", "clock frequency", 1.0, 10000.0);
    p.declare_real("bvf.bytes_per_cycle", 16.0, "bytes/cycle", "bump map memory bandwidth", 0.001,
                   unbounded);
    p.declare_int("bvf.cache.size", 4096, "bytes", "texel cache capacity", 0, int_max);
    p.declare_int("bvf.latency", 20, "cycles", "bump map memory latency", 0, 100000);
    p.declare_bool("bvf.cache.enabled", true, "use the texel cache");  // after bvf.latency
    p.declare_int("tables.entry_bits", 8, "bits", "width of a table entry", 4, 16);
    p.declare_real("material.ks", 0.5, "", "specular coefficient", 0.0, 1.0);
    p.declare_string("scene.bump_map", "", "bump map image file (empty: procedural)");
    p.declare_int("quantum", 1000, "cycles", "temporal decoupling quantum", 1, int_max);
    p.declare_int("vru.interval", 1, "cycles", "initiation interval of the rotation unit", 1, 1000);
    return p;
}

namespace {
std::string unique_path(const std::string& suffix) {
    static int counter = 0;
    const auto dir = std::filesystem::temp_directory_path();
    return (dir / ("bumpsim_config_test_" + std::to_string(::getpid()) + "_" +
                   std::to_string(counter++) + suffix))
        .string();
}
}  // namespace

temp_file::temp_file(const std::string& text, const std::string& suffix)
    : path_(unique_path(suffix)) {
    std::ofstream out(path_, std::ios::binary);
    out << text;
    REQUIRE(out.good());
}

temp_file::~temp_file() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
}

}  // namespace bumpsim::test
