// One frame through the SystemC pipeline, as every rendering command does it (run, compare,
// replay): build, simulate, add the host figures, write the image and the report. The pieces
// are separate so that a command can put several pipelines in one simulation (SystemC
// elaborates once per process).
#pragma once

#include "model/surface/image.h"
#include "testbench/config/atomic_file.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

// Create `dir` (and parents); user_error naming `option` when that fails.
void make_output_dir(const std::string& dir, const std::string& option = "--out");

// The pipeline's configuration in one line for a summary's title: "VRU paper, IU paper, <numeric>;
// nearest polar texels, no cache; 200 MHz".
std::string describe_pipeline(const pipeline_config& c);

// The framebuffer as an 8-bit RGB image.
image8 rgb_image(const pipeline& p);

// Host figures under host.*: seconds, elaboration_seconds, fragments_per_second (not
// deterministic; the report marks them so).
void add_host_stats(pipeline& p, double elaboration_seconds, double simulation_seconds);

// One frame: `build` makes the pipeline (elaboration), `before_start` may attach taps to it,
// then the simulation runs to the end of the frame and the host figures are added. Throws
// model_bug when the pipeline stops before the end of its frame (a model bug). On a
// terminal, a frame that takes over a second shows its progress labelled `progress_label`
// (testbench/frame_progress.h).
std::unique_ptr<pipeline> simulate_frame(const std::function<std::unique_ptr<pipeline>()>& build,
                                         const std::function<void(pipeline&)>& before_start = nullptr,
                                         const std::string& progress_label = "run");

// Throws user_error when two outputs of a frame would be one file: DIR/frame.png and
// DIR/report.json (`out_dir`, option --out) and the `others` (trace and capture files).
void require_distinct_frame_outputs(const std::string& out_dir, const std::vector<std::vector<named_output>>& others);

// DIR/frame.png (or `png_name`) and DIR/report.json, the report written last (atomic): its
// presence means a complete run.
struct run_outputs {
    std::string png, json;
};
run_outputs write_run_outputs(const std::string& dir, const pipeline& p, const std::string& scene_label,
                              const nlohmann::json& configuration, const std::string& png_name = "frame.png",
                              const std::string& json_name = "report.json");

class fragment_capture;
class frame_traces;
// The end of a one-pipeline command (run, replay): the per-fragment files and the trace files,
// then write_run_outputs, and on stdout the summary under `title` and the files written.
void finish_frame(const std::string& dir, const pipeline& p, fragment_capture& capture, frame_traces& traces,
                  const std::string& scene_label, const nlohmann::json& configuration, const std::string& title);

}  // namespace bumpsim
