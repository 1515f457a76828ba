// A stand-in for `bumpsim run` in the sweep tests: same command line, tiny outputs, figures
// that follow from the settings, and failures on request. Writes DIR/frame.png (4x4 RGBA, gray
// level `fake.level`, alpha 255) and DIR/report.json (atomically, as `bumpsim run` does).
//   --set fake.level=N     gray level 0..255 (default 128); out of range: exit 2, like run
//   --set fake.cycles=N    frame.cycles (default 1000 + 7 * level)
//   --set fake.fail=exit|signal|noreport|hang   exit 3 / SIGSEGV / exit 0 without report.json /
//                          write DIR/pid.txt and sleep 60 s (a hung worker)
// Any other --set key is accepted and listed in the report's configuration.
// The PNG is written by hand (stored deflate blocks), not through OpenImageIO: a binary linked
// with OpenImageIO loads ~260 shared libraries at start, which would dominate the tests' time.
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

namespace {

uint32_t crc32(const std::string& bytes) {
    uint32_t crc = 0xffffffffu;
    for (const char c : bytes) {
        crc ^= static_cast<unsigned char>(c);
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string big_endian(uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
            static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
    return big_endian(static_cast<uint32_t>(data.size())) + type + data +
           big_endian(crc32(type + data));
}

// An 8-bit RGBA PNG of one gray level, alpha 255; small enough for one stored deflate block.
bool write_png(const std::string& path, int size, unsigned char level) {
    std::string raw;
    for (int y = 0; y < size; ++y) {
        raw += '\0';  // filter: none
        for (int x = 0; x < size; ++x)
            raw += std::string{char(level), char(level), char(level), char(255)};
    }
    uint32_t a = 1, b = 0;
    for (const char c : raw) {
        a = (a + static_cast<unsigned char>(c)) % 65521;
        b = (b + a) % 65521;
    }
    const auto n = static_cast<uint16_t>(raw.size());
    std::string zlib = {char(0x78),
                        char(0x01),
                        char(1),
                        char(n & 0xff),
                        char(n >> 8),
                        char(~n & 0xff),
                        char((~n >> 8) & 0xff)};
    zlib += raw + big_endian((b << 16) | a);
    const std::string header = big_endian(size) + big_endian(size) +
                               std::string{char(8), char(6), char(0), char(0), char(0)};
    std::ofstream out(path, std::ios::binary);
    out << "\x89PNG\r\n\x1a\n" << chunk("IHDR", header) << chunk("IDAT", zlib) << chunk("IEND", "");
    return static_cast<bool>(out);
}

}  // namespace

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
    if (!write_png(out + "/frame.png", size, static_cast<unsigned char>(level))) {
        std::cerr << "fake_worker: cannot write frame.png\n";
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
