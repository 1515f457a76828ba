// Per-fragment records of a screen rectangle (`bumpsim run --fragments-csv FILE
// --fragments-rect X0,Y0,X1,Y1`): a fragment tap at the illumination unit's output
// (traces/fragment_tap.h) that writes, for every visible fragment in the rectangle, what the
// rasterizer interpolated, what the pipeline computed from it, and what the reference pipeline
// (rotation and illumination "reference", the map's unquantised texels) computes from the same
// inputs, with the errors between the two. Columns in docs/replay.md; angles in degrees (every
// angle column ends in _deg); one row per pixel, ordered by y then x.
#pragma once

#include "model/rotation.h"
#include "model/render/shading.h"
#include "model/render/texture.h"
#include "testbench/config/atomic_file.h"
#include "traces/fragment_tap.h"
#include "tlm/pipeline_config.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bumpsim {

struct pixel_rect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive corners
    bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// "X0,Y0,X1,Y1" (inclusive pixel corners) inside a width x height frame; user_error naming
// `option` otherwise.
pixel_rect parse_pixel_rect(const std::string& text, const std::string& option, int width, int height);
// The default: the central 16 x 16 pixels (the whole frame when it is smaller).
pixel_rect central_rect(int width, int height);

// The CSV's column names for a scene with `light_count` lights.
std::vector<std::string> fragment_csv_columns(int light_count);

// The values of one fragment's row, in fragment_csv_columns() order: the shaded fragment `f`
// (as the illumination unit left it) with the pipeline's N'.L' and N'.H' recomputed by
// `illumination` (an instance of the configured algorithm for f's material) and the reference
// values computed by `reference_rotation` and `reference_illumination`. `bump_map`: the
// object's map (null: none), sampled at the same taps as the pipeline but unquantised.
struct fragment_row_inputs {
    illumination_algorithm* illumination = nullptr;
    rotation_algorithm* reference_rotation = nullptr;
    illumination_algorithm* reference_illumination = nullptr;
    const normal_map* bump_map = nullptr;
    const texture_options* texture = nullptr;
    int light_count = 1;
};
std::vector<double> fragment_row(const fragment& f, const fragment_row_inputs& in);

class fragment_csv : public fragment_tap {
public:
    // Opens the output's temporary file (user_error naming `path`). `comment`: lines written
    // before the header, each prefixed with "# " (the run's scene and configuration).
    fragment_csv(const std::string& path, const pixel_rect& rect, const scene_data& scene,
                 const pipeline_config& config, const std::vector<std::string>& comment = {});
    void shaded(const fragment_batch& batch) override;
    // Writes the rows (sorted by y, then x) and renames the file into place.
    void commit();
    size_t rows() const { return rows_.size(); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::vector<std::string> comment_;
    pixel_rect rect_;
    const scene_data& scene_;
    texture_options texture_;
    // Separate instances: the pipeline's own must keep their counts for the report.
    illumination_bank illumination_, reference_illumination_;
    std::unique_ptr<rotation_algorithm> reference_rotation_;
    std::vector<std::pair<uint32_t, std::vector<double>>> rows_;  // (y << 16 | x, values)
    atomic_output_file file_;
};

}  // namespace bumpsim
