// bumpsim: a SystemC/TLM-2.0 architecture model of the angular bump-mapping pipeline.
#include "testbench/commands.h"
#include "testbench/scene/image_codec.h"
#include "model/errors.h"
#include "testbench/sweep/sweep_process.h"

#include <malloc.h>

#include <iostream>

namespace {

// The whole command line, also called in sweep workers forked from `bumpsim sweep`.
int bumpsim_main(int argc, char** argv) {
    using namespace bumpsim;
    CLI::App app{"bumpsim: architecture model of the angular (polar) bump-mapping pipeline"};
    app.require_subcommand(0, 1);
    command_runner run;
    add_eval_command(app, run);
    add_rotate_command(app, run);
    add_shade_command(app, run);
    add_tables_command(app, run);
    add_sweep_command(app, run);
    add_sweep_merge_command(app, run);
    add_run_command(app, run);
    add_config_command(app, run);
    add_replay_command(app, run);
    add_compare_command(app, run);
    add_cost_command(app, run);
    add_bench_command(app, run);
    add_stress_command(app, run);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return exit_user_error;
    }
    try {
        return run ? run() : run_default_job();
    } catch (const user_error& e) {
        std::cerr << "bumpsim: " << e.what() << "\n";
        return exit_user_error;
    } catch (const std::exception& e) {  // model_bug and anything unexpected: not the user's
        std::cerr << "bumpsim: INTERNAL ERROR (a bug in the model, please report): " << e.what()
                  << "\n";
        return exit_model_bug;
    }
}

// Loaded once in a sweep before its first worker is forked, so that no point pays for it.
void load_image_module() { bumpsim::image_codec_module(); }

}  // namespace

int main(int argc, char** argv) {
    // glibc's malloc keeps freed blocks below 32 MiB in the process for the next allocation
    // instead of unmapping them: a run frees its scene's intermediate maps (megabytes) just
    // before it allocates its memories and buffers, and on this kind of virtual machine each
    // page touched for the first time costs about 10 us (a 512^2 run: about 450 of its 2,700
    // page faults; README, "Skipped work"). Larger blocks (a 4096^2 frame's memories) are still
    // mapped and unmapped on their own.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    bumpsim::set_in_process_main(bumpsim_main, load_image_module);
    return bumpsim_main(argc, argv);
}
