// The functional work after the rasterizer, per batch of fragments: bump vector and color
// sampling, rotation, illumination. One text for the plain loop (model/render/reference_loop.h)
// and for the threads that shade ahead of the SystemC timing simulation (shading_ahead below).
#pragma once

#include "model/render/fragment_source.h"
#include "model/render/raster.h"
#include "model/render/scene_data.h"
#include "model/render/shading.h"
#include "model/render/texture.h"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace bumpsim {

struct frame_options {
    raster_options raster;
    texture_options texture;
    shading_options shading;
};

// The scene's maps encoded in the configured formats and layout: what the memories hold.
struct frame_textures {
    std::vector<encoded_texture> bump_maps;
    std::vector<encoded_texture> color_maps;
};
frame_textures encode_textures(const scene_data& scene, const texture_options& options);

// Bytes of a cache line: state that one thread writes and another reads starts on a line of its own.
constexpr size_t cache_line = 64;

// One thread's algorithms (each owns its counts; their tables are shared read-only,
// tables/table_set.h). Keeps no reference to the scene. On cache lines of its own: its counts are
// written per fragment.
class alignas(cache_line) block_shader {
public:
    block_shader(const scene_data& scene, const frame_options& options);

    // Fills in N', the base color, L', H' and the pixel of every fragment of `batch`.
    void shade(const frame_textures& maps, std::vector<fragment>& batch);

    const rotation_algorithm& rotation() const { return *rotation_; }
    const illumination_bank& illumination() const { return illumination_; }
    uint64_t bump_samples() const { return bump_samples_; }
    uint64_t color_samples() const { return color_samples_; }
    // Counts and samples back to zero, for another frame; the tables stay built.
    void reset_counts();

private:
    std::vector<scene_object> objects_;
    sampling_mode sampling_;
    bool twist_correction_;
    std::unique_ptr<rotation_algorithm> rotation_;
    illumination_bank illumination_;
    shading_batch scratch_;  // the batch's illuminations as arrays
    uint64_t bump_samples_ = 0, color_samples_ = 0;
};

// The rasterizer's fragments, already shaded: `threads` threads rasterize and shade ranges of
// blocks, `threads` - 1 workers ahead of the consumer (the SystemC rasterizer) and the consumer
// itself: it takes the ranges in block order, and when the next one is not ready it shades the
// next range not yet started instead of waiting (so on N cores N threads are busy, none
// oversubscribed). What each block yields does not depend on which thread made it or when, so
// images, counts and traces are the same for any thread count. The threads stay at most a few
// ranges ahead, so memory does not grow with the frame. Assumes one frame from a cleared depth
// buffer (checked: each block's depth words must be depth_clear when the consumer takes the block).
// What crosses from a worker to the consumer is a block's fragment_timing records (32 bytes a
// fragment, model/render/fragment.h), which the consumer's units time as they are
// (process_block_timing), unless something reads the rest: a fragment file or record
// (raster_options::every_field) or the light-map reads of the IU's timing (reads_light_maps);
// then whole fragments (process_block).
class shading_ahead final : public fragment_source {
public:
    // `maps`: the scene's maps encoded for options.texture (none: encoded here). `core`: the
    // scene's raster core set up for options.raster already (none: set up here).
    shading_ahead(const scene_data& scene, const frame_options& options, int threads,
                  std::optional<frame_textures> maps = std::nullopt, std::optional<raster_core> core = std::nullopt);
    ~shading_ahead() override;
    shading_ahead(const shading_ahead&) = delete;
    shading_ahead& operator=(const shading_ahead&) = delete;

    bool next_block(int& index, raster_block& region) override;
    block_result process_block(int index, uint32_t* depth, std::vector<fragment>& out) override;
    block_result process_block_timing(int index, uint32_t* depth, std::vector<fragment_timing>& out) override;
    const raster_counts& counts() const override { return counts_; }
    bool shades_ahead() const override { return true; }
    bool timing_only() const override { return timing_only_; }
    thread_waits waits() const override { return waits_; }

