#include "model/render/preshaded_source.h"

#include "model/errors.h"

#include <algorithm>
#include <utility>

namespace bumpsim {

preshaded_source::preshaded_source(const scene_data& scene, const frame_options& options, int threads) {
    shading_ahead ahead(scene, options, threads);
    timing_only_ = ahead.timing_only();
    int index = 0;
    raster_block region;
    std::vector<uint32_t> words;
    while (ahead.next_block(index, region)) {
        words.assign(static_cast<size_t>(region.width) * region.height, depth_clear);  // one frame: clear
        blocks_.push_back({index, region, {}, {}, {}, depth_.size()});
        block& b = blocks_.back();
        if (timing_only_) {
            b.result = ahead.process_block_timing(index, words.data(), b.timing);
            fragment_count_ += b.timing.size();
        } else {
            b.result = ahead.process_block(index, words.data(), b.fragments);
            fragment_count_ += b.fragments.size();
        }
        depth_.insert(depth_.end(), words.begin(), words.end());
    }
    counts_ = ahead.counts();
}

bool preshaded_source::next_block(int& index, raster_block& region) {
    if (next_ >= blocks_.size()) return false;
    index = blocks_[next_].index;
    region = blocks_[next_].region;
    return true;
}

preshaded_source::block& preshaded_source::play(int index, uint32_t* depth) {
    if (next_ >= blocks_.size() || blocks_[next_].index != index)
        throw model_bug("preshaded_source: blocks taken out of order");
    block& b = blocks_[next_];
    const size_t words = static_cast<size_t>(b.region.width) * b.region.height;
    if (std::any_of(depth, depth + words, [](uint32_t d) { return d != depth_clear; }))
        throw model_bug("preshaded_source: the depth buffer was not clear (one frame per pipeline)");
    std::copy_n(depth_.begin() + static_cast<std::ptrdiff_t>(b.first_depth), words, depth);
    ++next_;
    return b;
}

// Played once: the block's fragments move into `out` (its storage swapped in, no copy).
template <class Record>
static void move_into(std::vector<Record>& out, std::vector<Record>& block) {
    if (out.empty())
        std::swap(out, block);
    else
        out.insert(out.end(), block.begin(), block.end());
}

block_result preshaded_source::process_block(int index, uint32_t* depth, std::vector<fragment>& out) {
    if (timing_only_) throw model_bug("preshaded_source: whole fragments asked of timing records");
    block& b = play(index, depth);
    move_into(out, b.fragments);
    return b.result;
}

block_result preshaded_source::process_block_timing(int index, uint32_t* depth, std::vector<fragment_timing>& out) {
    if (!timing_only_) throw model_bug("preshaded_source: timing records asked of whole fragments");
    block& b = play(index, depth);
    move_into(out, b.timing);
    return b.result;
}

}  // namespace bumpsim
