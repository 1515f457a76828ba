#include "testbench/sweep/sweep_plot.h"

#include "testbench/sweep/sweep_process.h"
#include "model/errors.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#ifndef BUMPSIM_PLOT_SCRIPT
#define BUMPSIM_PLOT_SCRIPT "traces/analysis/plot_sweep.py"
#endif

namespace bumpsim {
namespace {

std::string from_environment(const char* name, const char* fallback) {
    const char* value = std::getenv(name);
    return value && *value ? value : fallback;
}

}  // namespace

std::vector<std::string> plot_argv(const plot_request& plot, const std::string& out_dir) {
    std::vector<std::string> argv = {from_environment("BUMPSIM_PYTHON", "/usr/bin/python3"),
                                     from_environment("BUMPSIM_PLOT_SCRIPT", BUMPSIM_PLOT_SCRIPT),
                                     out_dir + "/results.csv", "--x", plot.x};
    const std::pair<const char*, const std::string*> optional[] = {{"--y", &plot.y},
                                                                   {"--y2", &plot.y2},
                                                                   {"--group", &plot.group},
                                                                   {"--preset", &plot.preset},
                                                                   {"--title", &plot.title}};
    for (const auto& [option, value] : optional)
        if (!value->empty()) argv.insert(argv.end(), {option, *value});
    argv.insert(argv.end(), {"--out", out_dir + "/" + plot.file});
    return argv;
}

std::size_t run_plots(const std::vector<plot_request>& plots, const std::string& out_dir) {
    std::size_t failed = 0;
    for (const plot_request& plot : plots) {
        const std::string log = out_dir + "/" + plot.file + ".log";
        std::string why;
        try {
            const int status = run_process(plot_argv(plot, out_dir), log, log);
            if (!exited_successfully(status)) why = describe_status(status) + ": " + file_tail(log);
        } catch (const user_error& e) {
            why = e.what();
        }
        if (why.empty()) {
            std::remove(log.c_str());  // kept only to explain a failure
            std::cout << "plot: " << out_dir << "/" << plot.file << "\n";
        } else {
            ++failed;
            std::cerr << "bumpsim: plot " << plot.file << " failed: " << why << "\n";
        }
    }
    return failed;
}

}  // namespace bumpsim
