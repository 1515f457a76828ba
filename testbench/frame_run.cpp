#include "testbench/frame_run.h"
#include "model/errors.h"

#include "testbench/config/atomic_file.h"
#include "testbench/frame_progress.h"
#include "testbench/scene/image_files.h"
#include "testbench/fragment_capture.h"
#include "testbench/report.h"
#include "testbench/trace_outputs.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace bumpsim {

void make_output_dir(const std::string& dir, const std::string& option) {
    std::error_code ec;
    // A folder made here and still empty when the run is interrupted goes too (atomic_file.h);
    // kept for the process's life, as its outputs appear in it.
    static std::vector<std::unique_ptr<removed_on_interrupt>> made;
    if (!std::filesystem::exists(dir, ec)) made.push_back(std::make_unique<removed_on_interrupt>(dir));
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw user_error(option + " " + dir + ": cannot create the output directory" +
                         (ec ? ": " + ec.message() : std::string()));
}

std::string describe_pipeline(const pipeline_config& c) {
    std::ostringstream t;
    t << "VRU " << c.frame.shading.rotation << ", IU " << c.frame.shading.illumination << ", "
      << c.frame.shading.numeric.describe() << "; " << sampling_mode_name(c.frame.texture.sampling) << " "
      << texel_format_name(c.frame.texture.normal_format) << " texels, "
      << (c.cache.enabled() ? std::to_string(c.cache.size_bytes) + "-byte cache" : std::string("no cache")) << "; "
      << c.clock_mhz << " MHz";
    if (c.cycle_timing) t << "; cycle-stepped timing";
    return t.str();
}

// The framebuffer's RGBA words as RGB pixels, in place.
static image8_view rgb_view(const pipeline& p) { return {p.width(), p.height(), 3, 4, p.image().data()}; }

image8 rgb_image(const pipeline& p) { return packed(rgb_view(p)); }

void add_host_stats(pipeline& p, double elaboration, double seconds) {
    const uint64_t shaded = p.stats().value("fragments.shaded").count;
    stat_group& host = p.stats().group("host");
    host.add("seconds", stat_unit::seconds, "host wall-clock time of the simulation (sc_start); not deterministic",
             [seconds] { return seconds; });
    host.add("elaboration_seconds", stat_unit::seconds,
             "host time to build the pipeline (tables, maps, binning); not deterministic",
             [elaboration] { return elaboration; });
    host.add("fragments_per_second", stat_unit::fragments_per_second, "fragments.shaded / host.seconds; not deterministic",
             [seconds, shaded] { return seconds > 0 ? shaded / seconds : 0.0; });
    host.add("threads", stat_unit::threads, "host threads that shaded ahead of the timing simulation (host.threads; 1 = none)",
             [threads = p.host_threads()] { return static_cast<uint64_t>(threads); });
    // Where the threads that shade ahead were blocked (all zero with one thread): the same keys
    // for any thread count, so that reports less `host` compare equal.
    const thread_waits w = p.raster.source_waits();
    stat_group& waits = host.group("waits");
    waits.add("sim_thread", stat_unit::waits,
              "times the SystemC thread found its next range not ready, with none left to shade itself, and waited; not deterministic",
              [n = w.consumer_waits] { return n; });
    waits.add("sim_thread_seconds", stat_unit::seconds, "host time the SystemC thread was blocked on them; not deterministic",
              [s = w.consumer_seconds] { return s; });
    waits.add("sim_thread_ranges", stat_unit::ranges, "ranges of blocks the SystemC thread shaded itself instead of waiting; not deterministic",
              [n = w.consumer_ranges] { return n; });
    waits.add("worker_ranges", stat_unit::ranges, "ranges of blocks the workers shaded; not deterministic",
              [n = w.worker_ranges] { return n; });
    waits.add("workers", stat_unit::waits, "times a worker found no free range slot and waited, all workers; not deterministic",
              [n = w.worker_waits] { return n; });
    waits.add("workers_seconds", stat_unit::seconds, "host time the workers were blocked on a slot, summed; not deterministic",
              [s = w.worker_seconds] { return s; });
    waits.add("worker_seconds_max", stat_unit::seconds, "the same, of the most-blocked worker; not deterministic",
              [s = w.worker_seconds_max] { return s; });
    waits.add("sim_thread_cpu_seconds", stat_unit::seconds,
              "CPU time of the SystemC thread from its first block to its last, its own shading included; not deterministic",
              [s = w.consumer_cpu_seconds] { return s; });
    waits.add("workers_cpu_seconds", stat_unit::seconds, "CPU time of the workers, summed; not deterministic",
              [s = w.worker_cpu_seconds] { return s; });
    waits.add("tail_seconds", stat_unit::seconds,
              "host time the SystemC thread took the frame's last ranges alone, after the last worker exited; not deterministic",
              [s = w.tail_seconds] { return s; });
}

std::unique_ptr<pipeline> simulate_frame(const std::function<std::unique_ptr<pipeline>()>& build,
                                         const std::function<void(pipeline&)>& before_start,
                                         const std::string& progress_label) {
    using clock = std::chrono::steady_clock;
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
    const auto t0 = clock::now();
    std::unique_ptr<pipeline> p = build();
    if (before_start) before_start(*p);
    const auto t1 = clock::now();
    {
        const frame_progress progress(progress_label, {p.get()});
        simulate();
    }
    const auto t2 = clock::now();
    if (!p->finished()) throw model_bug("the pipeline stopped before the end of the frame");
    add_host_stats(*p, std::chrono::duration<double>(t1 - t0).count(),
                   std::chrono::duration<double>(t2 - t1).count());
    return p;
}

void require_distinct_frame_outputs(const std::string& out_dir, const std::vector<std::vector<named_output>>& others) {
    std::vector<named_output> all{{"--out", out_dir + "/frame.png", ""}, {"--out", out_dir + "/report.json", ""}};
    for (const auto& group : others) all.insert(all.end(), group.begin(), group.end());
    require_distinct_outputs(all);
}

run_outputs write_run_outputs(const std::string& dir, const pipeline& p, const std::string& scene_label,
                              const nlohmann::json& configuration, const std::string& png_name,
                              const std::string& json_name) {
    run_outputs o{dir + "/" + png_name, dir + "/" + json_name};
    write_image_file(o.png, rgb_view(p));  // rgb_image's pixels, without the copy
    atomic_output_file report(o.json);
    report.stream() << report_json(p.stats(), scene_label, configuration).dump(2) << "\n";
    report.commit();
    return o;
}

void finish_frame(const std::string& dir, const pipeline& p, fragment_capture& capture, frame_traces& traces,
                  const std::string& scene_label, const nlohmann::json& configuration, const std::string& title) {
    capture.commit(p, std::cout);
    traces.write();
    const run_outputs written = write_run_outputs(dir, p, scene_label, configuration);
    print_summary(std::cout, p.stats(), title);
    std::cout << "\nwrote " << written.png << " and " << written.json << "\n";
}

}  // namespace bumpsim
