// The trace files of `bumpsim run` (docs/traces.md): --vcd FILE, --perfetto FILE, --stl DIR.
// All off by default; then no tap is attached and the model pays a null-pointer test per event.
//
//   frame_traces traces(options, header);  // before the pipeline: checks and reserves the files
//   traces.attach(*pipeline);              // before simulate(); reserves the .stl files
//   simulate();
//   traces.write();                        // after a successful frame: every file at once
//
// Each file is written beside its final name and renamed on write() (testbench/config/atomic_file.h);
// when the frame fails, nothing is left behind.
#pragma once

#include "testbench/config/atomic_file.h"
#include "traces/trace_writers.h"
#include "tlm/pipeline.h"
#include "traces/trace_tap.h"
#include "traces/trace_vcd.h"  // write_vcd

#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace bumpsim {

struct trace_options {
    std::string vcd;       // FILE.vcd: waveforms (GTKWave, Surfer)
    std::string perfetto;  // FILE.json: trace events (ui.perfetto.dev)
    std::string stl;       // DIR: <memory>.stl per memory (DRAMSys trace player)
    bool any() const { return !vcd.empty() || !perfetto.empty() || !stl.empty(); }
    // The outputs asked for, for require_distinct_outputs (testbench/config/atomic_file.h).
    std::vector<named_output> outputs() const {
        return {{"--vcd", vcd, ""}, {"--perfetto", perfetto, ""}, {"--stl", stl, ".stl"}};
    }
};

void add_trace_options(CLI::App& cmd, trace_options& o);

class frame_traces {
public:
    // user_error naming the option when a file or directory cannot be created.
    frame_traces(const trace_options& o, trace_header header);
    ~frame_traces();
    frame_traces(const frame_traces&) = delete;
    frame_traces& operator=(const frame_traces&) = delete;

    void attach(pipeline& p);
    void write();

private:
    trace_options options_;
    trace_header header_;
    std::unique_ptr<atomic_output_file> vcd_file_, perfetto_file_;
    std::vector<std::unique_ptr<atomic_output_file>> stl_files_;  // one per memory, in trace_sources order
    trace_recorder recorder_;  // every trace is written from it after the frame
    pipeline* pipeline_ = nullptr;  // attached to
};

}  // namespace bumpsim
