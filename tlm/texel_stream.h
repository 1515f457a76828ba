// One stream of texel reads from a memory (the bump vector map, or the color texture): through
// an optional texel cache, else straight to the memory, by generic-payload reads of real bytes.
#pragma once

#include "tlm/memory.h"
#include "tlm/texel_cache.h"
#include "tlm/timing.h"

#include <tlm>

#include <memory>
#include <vector>

namespace bumpsim {

class texel_stream {
public:
    texel_stream(tlm::tlm_initiator_socket<>& mem, const clock_domain& clock, const cache_config& cache);

    // Read `length` bytes at `address`, wanted at cycle `at`, into `out`; returns the cycle the
    // data are there. A miss fills whole lines (latency + line bytes at the memory's rate); a
    // hit on a line still being filled waits for its fill. The read's requests go in order; one
    // may have to wait, for a free entry of the cache's miss queue (`cache.miss_queue` fills in
    // flight at most) or for room in the memory's request queue: `at` is moved to the cycle the
    // last of them was taken, and the fetch unit stalls until then. With `out` null only the
    // timing is wanted: no bytes are read (a cache's lines then hold none; a stream is timing
    // only or not for its whole frame: a fetch of bytes after a timing-only one is a model_bug).
    cycle_count fetch(uint64_t address, uint32_t length, uint8_t* out, cycle_count& at);

    const texel_cache* cache() const { return cache_.get(); }
    const uint64_t& texel_reads() const { return texel_reads_; }

private:
    tlm::tlm_initiator_socket<>& mem_;
    const clock_domain& clock_;
    memory_port port_;
    std::unique_ptr<texel_cache> cache_;
    std::vector<cycle_count> fill_completions_;  // ring: data of the last miss_queue fills
    uint64_t fills_ = 0;
    bool lines_without_data_ = false;  // a timing-only fetch filled lines without their bytes
    uint64_t texel_reads_ = 0;
};

}  // namespace bumpsim
