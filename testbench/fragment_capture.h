// The per-fragment outputs of a rendering command (run, replay): `--fragments-csv FILE`
// (with `--fragments-rect X0,Y0,X1,Y1`, traces/fragment_csv.h) and `--record-fragments FILE`
// (traces/fragment_record.h). Everything is checked and the files' temporary copies opened
// when the capture is made, before the first SystemC object; the files appear on commit(),
// after a complete frame (atomic_file.h), and not at all otherwise. docs/replay.md.
#pragma once

#include "model/render/fragment_source.h"
#include "traces/fragment_csv.h"
#include "traces/fragment_record.h"
#include "testbench/config/parameters.h"
#include "testbench/config/atomic_file.h"
#include "tlm/pipeline.h"

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

struct fragment_capture_options {
    std::string csv;     // --fragments-csv FILE ("" = none)
    std::string rect;    // --fragments-rect X0,Y0,X1,Y1 ("" = central_rect)
    std::string record;  // --record-fragments FILE ("" = none)
    // The outputs asked for, for require_distinct_outputs (testbench/config/atomic_file.h).
    std::vector<named_output> outputs() const {
        return {{"--fragments-csv", csv, ""}, {"--record-fragments", record, ""}};
    }
};
void add_fragment_capture_options(CLI::App& cmd, fragment_capture_options& o);

class fragment_capture {
public:
    // `scene_arg`: the --scene argument the record names; `params`: the effective
    // configuration the record carries.
    fragment_capture(const fragment_capture_options& o, const scene_data& scene, const pipeline_config& config,
                     const parameters& params, const std::string& scene_arg);

    // The pipeline with the CSV's tap and the recorder around its fragment source (`source`
    // null: the raster core).
    std::unique_ptr<pipeline> make_pipeline(const scene_data& scene, const pipeline_config& config,
                                            std::unique_ptr<fragment_source> source = nullptr);
    // After the frame: writes the files; one "wrote ..." line each to `log`.
    void commit(const pipeline& p, std::ostream& log);

private:
    std::unique_ptr<fragment_csv> csv_;
    std::unique_ptr<fragment_record_writer> record_;
};

}  // namespace bumpsim