    int threads() const { return static_cast<int>(shaders_.size()); }  // the workers and the consumer
    int64_t range_count() const { return range_count_; }

private:
    struct block_out {
        int index;
        block_result result;
        uint32_t first_depth;  // into range::depth
        uint32_t first_timing, fragments;  // timing_only(): its fragments in range::timing
    };
    struct alignas(cache_line) range {  // the blocks [begin, end) of the frame, shaded by one thread
        int64_t number = -1;  // which range the slot holds; -1: none yet
        bool ready = false;
        std::vector<block_out> blocks;  // those with triangles, in order
        // timing_only(): the blocks' fragments' timing records, one block after the other
        std::vector<fragment_timing> timing;
        // else blocks[k]'s fragments; handed to the consumer by a swap of vectors (no copy), so
        // the buffers circulate between the slots and the consumer's batches
        std::vector<std::vector<fragment>> fragments;
        std::vector<uint32_t> depth;
        raster_counts counts;
        std::exception_ptr error;
    };

    void work(block_shader& shader);
    // Scratch of the thread that shades: the raster core's winners, a block's fragments (timing_only()).
    struct thread_scratch {
        std::vector<int32_t> winner;
        std::vector<fragment> fragments;
    };
    void shade_range(block_shader& shader, thread_scratch& scratch, int64_t number, range& r) const;
    // With mutex_ held: whether a range may start now (one is left, and its slot is free).
    bool can_start() const;
    // With mutex_ held: the next range claimed for the caller, its slot reset.
    range& start_range(int64_t& number);
    // Shades the claimed range (an error is kept in the slot), then marks it ready.
    void shade_claimed(block_shader& shader, thread_scratch& scratch, int64_t number, range& r);
    range& wait_for(int64_t number);
    // The consumer's next block: its depth words into `depth` (checked clear), its counts added;
    // `timing_only` whether the caller takes timing records. Returns the block (its fragments
    // still in the slot) and moves the consumer past it.
    const block_out& take_block(int index, uint32_t* depth, bool timing_only);
    range& current_slot() { return slots_[static_cast<size_t>(current_range_ % static_cast<int64_t>(slots_.size()))]; }
    void join_workers();  // once the frame's last range is taken: the workers have exited or are exiting

    // Three groups, each on cache lines of its own so that no thread's writes evict what another
    // reads per block or per fragment: what the shading threads only read; what the lock guards;
    // what the consumer alone writes.
    raster_core core_;
    std::vector<int> blocks_;  // the blocks with triangles (kept), in order: range n is blocks_[n * blocks_per_range ..)
    frame_textures maps_;
    std::vector<block_shader> shaders_;  // one per worker, the last the consumer's
    bool timing_only_;
    int64_t range_count_ = 0;

    alignas(cache_line) std::mutex mutex_;
    std::condition_variable ready_, free_;
    std::vector<range> slots_;  // range n lives in slots_[n % slots_.size()]
    int64_t next_to_start_ = 0;  // the next range a thread takes
    int64_t consumed_ = 0;       // ranges the consumer has finished with
    bool stopping_ = false;
    std::vector<std::thread> workers_;
    // host figures: the consumer's part written by the consumer, each worker's added under the
    // lock when it exits; final after join_workers
    thread_waits waits_;
    std::chrono::steady_clock::time_point last_worker_exit_{};

    // the consumer's own: its scratch, the counts of the blocks it took, its position
    alignas(cache_line) thread_scratch consumer_scratch_;
    raster_counts counts_;  // the setup's, then each block's as the consumer takes it
    double consumer_cpu_start_ = -1;  // its thread's CPU seconds at its first block; -1: not yet, -2: done
    int64_t current_range_ = -1;
    size_t current_block_ = 0;
};

}  // namespace bumpsim
