// `bumpsim eval`: the unit-level error tables; also what `bumpsim` alone runs.
#include "testbench/config/atomic_file.h"
#include "testbench/commands.h"
#include "testbench/unit/eval_report.h"

#include <charconv>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

namespace bumpsim {

namespace {

// "" when `text` is a decimal integer in [0, 2^64 - 1], else why not.
std::string unsigned_64_text(const std::string& text) {
    uint64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc{} || end != text.data() + text.size())
        return "'" + text + "' is not an integer in [0, 18446744073709551615]";
    return "";
}

struct eval_options {
    eval_settings settings;
    std::string json_path;
};

int run_eval(const eval_options& o) {
    const eval_settings& s = o.settings;
    std::string command = "bumpsim eval --samples " + std::to_string(s.samples) + " --seed " +
                          std::to_string(s.seed);
    if (s.timing) command += " --timing";
    // Open the JSON file first: a bad path fails before the work, not after it.
    std::unique_ptr<atomic_output_file> json;
    if (!o.json_path.empty()) json = std::make_unique<atomic_output_file>(o.json_path);

    const std::vector<eval_block> blocks = evaluate_units(s);
    print_eval_report(std::cout, command, s, blocks);
    if (json) {
        json->stream() << eval_report_json(command, s, blocks).dump(2) << "\n";
        json->commit();
        std::cout << "JSON: " << o.json_path << "\n";
    }
    return 0;
}

}  // namespace

void add_eval_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<eval_options>();
    CLI::App* cmd = app.add_subcommand(
        "eval",
        "Unit-level evaluation: the error of each rotation and illumination algorithm against "
        "the double-precision reference, in float mode and with 8-, 10- and 12-bit tables "
        "(the main job; `bumpsim` alone runs it with the defaults).");
    cmd->add_option("--samples", o->settings.samples, "input samples per table block")
        ->check(CLI::Range(uint64_t{1}, uint64_t{100000000}))
        ->capture_default_str();
    cmd->add_option("--seed", o->settings.seed, "seed of the input generator, 0 .. 2^64 - 1")
        ->check(unsigned_64_text)  // before CLI11 converts: it would wrap -1 and clamp 2^64
        ->capture_default_str();
    cmd->add_option("--json", o->json_path, "also write every figure as JSON to this file");
    cmd->add_flag("--timing", o->settings.timing,
                  "add host nanoseconds per call (not deterministic; off by default)");
    cmd->callback([&run, o] { run = [o] { return run_eval(*o); }; });
}

int run_default_job() { return run_eval({}); }

}  // namespace bumpsim
