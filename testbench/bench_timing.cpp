// `bumpsim bench timing`: the LT timing model against the cycle-stepped reference
// (tlm/cycle_reference.h), on demand (host times are not deterministic). The seven built-in
// scenes at a small frame size x a sampled grid of memory latency, outstanding limit,
// request-queue depth, FIFO depth, VRU lanes, bandwidth and texel cache (with its miss
// queue): frame cycles of each model, the error in percent (max, mean) and the host time of
// each; then the what-if of docs/pipeline.md (plane:
// frame cycles against the bump memory's latency for several outstanding limits), which
// traces/analysis/plot_timing_whatif.py draws. `--json FILE` writes every figure.
//
// Host time: the CPU time of the simulating thread (the machine is shared), per frame. Every
// LT pipeline is built before one sc_start() (SystemC elaborates once per process) with a
// quantum longer than any frame, so that each one's rasterizer thread runs its whole frame
// without yielding (the quantum changes no result) and a fragment source wrapped around its
// own (timed_source) times that frame alone. Each grid point runs twice in LT: whole (the
// raster core, sampling, rotation, shading in the units) and timing only (the same frame
// shaded before the simulation, model/render/preshaded_source.h: the units only time and
// count); the reference's time is split into extracting its workload (the raster core, the
// texel addresses and cache tags) and stepping it. The fair speed comparison is LT timing
// only against the reference's stepping. Then the cost of back-pressure: LT with the bounded
// defaults against LT with every FIFO depth, outstanding limit and queue depth 0 (unbounded),
// per scene, the least of several repeats, host time per fragment.
#include "testbench/bench_support.h"
#include "testbench/commands.h"
#include "model/errors.h"
#include "model/render/preshaded_source.h"
#include "testbench/config/atomic_file.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/scene/scene_catalog.h"
#include "tlm/cycle_reference.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bumpsim {

namespace {

struct timing_bench_options {
    int size = 64;        // frame edge, pixels
    int points = 12;      // grid points per scene
    int repeats = 5;      // runs of each back-pressure configuration per scene
    std::string json;     // "" = none
};

// CPU seconds of the calling thread (a SystemC thread runs on it while it does not yield).
double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A pipeline's fragment source that times its frame: from the rasterizer's first request for
// a block to the request that finds no more (everything of the frame in between, in every
// unit, runs on the rasterizer's thread: the units are called through their sockets).
class timed_source final : public fragment_source {
public:
    explicit timed_source(std::unique_ptr<fragment_source> inner) : inner_(std::move(inner)) {}
    bool next_block(int& index, raster_block& region) override {
        if (!started_) {
            started_ = true;
            start_ = thread_cpu_seconds();
        }
        const bool more = inner_->next_block(index, region);
        if (!more && seconds_ < 0) seconds_ = thread_cpu_seconds() - start_;
        return more;
    }
    block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out) override {
        const block_result r = inner_->process_block(index, depth, out);
        fragments_ += out.size();
        return r;
    }
    block_result process_block_timing(int index, uint32_t* depth, std::vector<fragment_timing>& out) override {
        const block_result r = inner_->process_block_timing(index, depth, out);
        fragments_ += out.size();
        return r;
    }
    const raster_counts& counts() const override { return inner_->counts(); }
    bool shades_ahead() const override { return inner_->shades_ahead(); }
    bool timing_only() const override { return inner_->timing_only(); }
    double seconds() const {
        if (seconds_ < 0) throw model_bug("bench timing: a frame's host time was not measured");
        return seconds_;
    }
    uint64_t fragments() const { return fragments_; }

private:
    std::unique_ptr<fragment_source> inner_;
    bool started_ = false;
    double start_ = 0, seconds_ = -1;
    uint64_t fragments_ = 0;
};

// One LT pipeline and the clock of its frame.
struct lt_run {
    std::unique_ptr<pipeline> model;
    const timed_source* clock = nullptr;
    double seconds() const { return clock->seconds(); }
};

