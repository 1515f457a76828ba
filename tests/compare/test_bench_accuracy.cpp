// `bumpsim bench accuracy` end to end: its CSV holds the figures `compare --decompose` gives for
// the same frames (the pairs are one table, testbench/error_decomposition.h; the bare loop renders
// the pipeline's images), float rows have no quantisation error, bad input fails before work.
#include "tests/support/child_process.h"
#include "tests/support/scratch_files.h"

#include <nlohmann/json.hpp>

#undef CHECK
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace bumpsim;
namespace fs = std::filesystem;

namespace {

test::command_result bumpsim_cli(const std::string& args, const test::scratch_dir& dir) {
    return test::run_command_line(std::string(BUMPSIM_EXE) + " " + args, dir.path());
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    return cells;
}

using csv_row = std::map<std::string, std::string>;

std::vector<csv_row> read_csv(const std::string& path) {
    std::stringstream in(test::read_text(path));
    std::string line;
    REQUIRE(std::getline(in, line));
    const std::vector<std::string> header = split(line);
    std::vector<csv_row> rows;
    while (std::getline(in, line)) {
        const std::vector<std::string> cells = split(line);
        REQUIRE(cells.size() == header.size());
        csv_row r;
        for (size_t i = 0; i < header.size(); ++i) r[header[i]] = cells[i];
        rows.push_back(r);
    }
    return rows;
}

const csv_row& row_of(const std::vector<csv_row>& rows, const std::string& design, const std::string& width) {
    for (const csv_row& r : rows)
        if (r.at("design") == design && r.at("width") == width) return r;
    FAIL("no row " << design << " " << width);
    return rows.front();
}

}  // namespace

TEST_CASE("bench accuracy: the CSV's error parts are compare --decompose's", "[bench][accuracy]") {
    const test::scratch_dir dir;
    const std::string csv = dir / "accuracy.csv";
    const test::command_result r =
        bumpsim_cli("bench accuracy --designs exact-angular --widths 8,10 --scenes fig12a --size 64 --csv " + csv, dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::vector<csv_row> rows = read_csv(csv);
    REQUIRE(rows.size() == 3);  // float, 8, 10
    const csv_row& bit = row_of(rows, "exact-angular", "10");
    CHECK(bit.at("pixels") == "4096");
    CHECK(std::stod(bit.at("multiplies_per_fragment")) == 12.0);  // 5 per rotation, L and H, 2 in the IU
    CHECK(std::stod(bit.at("seconds_per_frame")) > 0.0);

    const std::string out = dir / "decompose";
    const test::command_result d = bumpsim_cli("compare --decompose --scene fig12a --a exact-angular --set "
                                               "frame.width=64 --set frame.height=64 --out " + out, dir);
    INFO(d.err);
    REQUIRE(d.status == 0);
    const nlohmann::json c = nlohmann::json::parse(test::read_text(out + "/compare.json"));
    for (const char* part : {"total", "interpolation", "algorithm", "quantisation"}) {
        INFO(part);
        const nlohmann::json& j = c["parts"][part];
        const std::string p = part;
        CHECK(std::stod(bit.at(p + "_psnr_db")) == Approx(j["psnr_db"].get<double>()));
        CHECK(std::stod(bit.at(p + "_mean")) == Approx(j["mean_error"].get<double>()));
        CHECK(std::stoi(bit.at(p + "_p99_9")) == j["p99_9_error"].get<int>());
        CHECK(std::stoi(bit.at(p + "_max")) == j["max_error"].get<int>());
        CHECK(std::stod(bit.at(p + "_within_1")) == Approx(j["within_1_level"].get<double>()));
    }
    // Float mode: no quantisation error; its algorithm part is the bit-accurate rows' too.
    const csv_row& fl = row_of(rows, "exact-angular", "float");
    CHECK(fl.at("quantisation_psnr_db").empty());
    CHECK(fl.at("quantisation_max") == "0");
    CHECK(fl.at("algorithm_mean") == bit.at("algorithm_mean"));
    // Narrower tables, more quantisation error.
    CHECK(std::stod(row_of(rows, "exact-angular", "8").at("quantisation_mean")) > std::stod(bit.at("quantisation_mean")));
}

TEST_CASE("bench accuracy: angular-xyz at 10-bit tables beats exact-angular with 2 multipliers fewer per vector",
          "[bench][accuracy]") {
    const test::scratch_dir dir;
    const std::string csv = dir / "accuracy.csv";
    const test::command_result r = bumpsim_cli(
        "bench accuracy --designs exact-angular,angular-xyz --widths 10 --scenes fig11a --size 128 --csv " + csv, dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::vector<csv_row> rows = read_csv(csv);
    const csv_row& xyz = row_of(rows, "angular-xyz", "10");
    const csv_row& exact = row_of(rows, "exact-angular", "10");
    CHECK(std::stod(xyz.at("multiplies_per_fragment")) == 10.0);  // the paper's 8 + 2
    CHECK(std::stod(xyz.at("shading_within_1")) >= 0.999);
    CHECK(std::stoi(xyz.at("shading_max")) < std::stoi(exact.at("shading_max")));
    CHECK(std::stod(xyz.at("shading_mean")) < std::stod(exact.at("shading_mean")));
}

TEST_CASE("bench accuracy: bad input fails with status 2 before any work and writes no CSV", "[bench][accuracy]") {
    const test::scratch_dir dir;
    const std::string csv = dir / "never.csv";
    const std::pair<std::string, std::string> cases[] = {
        {"--designs nosuch", "--designs: unknown preset 'nosuch'"},
        {"--widths 3", "--widths: '3' is not a table width"},
        {"--widths 10,x", "'x' is not a table width"},
        {"--scenes nosuch.toml", "nosuch.toml"},
    };
    for (const auto& [args, message] : cases) {
        INFO(args);
        const test::command_result r = bumpsim_cli("bench accuracy --size 16 " + args + " --csv " + csv, dir);
        CHECK(r.status == 2);
        CHECK(r.err.find(message) != std::string::npos);
        CHECK(!fs::exists(csv));
    }
    const test::command_result r =
        bumpsim_cli("bench accuracy --size 16 --designs paper --scenes fig11a --csv " + (dir / "no/such/dir.csv"), dir);
    CHECK(r.status == 2);
}
