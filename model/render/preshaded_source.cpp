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
        blocks_.push_back({index, region, {}, {}, depth_.size()});
        block& b = blocks_.back();
        b.result = ahead.process_block(index, words.data(), b.fragments);
        fragment_count_ += b.fragments.size();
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

block_result preshaded_source::process_block(int index, uint32_t* depth, std::vector<fragment>& out) {
    if (next_ >= blocks_.size() || blocks_[next_].index != index)
        throw model_bug("preshaded_source: blocks taken out of order");
    block& b = blocks_[next_];
    const size_t words = static_cast<size_t>(b.region.width) * b.region.height;
    if (std::any_of(depth, depth + words, [](uint32_t d) { return d != depth_clear; }))
        throw model_bug("preshaded_source: the depth buffer was not clear (one frame per pipeline)");
    std::copy_n(depth_.begin() + static_cast<std::ptrdiff_t>(b.first_depth), words, depth);
    // played once: the block's fragments move into `out` (its storage swapped in, no copy)
    if (out.empty())
        std::swap(out, b.fragments);
    else
        out.insert(out.end(), b.fragments.begin(), b.fragments.end());
    ++next_;
    return b.result;
}

}  // namespace bumpsim
