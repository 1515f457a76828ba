#include "testbench/trace_outputs.h"

#include "testbench/frame_run.h"
#include "model/errors.h"

#include <CLI/CLI.hpp>


namespace bumpsim {

void add_trace_options(CLI::App& cmd, trace_options& o) {
    cmd.add_option("--vcd", o.vcd, "write VCD waveforms of the units and memories to FILE (docs/traces.md)")
        ->type_name("FILE");
    cmd.add_option("--perfetto", o.perfetto,
                   "write Chrome/Perfetto trace-event JSON to FILE (ui.perfetto.dev; docs/traces.md)")
        ->type_name("FILE");
    cmd.add_option("--stl", o.stl,
                   "write DRAMSys .stl memory traces, DIR/<memory>.stl per memory (docs/traces.md)")
        ->type_name("DIR");
}

frame_traces::frame_traces(const trace_options& o, trace_header header) : options_(o), header_(std::move(header)) {
    if (!o.vcd.empty()) vcd_file_ = std::make_unique<atomic_output_file>(o.vcd);
    if (!o.perfetto.empty()) perfetto_file_ = std::make_unique<atomic_output_file>(o.perfetto);
    if (!o.stl.empty()) make_output_dir(o.stl, "--stl");
}

frame_traces::~frame_traces() = default;

void frame_traces::attach(pipeline& p) {
    if (!options_.any()) return;  // tracing off: no tap at all
    if (!options_.stl.empty())
        for (const std::string& m : p.trace_sources().memories)
            stl_files_.push_back(std::make_unique<atomic_output_file>(options_.stl + "/" + m + ".stl"));
    pipeline_ = &p;
    p.attach(&recorder_);
}

void frame_traces::write() {
    if (pipeline_) pipeline_->end_trace();
    if (vcd_file_) {
        write_vcd(vcd_file_->stream(), recorder_, header_);
        vcd_file_->commit();
    }
    if (perfetto_file_) {
        write_perfetto_json(perfetto_file_->stream(), recorder_, header_);
        perfetto_file_->commit();
    }
    for (int m = 0; m < static_cast<int>(stl_files_.size()); ++m) {
        write_stl(stl_files_[m]->stream(), recorder_, m, header_);
        stl_files_[m]->commit();
    }
}

}  // namespace bumpsim
