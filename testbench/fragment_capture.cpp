#include "testbench/fragment_capture.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <utility>

namespace bumpsim {

void add_fragment_capture_options(CLI::App& cmd, fragment_capture_options& o) {
    CLI::Option* csv = cmd.add_option("--fragments-csv", o.csv,
                                      "write per-fragment records of --fragments-rect (pipeline and reference "
                                      "values, errors; angles in degrees) to FILE (docs/replay.md)");
    cmd.add_option("--fragments-rect", o.rect,
                   "X0,Y0,X1,Y1: inclusive pixel corners of --fragments-csv's rectangle (default: the central "
                   "16 x 16 pixels)")
        ->needs(csv);
    cmd.add_option("--record-fragments", o.record,
                   "save the rasterizer's fragment stream to FILE, for `bumpsim replay FILE` (docs/replay.md)");
}

fragment_capture::fragment_capture(const fragment_capture_options& o, const scene_data& scene,
                                   const pipeline_config& config, const parameters& params,
                                   const std::string& scene_arg) {
    if (!o.csv.empty()) {
        const pixel_rect rect = o.rect.empty() ? central_rect(scene.width, scene.height)
                                               : parse_pixel_rect(o.rect, "--fragments-rect", scene.width, scene.height);
        csv_ = std::make_unique<fragment_csv>(
            o.csv, rect, scene, config,
            std::vector<std::string>{"bumpsim fragments: scene " + scene_arg,
                                     "configuration " + params.effective_json().dump()});
    }
    if (!o.record.empty()) {
        const raster_options& r = config.frame.raster;
        fragment_record_header h;
        h.scene = scene_arg;
        h.scene_hash = scene_fingerprint(scene);
        h.width = static_cast<uint32_t>(scene.width);
        h.height = static_cast<uint32_t>(scene.height);
        h.block_width = static_cast<uint32_t>(r.block_width);
        h.block_height = static_cast<uint32_t>(r.block_height);
        h.light_count = static_cast<uint32_t>(scene.light_count);
        h.object_count = static_cast<uint32_t>(scene.objects.size());
        h.block_count = ((h.width + h.block_width - 1) / h.block_width) * ((h.height + h.block_height - 1) / h.block_height);
        h.configuration = params.to_toml(true);  // the keys set: replay keeps what was default a default
        record_ = std::make_unique<fragment_record_writer>(o.record, h);
    }
}

std::unique_ptr<pipeline> fragment_capture::make_pipeline(const scene_data& scene, const pipeline_config& config,
                                                          std::unique_ptr<fragment_source> source) {
    pipeline_config c = config;
    c.frame.raster.every_field = csv_ || record_;  // the files hold u, v and the twist of every fragment
    if (record_) {
        if (!source) source = make_fragment_source(scene, c);
        source = std::make_unique<recording_source>(std::move(source), *record_);
    }
    auto p = std::make_unique<pipeline>("pipeline", scene, c, std::move(source));
    p->iu.tap = csv_.get();
    return p;
}

void fragment_capture::commit(const pipeline& p, std::ostream& log) {
    if (csv_) {
        csv_->commit();
        log << "wrote " << csv_->path() << " (" << csv_->rows() << " fragments)\n";
    }
    if (record_) {
        record_->commit(p.raster.counts());
        const uint64_t shaded = p.raster.counts().fragments_shaded;
        log << "wrote " << record_->path() << " (" << shaded << " fragments, " << record_->bytes_written()
            << " bytes, " << (shaded ? static_cast<double>(record_->bytes_written()) / shaded : 0.0)
            << " bytes per fragment)\n";
    }
}

}  // namespace bumpsim
