#include "sweep_test_support.h"

#include "testbench/sweep/sweep_spec.h"

namespace bumpsim::test {

sweep_summary sweep_with_fake(const std::string& spec_path, const std::string& out_dir, shard part,
                              unsigned jobs) {
    sweep_options options;
    options.spec_path = spec_path;
    options.out_dir = out_dir;
    options.jobs = jobs;
    options.part = part;
    options.worker = FAKE_WORKER;
    options.progress = false;
    return run_sweep(options);
}

std::string csv_without_host(const std::string& csv_path) {
    // The host columns are the last ones (sweep_results.h); no test value holds a comma.
    std::string out;
    const std::size_t host_columns = host_figures().size();
    for (const std::string& line : lines_of(read_file(csv_path))) {
        std::string kept = line;
        for (std::size_t i = 0; i < host_columns; ++i) kept = kept.substr(0, kept.rfind(','));
        out += kept + "\n";
    }
    return out;
}

}  // namespace bumpsim::test
