#include "model/render/preshaded_source.h"

#include "model/errors.h"

#include <algorithm>

namespace bumpsim {

preshaded_source::preshaded_source(const scene_data& scene, const frame_options& options, int threads) {
    shading_ahead ahead(scene, options, threads);
    int index = 0;
    raster_block region;
    std::vector<uint32_t> words;
    while (ahead.next_block(index, region)) {
        words.assign(static_cast<size_t>(region.width) * region.height, depth_clear);  // one frame: clear
        const size_t first = fragments_.size();
        const block_result r = ahead.process_block(index, words.data(), fragments_);
        blocks_.push_back({index, region, r, first, depth_.size()});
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
    const block& b = blocks_[next_];
    const size_t words = static_cast<size_t>(b.region.width) * b.region.height;
    if (std::any_of(depth, depth + words, [](uint32_t d) { return d != depth_clear; }))
        throw model_bug("preshaded_source: the depth buffer was not clear (one frame per pipeline)");
    std::copy_n(depth_.begin() + static_cast<std::ptrdiff_t>(b.first_depth), words, depth);
    const size_t last = next_ + 1 < blocks_.size() ? blocks_[next_ + 1].first_fragment : fragments_.size();
    out.insert(out.end(), fragments_.begin() + static_cast<std::ptrdiff_t>(b.first_fragment),
               fragments_.begin() + static_cast<std::ptrdiff_t>(last));
    ++next_;
    return b.result;
}

}  // namespace bumpsim