// `timing_only`: the frame shaded before the simulation (preshaded_source), else the
// pipeline's own source (the raster core; the units do the functional work).
lt_run build_lt(const std::string& name, const scene_data& scene, const pipeline_config& config, bool timing_only) {
    auto inner = timing_only ? std::make_unique<preshaded_source>(scene, config.frame, 2)
                             : make_fragment_source(scene, config);
    auto timed = std::make_unique<timed_source>(std::move(inner));
    lt_run r;
    r.clock = timed.get();
    r.model = std::make_unique<pipeline>(name.c_str(), scene, config, std::move(timed));
    return r;
}

struct bench_point {
    bench_point(std::string scene_name, std::vector<std::string> key_values)
        : scene(std::move(scene_name)), sets(std::move(key_values)) {}
    std::string scene;
    std::vector<std::string> sets;  // key=value
    scene_data scene_data_;
    pipeline_config config;
    lt_run lt, lt_timing;  // whole; timing only (grid points)
    cycle_reference_result ref;
    double ref_extract_seconds = 0, ref_step_seconds = 0;
    double ref_seconds() const { return ref_extract_seconds + ref_step_seconds; }
    double error_percent() const {
        const double r = static_cast<double>(ref.frame_cycles);
        return r ? 100.0 * std::fabs(static_cast<double>(lt.model->frame_cycles()) - r) / r : 0.0;
    }
};

double ratio_or_zero(double a, double b) { return b > 0 ? a / b : 0.0; }

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
    return s;
}

void prepare(bench_point& p, int size) {
    parameters params;
    declare_pipeline_parameters(params);
    params.set("frame.width=" + std::to_string(size));
    params.set("frame.height=" + std::to_string(size));
    params.set("numeric.float_mode=true");  // the functional work does not change the timing
    params.set("sim.quantum=1000000000");   // longer than any frame here: no pipeline yields (timed_source)
    for (const std::string& s : p.sets) params.set(s);
    p.config = pipeline_config_from(params);
    p.scene_data_ = resolve_scene(p.scene, params);
}

// Point i of the sampled grid: each axis cycles through its values at its own pace.
std::vector<std::string> grid_point(int i) {
    const int latency[] = {1, 20, 100, 1000};
    const int outstanding[] = {0, 1, 4, 16, 64};
    const int depth[] = {0, 1, 4, 16, 64};
    const int lanes[] = {1, 2, 4};
    const int bandwidth[] = {8, 2};
    const int cache[] = {0, 4096};
    const int queue[] = {0, 1, 4, 16};  // request-queue depth, texel cache miss queue
    const int d = depth[(i * 3) % 5];
    return {"memory.bvf.latency=" + std::to_string(latency[i % 4]),
            "memory.texture.latency=" + std::to_string(latency[(i + 1) % 4]),
            "memory.bvf.max_outstanding=" + std::to_string(outstanding[i % 5]),
            "memory.texture.max_outstanding=" + std::to_string(outstanding[(i + 2) % 5]),
            "hop.raster_bvf.depth=" + std::to_string(d), "hop.bvf_vru.depth=" + std::to_string(d),
            "hop.vru_iu.depth=" + std::to_string(depth[(i * 3 + 1) % 5]),
            "vru.lanes=" + std::to_string(lanes[i % 3]),
            "memory.bvf.bytes_per_cycle=" + std::to_string(bandwidth[(i / 2) % 2]),
            "cache.size=" + std::to_string(cache[(i / 3) % 2]),
            "memory.bvf.queue_depth=" + std::to_string(queue[(i * 3 + 2) % 4]),
            "memory.texture.queue_depth=" + std::to_string(queue[(i + 3) % 4]),
            "cache.miss_queue=" + std::to_string(queue[(i / 2 + 1) % 4]),
            "bvf.sampling=" + std::string(i % 7 < 3 ? "bilinear" : "nearest")};
}

