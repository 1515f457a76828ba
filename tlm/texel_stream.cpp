#include "tlm/texel_stream.h"
#include "model/errors.h"

#include <algorithm>
#include <cstring>

namespace bumpsim {

texel_stream::texel_stream(tlm::tlm_initiator_socket<>& mem, const clock_domain& clock,
                           const cache_config& cache)
    : mem_(mem), clock_(clock) {
    if (cache.enabled()) cache_ = std::make_unique<texel_cache>(cache);
    if (cache.enabled() && cache.miss_queue) fill_completions_.assign(cache.miss_queue, 0);
}

cycle_count texel_stream::fetch(uint64_t address, uint32_t length, uint8_t* out, cycle_count& at) {
    ++texel_reads_;
    if (!out) lines_without_data_ = true;
    else if (lines_without_data_) throw model_bug("texel stream: a fetch of bytes after timing-only fetches");
    if (!cache_) {
        const cycle_count ready = port_.read(mem_, clock_, address, out, length, at);
        at = std::max(at, port_.accepted());
        return ready;
    }
    const uint32_t line_bytes = cache_->config().line_bytes;
    cycle_count ready = at;
    uint64_t a = address;
    const uint64_t end = address + length;
    while (a < end) {
        const uint64_t line = cache_->line_address(a);
        const texel_cache::line_ref ref = cache_->lookup(line);
        if (!ref.hit) {
            const size_t entries = fill_completions_.size();
            if (entries) at = std::max(at, fill_completions_[fills_ % entries]);  // a free miss-queue entry
            *ref.ready = port_.read(mem_, clock_, line, out ? ref.data : nullptr, line_bytes, at);
            at = std::max(at, port_.accepted());
            if (entries) fill_completions_[fills_ % entries] = *ref.ready;
            ++fills_;
        }
        ready = std::max(ready, *ref.ready);
        const uint64_t chunk_end = std::min(end, line + line_bytes);
        if (out) std::memcpy(out + (a - address), ref.data + (a - line), chunk_end - a);
        a = chunk_end;
    }
    return ready;
}

}  // namespace bumpsim
