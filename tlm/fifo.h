// The input FIFO of a unit, in fragments, as the LT timing model sees it: no queue of objects,
// only the cycles at which fragments entered and left it. A batch offered at cycle `offered`
// is accepted (its last fragment is in the FIFO) once the fragment `depth` places ahead of
// that one has left the FIFO for the unit's stage (docs/pipeline.md, "Timing model"):
//
//   accept(k) = max(offered(k), start(last fragment of k - depth))
//
// Batches move whole (store and forward), so a FIFO holds at least one batch: a depth below
// the batch's size acts as the batch's size. Depth 0 = unbounded: accept = offered.
#pragma once

#include "tlm/timing.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bumpsim {

class batch_fifo {
public:
    explicit batch_fifo(uint32_t depth) : depth_(depth) {
        if (depth_) starts_.assign(depth_, 0);
    }

    // The cycle a batch of `fragments` offered at `offered` is all in the FIFO.
    cycle_count accept(cycle_count offered, uint64_t fragments) {
        cycle_count accepted = offered;
        if (depth_ && fragments_ > 0) {
            // The fragment that must have left: index (fragments_ + fragments - 1 - depth), at
            // most the last one already recorded when the batch is larger than the FIFO.
            const uint64_t back = fragments >= depth_ ? 0 : depth_ - fragments;  // places behind the last recorded
            if (back < fragments_) accepted = std::max(accepted, starts_[(fragments_ - 1 - back) % depth_]);
        }
        // occupancy seen by this batch: fragments accepted earlier and not yet started, plus its own
        const uint64_t occupancy = pending_.drop_through(accepted) + fragments;
        max_occupancy_ = std::max(max_occupancy_, occupancy);
        ++histogram_[std::min<uint64_t>(occupancy, histogram_buckets - 1)];
        accepted_at_ = accepted;
        return accepted;
    }
    // The `n` fragments of the batch just accepted leave the FIFO (enter the unit's stage):
    // fragment j at cycle entry(j), in order. The counters are kept in locals over the batch
    // (a store to a ring's word could otherwise alias each of them at every fragment).
    template <class Entry>
    void started(uint64_t n, const Entry& entry) {
        const cycle_count accepted = accepted_at_;
        uint64_t residency = residency_;
        uint32_t slot = start_slot_;
        for (uint64_t j = 0; j < n; ++j) {
            const cycle_count c = entry(j);
            if (depth_) {
                starts_[slot] = c;
                if (++slot == depth_) slot = 0;
            }
            pending_.push(c);
            residency += c > accepted ? c - accepted : 0;
        }
        residency_ = residency;
        start_slot_ = slot;
        fragments_ += n;
    }

    uint32_t depth() const { return depth_; }
    // Sum over fragments of the cycles spent in the FIFO: mean occupancy = this / frame cycles.
    uint64_t residency_cycles() const { return residency_; }
    uint64_t max_occupancy() const { return max_occupancy_; }
    // histogram()[k]: batches that found k fragments in the FIFO, their own included (last bucket: k or more).
    static constexpr size_t histogram_buckets = 17;
    const uint64_t* histogram() const { return histogram_; }

private:
    uint32_t depth_;
    std::vector<cycle_count> starts_;  // ring: stage entry of the last `depth` fragments
    uint64_t fragments_ = 0;
    uint32_t start_slot_ = 0;  // = fragments_ % depth_
    cycle_count accepted_at_ = 0;
    cycle_queue pending_;  // stage entries of the fragments still waiting, in order
    uint64_t residency_ = 0, max_occupancy_ = 0;
    uint64_t histogram_[histogram_buckets] = {};
};

// Back-pressure on the sending unit, as the LT model sees it. A batch the unit sent is blocked
// from the cycle it reached the next unit's input FIFO until the FIFO took it in; batches leave
// in order, so a batch that reached the FIFO behind a blocked one waits too. While a batch of
// its own is blocked the unit starts no new batch (a batch it has started finishes; the rule
// is checked only at a batch's start, as in the cycle-stepped reference, tlm/cycle_reference.h).
class output_blocking {
public:
    // A batch that reached the next unit's input at `offered` was taken in at `taken`.
    void sent(cycle_count offered, cycle_count taken) {
        from_ = std::max(from_, offered);
        to_ = std::max(to_, taken);
        if (to_ > from_) {
            if (!blocked_.empty() && blocked_.back().to >= from_)
                blocked_.back().to = to_;
            else
                blocked_.push_back({from_, to_});
        }
    }
    // The first tick (of 1 / lanes cycle) from `ticks` on at which the unit may start a batch:
    // ticks inside a blocked interval move to its end. Candidates never decrease.
    uint64_t first_free(uint64_t ticks, uint32_t lanes) {
        while (head_ < blocked_.size() && blocked_[head_].to * lanes <= ticks) ++head_;
        if (head_ > 4096 && head_ * 2 > blocked_.size()) {
            blocked_.erase(blocked_.begin(), blocked_.begin() + static_cast<std::ptrdiff_t>(head_));
            head_ = 0;
        }
        for (size_t i = head_; i < blocked_.size() && blocked_[i].from * lanes <= ticks; ++i)
            ticks = std::max(ticks, blocked_[i].to * lanes);
        return ticks;
    }

private:
    struct interval {
        cycle_count from, to;
    };
    cycle_count from_ = 0, to_ = 0;  // of the last batch sent
    std::vector<interval> blocked_;  // in order, disjoint
    size_t head_ = 0;
};

}  // namespace bumpsim