// The back-pressure comparison: every finite resource at 0 (unbounded, as before they existed).
const std::vector<std::string> unbounded_sets = {
    "hop.raster_bvf.depth=0",           "hop.bvf_vru.depth=0",           "hop.vru_iu.depth=0",
    "memory.bvf.max_outstanding=0",     "memory.texture.max_outstanding=0",
    "memory.framebuffer.max_outstanding=0", "memory.depth.max_outstanding=0",
    "memory.bvf.queue_depth=0",         "memory.texture.queue_depth=0",  "cache.miss_queue=0"};

// Per scene: `repeats` runs each of the bounded defaults and of everything unbounded, whole and
// timing only; the least host time of each.
struct backpressure_scene {
    std::string scene;
    // [bounded, unbounded] x [whole, timing only] x repeats
    std::vector<bench_point> runs[2][2];
    uint64_t fragments = 0;
    double least(int bounded, int timing) const {
        double t = -1;
        for (const bench_point& p : runs[bounded][timing]) {
            const double s = (timing ? p.lt_timing : p.lt).seconds();
            t = t < 0 ? s : std::min(t, s);
        }
        return t;
    }
};

int run_timing_bench(const timing_bench_options& o) {
    std::unique_ptr<atomic_output_file> json_out;  // first: a bad path fails before the timing
    if (!o.json.empty()) json_out = std::make_unique<atomic_output_file>(o.json);
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);

    std::vector<bench_point> grid, what_if;
    std::vector<backpressure_scene> bp;
    for (const std::string& scene : scene_names()) {
        if (scene.rfind("fig", 0) != 0) continue;  // the seven figures (plane and sphere are aliases)
        for (int i = 0; i < o.points; ++i) grid.push_back({scene, grid_point(i)});
        backpressure_scene b;
        b.scene = scene;
        for (int bounded = 0; bounded < 2; ++bounded)
            for (int timing = 0; timing < 2; ++timing)
                for (int r = 0; r < o.repeats; ++r)
                    b.runs[bounded][timing].push_back({scene, bounded == 0 ? std::vector<std::string>{} : unbounded_sets});
        bp.push_back(std::move(b));
    }
    const int latencies[] = {1, 10, 20, 50, 100, 200, 500, 1000};
    const int limits[] = {0, 4, 16, 64};
    for (int k : limits)
        for (int l : latencies)
            what_if.push_back({"plane", {"memory.bvf.latency=" + std::to_string(l),
                                         "memory.bvf.max_outstanding=" + std::to_string(k)}});

    const auto t0 = std::chrono::steady_clock::now();
    int n = 0;
    auto name = [&n] { return "p" + std::to_string(n++); };
    for (bench_point& p : grid) {
        prepare(p, o.size);
        p.lt = build_lt(name(), p.scene_data_, p.config, false);
        p.lt_timing = build_lt(name(), p.scene_data_, p.config, true);
    }
    for (bench_point& p : what_if) {
        prepare(p, o.size);
        p.lt = build_lt(name(), p.scene_data_, p.config, false);
    }
    for (backpressure_scene& b : bp)
        for (auto& by_bound : b.runs)
            for (int timing = 0; timing < 2; ++timing)
                for (bench_point& p : by_bound[timing]) {
                    prepare(p, o.size);
                    (timing ? p.lt_timing : p.lt) = build_lt(name(), p.scene_data_, p.config, timing == 1);
                }
    const double lt_elaboration = seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    simulate();
    const double lt_wall = seconds_since(t1);

    auto check = [](const lt_run& r) {
        if (!r.model->finished()) throw model_bug("bench timing: a pipeline did not finish its frame");
        if (r.model->stats().value("units.raster.quantum_syncs").count != 0)
            throw model_bug("bench timing: a frame longer than the quantum (its host time would include others')");
    };
    for (bench_point& p : grid) {
        check(p.lt);
        check(p.lt_timing);
        if (p.lt.model->frame_cycles() != p.lt_timing.model->frame_cycles())
            throw model_bug("bench timing: LT timing only differs from LT whole on " + p.scene + " " + join(p.sets));
    }
    for (bench_point& p : what_if) check(p.lt);
    for (backpressure_scene& b : bp)
        for (int bounded = 0; bounded < 2; ++bounded) {
            const bench_point& first = b.runs[bounded][0].front();
            for (int timing = 0; timing < 2; ++timing)
                for (const bench_point& p : b.runs[bounded][timing]) {
                    const lt_run& r = timing ? p.lt_timing : p.lt;
                    check(r);
                    if (r.model->frame_cycles() != first.lt.model->frame_cycles() ||
                        r.clock->fragments() != first.lt.clock->fragments())
                        throw model_bug("bench timing: repeats of one configuration differ on " + b.scene);
                }
            b.fragments = first.lt.clock->fragments();
        }
    for (auto* set : {&grid, &what_if})
        for (bench_point& p : *set) {
            double t = thread_cpu_seconds();
            cycle_reference_detail::workload w = cycle_reference_detail::extract_workload(p.scene_data_, p.config);
            p.ref_extract_seconds = thread_cpu_seconds() - t;
            t = thread_cpu_seconds();
            p.ref = run_cycle_reference(std::move(w), p.config);
            p.ref_step_seconds = thread_cpu_seconds() - t;
        }

    nlohmann::json j;
    j["frame_size"] = o.size;
    std::printf("LT against the cycle-stepped reference, %d x %d frames, %zu points (%d per scene); host: CPU seconds "
                "of each model's frames (LT whole, LT timing only; the reference: its workload extraction + "
                "its stepping)\n\n",
                o.size, o.size, grid.size(), o.points);
    std::printf("| scene | points | LT = reference | max error %% | mean error %% | LT whole s | LT timing s | "
                "reference s (extract + step) | reference / LT whole | reference step / LT timing |\n"
                "|---|---|---|---|---|---|---|---|---|---|\n");
    struct sums {
        double max_e = 0, sum_e = 0, lt = 0, lt_timing = 0, ref_extract = 0, ref_step = 0;
        size_t exact = 0, points = 0;
    };
    auto print_row = [](const std::string& label, const sums& t) {
        std::printf("| %s | %zu | %zu | %.3f | %.3f | %.4f | %.4f | %.4f (%.4f + %.4f) | %.1fx | %.1fx |\n",
                    label.c_str(), t.points, t.exact, t.max_e, t.points ? t.sum_e / static_cast<double>(t.points) : 0.0,
                    t.lt, t.lt_timing, t.ref_extract + t.ref_step, t.ref_extract, t.ref_step,
                    ratio_or_zero(t.ref_extract + t.ref_step, t.lt), ratio_or_zero(t.ref_step, t.lt_timing));
    };
    auto row_json = [](const std::string& label, const sums& t) {
        return nlohmann::json{{"scene", label}, {"points", t.points}, {"exact", t.exact},
                              {"max_error_percent", t.max_e},
                              {"mean_error_percent", t.points ? t.sum_e / static_cast<double>(t.points) : 0.0},
                              {"lt_seconds", t.lt}, {"lt_timing_seconds", t.lt_timing},
                              {"reference_seconds", t.ref_extract + t.ref_step},
                              {"reference_extract_seconds", t.ref_extract}, {"reference_step_seconds", t.ref_step},
                              {"speed_ratio_whole", ratio_or_zero(t.ref_extract + t.ref_step, t.lt)},
                              {"speed_ratio_timing", ratio_or_zero(t.ref_step, t.lt_timing)}};
    };
    sums all;
    for (size_t i = 0; i < grid.size();) {
        size_t k = i;
        sums t;
        for (; k < grid.size() && grid[k].scene == grid[i].scene; ++k) {
            const bench_point& p = grid[k];
            const double e = p.error_percent();
            t.max_e = std::max(t.max_e, e);
            t.sum_e += e;
            t.exact += p.lt.model->frame_cycles() == p.ref.frame_cycles ? 1 : 0;
            ++t.points;
            t.lt += p.lt.seconds();
            t.lt_timing += p.lt_timing.seconds();
            t.ref_extract += p.ref_extract_seconds;
            t.ref_step += p.ref_step_seconds;
            j["grid"].push_back({{"scene", p.scene}, {"set", p.sets},
                                 {"lt_cycles", p.lt.model->frame_cycles()},
                                 {"reference_cycles", p.ref.frame_cycles},
                                 {"error_percent", e}, {"lt_seconds", p.lt.seconds()},
                                 {"lt_timing_seconds", p.lt_timing.seconds()},
                                 {"reference_seconds", p.ref_seconds()},
                                 {"reference_extract_seconds", p.ref_extract_seconds},
                                 {"reference_step_seconds", p.ref_step_seconds}});
        }
        print_row(grid[i].scene, t);
        j["scenes"].push_back(row_json(grid[i].scene, t));
        all.max_e = std::max(all.max_e, t.max_e);
        all.sum_e += t.sum_e;
        all.exact += t.exact;
        all.points += t.points;
        all.lt += t.lt;
        all.lt_timing += t.lt_timing;
        all.ref_extract += t.ref_extract;
        all.ref_step += t.ref_step;
        i = k;
    }
    print_row("all", all);
    std::printf("\n");
    for (const bench_point& p : grid)
        if (p.lt.model->frame_cycles() != p.ref.frame_cycles)
            std::printf("differs: %s %s: LT %llu, reference %llu\n", p.scene.c_str(), join(p.sets).c_str(),
                        static_cast<unsigned long long>(p.lt.model->frame_cycles()),
                        static_cast<unsigned long long>(p.ref.frame_cycles));
    std::printf("LT simulation of all %zu pipelines: %.2f s wall (+ %.2f s elaboration, with the frames shaded for "
                "timing only)\n\n", grid.size() * 2 + what_if.size() + bp.size() * 4 * o.repeats, lt_wall, lt_elaboration);
    j["summary"] = row_json("all", all);
    j["summary"]["lt_wall_seconds"] = lt_wall;
    j["summary"]["lt_elaboration_seconds"] = lt_elaboration;

    std::printf("back-pressure cost (%d x %d, defaults against every FIFO depth, max_outstanding and queue depth 0; "
                "least of %d repeats; host ns per fragment)\n\n", o.size, o.size, o.repeats);
    std::printf("| scene | fragments | LT whole bounded | unbounded | ratio | LT timing bounded | unbounded | ratio |\n"
                "|---|---|---|---|---|---|---|---|\n");
    double total[2][2] = {};
    uint64_t total_fragments = 0;
    for (const backpressure_scene& b : bp) {
        double ns[2][2];
        for (int bounded = 0; bounded < 2; ++bounded)
            for (int timing = 0; timing < 2; ++timing) {
                const double s = b.least(bounded, timing);
                total[bounded][timing] += s;
                ns[bounded][timing] = b.fragments ? 1e9 * s / static_cast<double>(b.fragments) : 0.0;
            }
        total_fragments += b.fragments;
        std::printf("| %s | %llu | %.1f | %.1f | %.3f | %.1f | %.1f | %.3f |\n", b.scene.c_str(),
                    static_cast<unsigned long long>(b.fragments), ns[0][0], ns[1][0], ratio_or_zero(ns[0][0], ns[1][0]),
                    ns[0][1], ns[1][1], ratio_or_zero(ns[0][1], ns[1][1]));
        j["backpressure"].push_back({{"scene", b.scene}, {"fragments", b.fragments},
                                     {"bounded_cycles", b.runs[0][0].front().lt.model->frame_cycles()},
                                     {"unbounded_cycles", b.runs[1][0].front().lt.model->frame_cycles()},
                                     {"lt_bounded_ns_per_fragment", ns[0][0]}, {"lt_unbounded_ns_per_fragment", ns[1][0]},
                                     {"lt_timing_bounded_ns_per_fragment", ns[0][1]},
                                     {"lt_timing_unbounded_ns_per_fragment", ns[1][1]}});
    }
    const double f = static_cast<double>(total_fragments);
    const double whole_ratio = ratio_or_zero(total[0][0], total[1][0]), timing_ratio = ratio_or_zero(total[0][1], total[1][1]);
    std::printf("| all | %llu | %.1f | %.1f | %.3f | %.1f | %.1f | %.3f |\n\n",
                static_cast<unsigned long long>(total_fragments), f ? 1e9 * total[0][0] / f : 0.0,
                f ? 1e9 * total[1][0] / f : 0.0, whole_ratio, f ? 1e9 * total[0][1] / f : 0.0,
                f ? 1e9 * total[1][1] / f : 0.0, timing_ratio);
    std::printf("back-pressure / unbounded host time per fragment: LT whole %.3fx, LT timing only %.3fx (target <= 1.3x)\n\n",
                whole_ratio, timing_ratio);
    j["backpressure_summary"] = {{"repeats", o.repeats}, {"fragments", total_fragments},
                                 {"lt_ratio", whole_ratio}, {"lt_timing_ratio", timing_ratio}};

    std::printf("what-if (plane, %d x %d): frame cycles (LT / reference) against memory.bvf.latency\n", o.size, o.size);
    std::printf("| latency |");
    for (int k : limits) std::printf(" K = %s |", k ? std::to_string(k).c_str() : "0 (unbounded)");
    std::printf("\n|---|");
    for (size_t k = 0; k < std::size(limits); ++k) std::printf("---|");
    std::printf("\n");
    const size_t nl = std::size(latencies);
    for (size_t l = 0; l < nl; ++l) {
        std::printf("| %d |", latencies[l]);
        for (size_t k = 0; k < std::size(limits); ++k) {
            const bench_point& p = what_if[k * nl + l];
            std::printf(" %llu / %llu |", static_cast<unsigned long long>(p.lt.model->frame_cycles()),
                        static_cast<unsigned long long>(p.ref.frame_cycles));
            j["what_if"].push_back({{"latency", latencies[l]}, {"max_outstanding", limits[k]},
                                    {"lt_cycles", p.lt.model->frame_cycles()}, {"reference_cycles", p.ref.frame_cycles}});
        }
        std::printf("\n");
    }
    if (json_out) {
        json_out->stream() << j.dump(2) << "\n";
        json_out->commit();
    }
    return all.max_e <= 1.0 ? 0 : 1;
}

}  // namespace

void add_bench_timing_command(CLI::App& bench, command_runner& run) {
    auto o = std::make_shared<timing_bench_options>();
    CLI::App* cmd = bench.add_subcommand(
        "timing", "LT timing against the cycle-stepped reference: the seven built-in scenes x a sampled grid "
                  "(memory latency, outstanding, FIFO depth, VRU lanes, bandwidth, cache), errors and host speed");
    cmd->add_option("--size", o->size, "frame: SIZE x SIZE pixels")->check(CLI::Range(8, 1024))->capture_default_str();
    cmd->add_option("--points", o->points, "grid points per scene")->check(CLI::Range(1, 1000))->capture_default_str();
    cmd->add_option("--repeats", o->repeats, "runs of each back-pressure configuration per scene (the least counts)")
        ->check(CLI::Range(1, 100))->capture_default_str();
    cmd->add_option("--json", o->json, "also write every figure as JSON to FILE")->type_name("FILE");
    cmd->callback([&run, o] { run = [o] { return run_timing_bench(*o); }; });
}

}  // namespace bumpsim
