#include "model/render/block_shading.h"

#include "model/errors.h"

#include <time.h>

#include <algorithm>

namespace bumpsim {

namespace {

double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Blocks per range (blocks with triangles: a sampled frame's ranges are as full as a whole
// frame's, so the workers run as far ahead): enough work per hand-over that the threads rarely
// meet at the lock (the default block is 2 x 2 pixels), few enough that a range's fragments are
// still in the cache when the consumer takes them (one thread through the ranges alone took
// 5-8 % less CPU than with 512, docs/performance.md "Where the threads wait") and the first
// range is ready soon.
constexpr int64_t blocks_per_range = 128;
// Ranges in flight per thread (the consumer's included): how far ahead the threads may run.
constexpr int ranges_per_thread = 8;

}  // namespace

frame_textures encode_textures(const scene_data& scene, const texture_options& options) {
    frame_textures t;
    for (const normal_map& m : scene.bump_maps) t.bump_maps.push_back(encode_normal_map(m, options));
    for (const color_map& m : scene.color_maps) t.color_maps.push_back(encode_color_map(m, options));
    return t;
}

block_shader::block_shader(const scene_data& scene, const frame_options& options)
    : objects_(scene.objects),
      sampling_(options.texture.sampling),
      twist_correction_(options.texture.twist_correction),
      rotation_(make_rotation(options.shading.rotation, options.shading.numeric)),
      illumination_(scene, options.shading) {}

void block_shader::reset_counts() {
    rotation_->reset_counts();
    illumination_.reset_counts();
    bump_samples_ = color_samples_ = 0;
}

void block_shader::shade(const frame_textures& maps, std::vector<fragment>& batch) {
    for (fragment& f : batch) {
        const scene_object& obj = objects_[f.object];
        f.unrotated = bypasses_rotation(obj);
        if (obj.bump_map >= 0) {
            f.n_perturbed = bump_vector_in_reference_frame(
                sample_normal(maps.bump_maps[obj.bump_map], f.u, f.v, sampling_), f, twist_correction_);
            ++bump_samples_;
        }
        if (obj.color_texture >= 0) {
            f.base_color = sample_color(maps.color_maps[obj.color_texture], f.u, f.v, sampling_);
            ++color_samples_;
        } else {
            f.base_color = obj.color;
        }
        rotate_fragment(*rotation_, f);  // per fragment: the lane form of the rotation does not pay (docs/numeric_core.md)
    }
    illuminate_fragments(illumination_, batch.data(), batch.data() + batch.size(), scratch_);
}

shading_ahead::shading_ahead(const scene_data& scene, const frame_options& options, int threads,
                             std::optional<frame_textures> maps, std::optional<raster_core> core)
    : core_(core ? std::move(*core) : raster_core(scene, options.raster)),
      maps_(maps ? std::move(*maps) : encode_textures(scene, options.texture)),
      timing_only_(!options.raster.every_field && !reads_light_maps(options.shading.illumination)),
      counts_(core_.counts()) {
    if (threads < 1) throw model_bug("shading_ahead: fewer than one thread");
    shaders_.reserve(threads);
    for (int t = 0; t < threads; ++t) shaders_.emplace_back(scene, options);
    for (int b = 0; b < core_.block_count(); ++b)
        if (core_.block_has_triangles(b)) blocks_.push_back(b);
    range_count_ = (static_cast<int64_t>(blocks_.size()) + blocks_per_range - 1) / blocks_per_range;
    slots_.resize(static_cast<size_t>(threads) * ranges_per_thread);
    workers_.reserve(threads - 1);
    for (int t = 0; t + 1 < threads; ++t) workers_.emplace_back([this, &shader = shaders_[t]] { work(shader); });
}

shading_ahead::~shading_ahead() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    free_.notify_all();
    for (std::thread& w : workers_)
        if (w.joinable()) w.join();
}

void shading_ahead::join_workers() {
    if (consumer_cpu_start_ >= 0) waits_.consumer_cpu_seconds = thread_cpu_seconds() - consumer_cpu_start_;
    consumer_cpu_start_ = -2;
    if (workers_.empty() || !workers_.front().joinable()) return;  // none, or joined already
    for (std::thread& w : workers_) w.join();  // each exits once no range is left to start
    const auto end = std::chrono::steady_clock::now();
    waits_.tail_seconds = std::chrono::duration<double>(end - last_worker_exit_).count();
}

void shading_ahead::shade_range(block_shader& shader, thread_scratch& scratch, int64_t number, range& r) const {
    r.blocks.clear();
    r.depth.clear();
    r.timing.clear();
    r.counts = {};
    const size_t begin = static_cast<size_t>(number * blocks_per_range);
    const size_t end = std::min(begin + static_cast<size_t>(blocks_per_range), blocks_.size());
    for (size_t k = begin; k < end; ++k) {
        const int b = blocks_[k];
        const raster_block blk = core_.block(b);
        block_out out{b, {}, static_cast<uint32_t>(r.depth.size()), static_cast<uint32_t>(r.timing.size()), 0};
        r.depth.resize(r.depth.size() + static_cast<size_t>(blk.width) * blk.height, depth_clear);
        // timing_only(): the block's fragments in the thread's scratch, which its cache keeps
        if (!timing_only_ && r.fragments.size() <= r.blocks.size()) r.fragments.emplace_back();
        std::vector<fragment>& fragments = timing_only_ ? scratch.fragments : r.fragments[r.blocks.size()];
        fragments.clear();  // keeps its buffer: no allocation in steady state
        out.result = core_.process_block(b, r.depth.data() + out.first_depth, fragments, scratch.winner, r.counts);
        shader.shade(maps_, fragments);
        out.fragments = static_cast<uint32_t>(fragments.size());
        if (timing_only_)
            for (const fragment& f : fragments) r.timing.push_back(timing_of(f));
        r.blocks.push_back(out);
    }
}

bool shading_ahead::can_start() const {
    return next_to_start_ < range_count_ && next_to_start_ < consumed_ + static_cast<int64_t>(slots_.size());
}

shading_ahead::range& shading_ahead::start_range(int64_t& number) {
    number = next_to_start_++;
    range& slot = slots_[static_cast<size_t>(number % static_cast<int64_t>(slots_.size()))];
    slot.number = number;
    slot.ready = false;
    slot.error = nullptr;
    return slot;
}

void shading_ahead::shade_claimed(block_shader& shader, thread_scratch& scratch, int64_t number, range& r) {
    try {
        shade_range(shader, scratch, number, r);
    } catch (...) {
        r.error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    r.ready = true;
}

void shading_ahead::work(block_shader& shader) {
    using clock = std::chrono::steady_clock;
    thread_scratch scratch;
    uint64_t waits = 0, ranges = 0;
    clock::duration blocked{};
    const auto go_on = [this] { return stopping_ || next_to_start_ >= range_count_ || can_start(); };
    for (;;) {
        int64_t number;
        range* slot;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            if (!go_on()) {  // timed only when it blocks: the clock is read twice per wait
                const clock::time_point t0 = clock::now();
                free_.wait(lock, go_on);
                blocked += clock::now() - t0;
                ++waits;
            }
            if (stopping_ || next_to_start_ >= range_count_) {
                const double seconds = std::chrono::duration<double>(blocked).count();
                waits_.worker_waits += waits;
                waits_.worker_seconds += seconds;
                waits_.worker_seconds_max = std::max(waits_.worker_seconds_max, seconds);
                waits_.worker_ranges += ranges;
                waits_.worker_cpu_seconds += thread_cpu_seconds();
                last_worker_exit_ = std::max(last_worker_exit_, clock::now());
                return;
            }
            slot = &start_range(number);
        }
        shade_claimed(shader, scratch, number, *slot);
        ++ranges;
        ready_.notify_one();  // the consumer is the one thread that waits for a range
    }
}

shading_ahead::range& shading_ahead::wait_for(int64_t number) {
    range& slot = slots_[static_cast<size_t>(number % static_cast<int64_t>(slots_.size()))];
    std::unique_lock<std::mutex> lock(mutex_);
    const auto is_ready = [&] { return slot.number == number && slot.ready; };
    while (!is_ready()) {
        if (can_start()) {  // shade the next range not yet started rather than wait
            int64_t mine;
            range& r = start_range(mine);
            lock.unlock();
            shade_claimed(shaders_.back(), consumer_scratch_, mine, r);
            ++waits_.consumer_ranges;
            lock.lock();
            continue;
        }
        // The range is being shaded by a worker, and every other range in the window is
        // started: nothing to do but wait (can_start stays false until the consumer moves on).
        const auto t0 = std::chrono::steady_clock::now();  // timed only when it blocks
        ready_.wait(lock, is_ready);
        waits_.consumer_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++waits_.consumer_waits;
    }
    if (slot.error) std::rethrow_exception(slot.error);
    return slot;
}

bool shading_ahead::next_block(int& index, raster_block& region) {
    if (consumer_cpu_start_ == -1) consumer_cpu_start_ = thread_cpu_seconds();  // the frame's first block
    for (;;) {
        if (current_range_ >= 0) {
            range& r = slots_[static_cast<size_t>(current_range_ % static_cast<int64_t>(slots_.size()))];
            if (current_block_ < r.blocks.size()) {
                index = r.blocks[current_block_].index;
                region = core_.block(index);
                return true;
            }
            {
                std::lock_guard<std::mutex> lock(mutex_);
                consumed_ = current_range_ + 1;
            }
            free_.notify_all();
        }
        if (current_range_ + 1 >= range_count_) {
            join_workers();
            return false;
        }
        wait_for(++current_range_);
        current_block_ = 0;
    }
}

const shading_ahead::block_out& shading_ahead::take_block(int index, uint32_t* depth, bool timing_only) {
    range& r = current_slot();
    if (current_range_ < 0 || current_block_ >= r.blocks.size() || r.blocks[current_block_].index != index)
        throw model_bug("shading_ahead: blocks taken out of order");
    if (timing_only != timing_only_)
        throw model_bug(timing_only ? "shading_ahead: timing records asked of whole fragments"
                                    : "shading_ahead: whole fragments asked of timing records");
    const block_out& b = r.blocks[current_block_];
    const raster_block blk = core_.block(index);
    const size_t words = static_cast<size_t>(blk.width) * blk.height;
    if (std::any_of(depth, depth + words, [](uint32_t d) { return d != depth_clear; }))
        throw model_bug("shading_ahead: the depth buffer was not clear (one frame per pipeline)");
    std::copy_n(r.depth.begin() + b.first_depth, words, depth);
    counts_.depth_tests += b.result.depth_tests;
    counts_.depth_updates += b.result.depth_updates;
    counts_.fragments_shaded += b.result.shaded;
    if (current_block_ + 1 == r.blocks.size()) {  // the range's other counts, once it is taken whole
        raster_counts rest = r.counts;
        rest.depth_tests = rest.depth_updates = rest.fragments_shaded = 0;
        counts_ += rest;
    }
    ++current_block_;
    return b;
}

block_result shading_ahead::process_block(int index, uint32_t* depth, std::vector<fragment>& out) {
    const size_t k = current_block_;
    const block_out& b = take_block(index, depth, false);
    std::vector<fragment>& fragments = current_slot().fragments[k];
    if (out.empty())
        std::swap(out, fragments);  // taken once: out's buffer goes back to the slot for a later range
    else
        out.insert(out.end(), fragments.begin(), fragments.end());
    return b.result;
}

block_result shading_ahead::process_block_timing(int index, uint32_t* depth, std::vector<fragment_timing>& out) {
    const block_out& b = take_block(index, depth, true);
    const auto first = current_slot().timing.begin() + b.first_timing;
    out.insert(out.end(), first, first + b.fragments);
    return b.result;
}

}  // namespace bumpsim
