#include "tlm/rasterizer.h"

#include "tlm/pipeline_unit.h"

#include <algorithm>
#include <utility>

namespace bumpsim {

rasterizer::rasterizer(sc_core::sc_module_name name, const clock_domain& clock, const unit_timing& timing,
                       cycle_count hop_latency, const scene_data& scene, const raster_options& options,
                       std::unique_ptr<fragment_source> source)
    : sc_module(name),
      out("out"),
      depth("depth"),
      clock_(clock),
      hop_latency_(hop_latency),
      frame_width_(scene.width),
      hierarchical_depth_(options.hierarchical_depth),
      source_(source ? std::move(source) : std::make_unique<raster_core_source>(scene, options)),
      stage_(timing),
      stalls_(timing.lanes),
      pool_(static_cast<size_t>(options.block_width) * options.block_height) {
    block_depth_.resize(static_cast<size_t>(options.block_width) * options.block_height);
    depth_write_.words.resize(block_depth_.size());
    block_total_ = uint64_t((scene.width + options.block_width - 1) / options.block_width) *
                   uint64_t((scene.height + options.block_height - 1) / options.block_height);
    SC_THREAD(run);
}

cycle_count rasterizer::transfer_depth(const raster_block& b, bool write, cycle_count at,
                                       std::vector<uint32_t>& words) {
    cycle_count done = at;
    for (int y = 0; y < b.height; ++y) {
        const uint64_t address = (static_cast<uint64_t>(b.y0 + y) * frame_width_ + b.x0) * depth_word_bytes;
        auto* row = reinterpret_cast<uint8_t*>(&words[static_cast<size_t>(y) * b.width]);
        const uint32_t bytes = static_cast<uint32_t>(b.width) * depth_word_bytes;
        done = std::max(done, write ? depth_port_.write(depth, clock_, address, row, bytes, at)
                                    : depth_port_.read(depth, clock_, address, row, bytes, at));
    }
    return done;
}

void rasterizer::issue_depth_write() {
    if (!depth_write_.due) return;
    frame_end_ = std::max(frame_end_, transfer_depth(depth_write_.block, true, depth_write_.at, depth_write_.words));
    depth_write_.due = false;
}

void rasterizer::run() {
    quantum_keeper_.reset();
    int b = 0;
    raster_block blk;
    while (source_->next_block(b, blk)) {
        const uint64_t want = stage_.next_free_ticks();
        const uint64_t free = blocking_.first_free(want, stage_.timing().lanes);
        if (free > want) {  // the output is blocked (tlm/fifo.h output_blocking)
            stage_.hold_until(free / stage_.timing().lanes);
            stalls_.hold(free / stage_.timing().lanes);
        }
        const cycle_count t = stage_.next_free();
        if (depth_write_.at <= t) issue_depth_write();  // the last block's write-back comes first
        const cycle_count depth_ready = transfer_depth(blk, false, t, block_depth_);
        issue_depth_write();

        tlm::tlm_generic_payload& payload = pool_.acquire();
        fragment_batch& batch = batch_of(payload);
        batch.block = b;
        batch.region = blk;
        batch.shaded_ahead = source_->shades_ahead();
        batch.timing_only = source_->timing_only();
        const block_result r = batch.timing_only ? source_->process_block_timing(b, block_depth_.data(), batch.timing)
                                                 : source_->process_block(b, block_depth_.data(), batch.fragments);
        stage_slot slot;  // never stalls: no allocation
        stage_.occupy(slot, t, r.depth_tests);
        if (r.depth_updates) {  // posted: issued with the next block's read (issue_depth_write)
            depth_write_.due = true;
            depth_write_.block = blk;
            depth_write_.at = slot.finish;
            std::swap(depth_write_.words, block_depth_);
        }

        const cycle_count leave = std::max(slot.finish, depth_ready) + stage_.timing().latency;
        const stall_account::gap idle = stalls_.batch(slot.start_ticks, slot.end_ticks, depth_ready);
        const uint32_t lanes = stage_.timing().lanes;
        if (tap_)  // trace tap (docs/traces.md)
            trace_batch(tap_, tap_id_, lanes, idle, slot,
                        {tap_id_, b, static_cast<uint32_t>(batch.size()), r.depth_tests, t,
                         slot.start_ticks / lanes, stage_.next_free(), slot.finish, depth_ready, leave});
        if (batch.size() > 0) {
            cycle_count offered = 0;
            const cycle_count taken = send_batch(out, clock_, payload, leave + hop_latency_, &offered);
            blocking_.sent(offered, taken);  // back-pressure when the BVF's input FIFO was full
            frame_end_ = std::max(frame_end_, batch.completed);
            ++batches_;
        }
        payload.release();
        blocks_done_.store(uint64_t(b) + 1, std::memory_order_relaxed);
        if (block_done_) block_done_(b);

        quantum_keeper_.set(clock_.delay_until(stage_.next_free()));
        if (quantum_keeper_.need_sync()) {
            quantum_keeper_.sync();
            ++syncs_;
        }
    }
    issue_depth_write();
    frame_end_ = std::max(frame_end_, stage_.next_free());
    blocks_done_.store(block_total_, std::memory_order_relaxed);
    finished_ = true;
}

void rasterizer::trace_frame_end(cycle_count frame_end) {
    if (tap_) trace_gap(tap_, tap_id_, stage_.timing().lanes, stalls_.last_gap(frame_end));
}

void rasterizer::register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const {
    add_busy_stats(g, [this] { return stage_.busy_cycles(); }, frame_cycles,
                   "cycles the rasterizer's lanes were depth-testing: depth tests x interval / lanes",
                   "busy_cycles / frame.cycles");
    g.add("batches", stat_unit::batches, "fragment batches sent (blocks with a visible fragment)", &batches_);
    g.add("items", stat_unit::depth_tests, "depth tests the stage was occupied for", [this] { return stage_.items(); });
    const raster_counts* rc = &counts();
    if (hierarchical_depth_) {  // only then: a default run's report stays as it was before the test existed
        g.add("tiles_culled", stat_unit::tiles,
              "triangles' parts over a block skipped by the hierarchical depth test (raster.hierarchical_depth): "
              "wholly behind the block's greatest depth word",
              &rc->tiles_culled);
        g.add("fragments_culled", stat_unit::fragments,
              "covered samples of the culled parts: neither depth-tested nor clipped, no rasterizer cycles",
              &rc->fragments_culled);
    }
    g.add("quantum_syncs", stat_unit::syncs, "temporal-decoupling synchronisations (wait() calls)", &syncs_);
    register_stall_stats(g.group("stalls"), stalls_, frame_cycles);
}

void rasterizer::declare_parameters(parameter_set& p, const std::string& name, const raster_options& options,
                                    const unit_timing& timing) {
    p.declare_choice(name + ".batch", "quad", {"quad", "span", "tile"},
                     "fragment batch shape: 2x2 quads, spans of " + name + ".span_length pixels, or square tiles");
    p.declare_int(name + ".span_length", 16, "pixels", "pixels per span (" + name + ".batch = span)", 1, 4096);
    p.declare_int(name + ".tile_size", 8, "pixels", "tile edge (" + name + ".batch = tile)", 1, 256);
    p.declare_choice(name + ".interpolation", "angular", {"angular", "cartesian"},
                     "interpolation of N, L, H: in angles (shortest-arc phi) or Cartesian, then to angles");
    p.declare_choice(name + ".vectors", "per-vertex", {"per-vertex", "per-fragment"},
                     "L, V, H computed per vertex and interpolated (the paper), or per fragment from the "
                     "perspective-correct position, the tangent frame from the interpolated tangent (the ideal)");
    p.declare_int(name + ".subpixel_bits", options.subpixel_bits, "bits",
                  "fraction bits of the snapped vertex coordinates", 1, 8);
    p.declare_bool(name + ".cull_backfaces", options.cull_backfaces, "drop triangles seen from behind");
    p.declare_bool(name + ".hierarchical_depth", options.hierarchical_depth,
                   "a hierarchical depth test (not in the paper): a triangle whose least depth over a block is not less "
                   "than the block's greatest depth word is skipped there without per-sample depth tests");
    declare_unit_timing(p, name, "rasterizer", timing, "depth test");
}

void rasterizer::read_parameters(const parameter_set& p, const std::string& name, raster_options& options,
                                 unit_timing& timing) {
    const std::string batch = p.get_string(name + ".batch");
    if (batch == "quad") {
        options.block_width = options.block_height = 2;
    } else if (batch == "span") {
        options.block_width = static_cast<int>(p.get_int(name + ".span_length"));
        options.block_height = 1;
    } else {
        options.block_width = options.block_height = static_cast<int>(p.get_int(name + ".tile_size"));
    }
    options.interpolation = parse_interpolation_mode(p.get_string(name + ".interpolation"));
    options.per_fragment_vectors = p.get_string(name + ".vectors") == "per-fragment";
    options.subpixel_bits = static_cast<int>(p.get_int(name + ".subpixel_bits"));
    options.cull_backfaces = p.get_bool(name + ".cull_backfaces");
    options.hierarchical_depth = p.get_bool(name + ".hierarchical_depth");
    timing = read_unit_timing(p, name);
}

}  // namespace bumpsim
