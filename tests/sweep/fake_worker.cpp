// A stand-in for `bumpsim run` in the sweep tests: same command line, tiny outputs, figures
// that follow from the settings, and failures on request. Writes DIR/frame.png (4x4 RGBA, gray
// level `fake.level`, alpha 255) and DIR/report.json (atomically, as `bumpsim run` does).
//   --set fake.level=N     gray level 0..255 (default 128); out of range: exit 2, like run
//   --set fake.cycles=N    frame.cycles (default 1000 + 7 * level)
//   --set fake.fail=exit|signal|noreport|hang   exit 3 / SIGSEGV / exit 0 without report.json /
//                          write DIR/pid.txt and sleep 60 s (a hung worker)
// Any other --set key is accepted and listed in the report's configuration.
// The PNG goes through bumpsim's own libpng writer (testbench/scene/png_writer.h), not through
// OpenImageIO, whose ~260 shared libraries would dominate the tests' time.
#include "testbench/scene/png_writer.h"

#include <nlohmann/json.hpp>
#include <unistd.h>
#include <thread>

#include <sys/resource.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] != "run") {
        std::cerr << "fake_worker: expected `run`\n";
        return 2;
    }
    std::string scene, config, out;
    std::map<std::string, std::string> sets;
    for (std::size_t i = 1; i + 1 < args.size(); i += 2) {
        if (args[i] == "--scene")
            scene = args[i + 1];
        else if (args[i] == "--config")
            config = args[i + 1];
        else if (args[i] == "--out")
            out = args[i + 1];
        else if (args[i] == "--set") {
            const auto eq = args[i + 1].find('=');
            sets[args[i + 1].substr(0, eq)] = args[i + 1].substr(eq + 1);
        } else {
            std::cerr << "fake_worker: unknown option " << args[i] << "\n";
            return 2;
        }
    }
    if (out.empty()) {
        std::cerr << "fake_worker: --out is required\n";
        return 2;
    }
    const std::string fail = sets.count("fake.fail") ? sets["fake.fail"] : "";
    std::cout << "fake_worker: rendering into " << out << "\n";
    if (fail == "exit") {
        std::cerr << "fake_worker: some progress\nfake_worker: failing as asked\n";
        return 3;
    }
    if (fail == "hang") {
        std::ofstream(out + "/pid.txt") << ::getpid() << "\n";
        std::this_thread::sleep_for(std::chrono::seconds(60));
        return 0;
    }
    if (fail == "signal") {
        const rlimit no_core{0, 0};
        setrlimit(RLIMIT_CORE, &no_core);
        std::cerr << "fake_worker: about to crash\n";
        std::signal(SIGSEGV, SIG_DFL);  // killed by the signal even where a sanitizer handles it
        std::raise(SIGSEGV);
    }
    const long level = sets.count("fake.level") ? std::stol(sets["fake.level"]) : 128;
    if (level < 0 || level > 255) {
        std::cerr << "bumpsim: --set fake.level=" << sets["fake.level"]
                  << ": out of range [0, 255]\n";
        return 2;
    }
    if (fail == "noreport") return 0;

    const int size = 4;
    bumpsim::image8 frame(size, size, 4, static_cast<uint8_t>(level));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) frame.at(x, y, 3) = 255;
    const std::string why = bumpsim::write_png(out + "/frame.png", frame);
    if (!why.empty()) {
        std::cerr << "fake_worker: cannot write frame.png: " << why << "\n";
        return 1;
    }

    const long cycles =
        sets.count("fake.cycles") ? std::stol(sets["fake.cycles"]) : 1000 + 7 * level;
    nlohmann::json report;
    report["frame"] = {{"width", size}, {"height", size}, {"cycles", cycles}};
    report["throughput"]["fragments_per_cycle"] = 16.0 / static_cast<double>(cycles);
    report["bandwidth"] = {{"bytes_per_fragment", 4.5}, {"gbytes_per_second", 0.1 * level}};
    report["ops"]["table_accesses"] = 9 * 16;
    report["configuration"] = {{"scene", scene}, {"config", config}, {"sets", sets}};
    const auto now = std::chrono::steady_clock::now();
    report["host"]["seconds"] =  // not deterministic, on purpose
        std::chrono::duration<double>(now - start).count() +
        static_cast<double>(now.time_since_epoch().count() % 1000003) * 1e-9;
    {
        std::ofstream file(out + "/report.json.tmp");
        file << report.dump(2) << "\n";
    }
    return std::rename((out + "/report.json.tmp").c_str(), (out + "/report.json").c_str()) ? 1 : 0;
}
