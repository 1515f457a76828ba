#include "tlm/cycle_reference.h"

#include "tlm/cycle_reference_workload.h"
#include "tlm/rasterizer.h"  // depth_word_bytes

#include <algorithm>
#include <deque>
#include <vector>

namespace bumpsim {

namespace {

using namespace cycle_reference_detail;

// ---- The clocked model.

// A memory port: requests in the order they were issued; each cycle moves up to
// bytes_per_cycle bytes of the requests at the head that have arrived; a request's data are
// there `latency` cycles after the cycle after its last byte moved; at most max_outstanding
// requests between their first byte and their data (0 = any number); at most queue_depth
// requests issued and not yet started (0 = any number): a requester finding no room waits.
class memory_model {
public:
    explicit memory_model(const memory_config& c) : config_(c) {}

    void issue(std::vector<request>& requests, uint32_t id, cycle_count c) {
        requests[id].arrival = c;
        queue_.push_back(id);
        ++waiting_;
        ++stats_.requests;
        stats_.bytes += requests[id].remaining;
    }
    void clock(std::vector<request>& requests, cycle_count c) {
        while (!in_flight_.empty() && requests[in_flight_.front()].transferred &&
               requests[in_flight_.front()].complete <= c)
            in_flight_.pop_front();
        uint32_t budget = config_.bytes_per_cycle;
        while (budget > 0 && !queue_.empty()) {
            request& r = requests[queue_.front()];
            if (r.arrival > c) break;
            if (!r.started) {
                if (config_.max_outstanding && in_flight_.size() >= config_.max_outstanding) break;
                r.started = true;
                --waiting_;
                in_flight_.push_back(queue_.front());
            }
            const uint32_t moved = std::min(budget, r.remaining);
            r.remaining -= moved;
            budget -= moved;
            if (r.remaining == 0) {
                r.transferred = true;
                r.complete = c + 1 + config_.latency;
                last_complete_ = std::max(last_complete_, r.complete);
                queue_.pop_front();
            }
        }
        stats_.max_in_flight = std::max<uint64_t>(stats_.max_in_flight, in_flight_.size());
    }
    bool idle() const { return queue_.empty(); }
    // Room in the request queue for one more request this cycle.
    bool has_room() const { return !config_.queue_depth || waiting_ < config_.queue_depth; }
    cycle_count last_complete() const { return last_complete_; }
    const cycle_reference_result::memory& stats() const { return stats_; }

private:
    memory_config config_;
    std::deque<uint32_t> queue_;      // issued, not yet transferred
    std::deque<uint32_t> in_flight_;  // started, data not yet there
    uint32_t waiting_ = 0;            // issued, not yet started
    cycle_count last_complete_ = 0;
    cycle_reference_result::memory stats_;
};

// A batch a unit has started and not yet handed on.
struct held_batch {
    uint32_t block = 0;
    uint64_t items = 0, fragments = 0;
    uint64_t start_tick = 0, end_tick = 0;  // ticks of 1 / lanes cycle
    cycle_count finish = 0;                 // the cycle after its last item entered
    uint64_t issued = 0, left = 0;          // items entered; fragments that left the input FIFO
    uint64_t shift = 0;                     // ticks its items enter late (stalled on a full queue)
    uint32_t cursor = 0;                    // BVF: the next fragment to look at for a fetching one
    uint32_t read_cursor = 0;               // BVF: that fragment's reads already issued
    std::vector<uint32_t> waits_for;        // requests whose data it needs
    size_t waits_done = 0;
};

struct arriving {
    uint32_t block;
    cycle_count at;  // the cycle it reaches the input FIFO
};

class reference_pipeline {
public:
    reference_pipeline(const pipeline_config& config, workload w)
        : w_(std::move(w)),
          memories_{memory_model(config.bvf_memory), memory_model(config.texture_memory),
                    memory_model(config.framebuffer), memory_model(config.depth_buffer)},
          miss_queue_(config.cache.enabled() ? config.cache.miss_queue : 0) {
        const unit_timing* timings[4] = {&config.raster, &config.bvf, &config.vru, &config.iu};
        const uint32_t depths[4] = {0, config.raster_bvf.depth, config.bvf_vru.depth, config.vru_iu.depth};
        const cycle_count hops[4] = {config.latency_of(config.raster_bvf), config.latency_of(config.bvf_vru),
                                     config.latency_of(config.vru_iu), 0};
        for (int u = 0; u < 4; ++u) {
            units_[u].timing = *timings[u];
            units_[u].depth = depths[u];
            units_[u].hop_out = hops[u];
        }
    }

    cycle_reference_result run() {
        cycle_count c = 0;
        for (;; ++c) {
            bool progress = true;
            while (progress) {  // within a cycle, until nothing more can happen in it
                progress = false;
                for (int u = 3; u >= 1; --u) progress |= step_unit(u, c);
                progress |= step_rasterizer(c);
            }
            for (memory_model& m : memories_) m.clock(w_.requests, c);
            account(c);
            if (idle()) break;
        }
        cycle_reference_result r;
        r.cycles_stepped = c + 1;
        // the end of the last pixel write, depth write and batch (texel and depth reads count
        // through the batches that waited for them)
        cycle_count end = std::max({frame_end_, units_[0].free_tick / units_[0].timing.lanes,
                                    memories_[mem_framebuffer].last_complete()});
        for (uint32_t id : depth_writes_) end = std::max(end, w_.requests[id].complete);
        r.frame_cycles = end;
        const uint64_t stepped = c + 1;
        for (int u = 0; u < 4; ++u) {
            unit_state& s = units_[u];
            auto& out = r.units[u];
            const double lanes = s.timing.lanes;
            // cycles after the last one stepped (the final data in flight) are idle with nothing
            // to do; cycles stepped after the frame's end (a last depth read) were idle too
            out.busy = s.busy_ticks / lanes;
            out.blocked = s.blocked_ticks / lanes;
            out.waiting_for_memory = s.memory_ticks / lanes;
            out.starved = s.starved_ticks / lanes + static_cast<double>(end) - static_cast<double>(stepped);
            out.items = s.items;
            out.max_fifo_occupancy = s.max_fifo;
            out.mean_fifo_occupancy = end ? static_cast<double>(s.fifo_residency) / end : 0.0;
        }
        for (int m = 0; m < memory_count; ++m) r.memories[m] = memories_[m].stats();
        return r;
    }

private:
    struct unit_state {
        unit_timing timing;
        uint32_t depth = 0;        // input FIFO, fragments (0 = unbounded)
        cycle_count hop_out = 0;   // cycles to the next unit's input FIFO
        std::deque<arriving> inbox;     // on the hop into the unit, in order
        std::deque<uint32_t> accepted;  // all in the input FIFO, not yet started
        uint64_t fifo = 0;              // fragments in the input FIFO
        std::deque<held_batch> held;    // started, in order
        size_t issuing = 0;             // held[issuing..]: not every item or fragment has entered
        uint64_t free_tick = 0;         // the stage takes its next item from this tick on
        std::deque<std::pair<cycle_count, uint32_t>> posted;  // (cycle, block): writes to issue then
        uint64_t items = 0;
        uint64_t busy_ticks = 0, blocked_ticks = 0, memory_ticks = 0, starved_ticks = 0;
        uint64_t max_fifo = 0, fifo_residency = 0;
        cycle_count stalled_in = ~cycle_count{0};  // the last cycle an item could not enter
    };

    uint64_t items_of(int u, const block_work& b) const {
        switch (u) {
        case 0: return b.depth_tests;
        case 1: return b.fetching;
        case 2: return b.rotations;
        default: return b.fragments;
        }
    }

    // Its output is blocked: a batch it sent has reached the next unit's input FIFO and has not
    // been taken in.
    bool blocked(int u, cycle_count c) const {
        if (u == 3) return false;
        const std::deque<arriving>& next = units_[u + 1].inbox;
        return !next.empty() && next.front().at <= c;
    }

    bool room_for(const unit_state& s, uint64_t n) const {
        if (!s.depth) return true;
        if (n >= s.depth) return s.fifo == 0;  // a FIFO smaller than a batch holds one batch
        return s.fifo + n <= s.depth;
    }

    bool data_in(held_batch& b, cycle_count c) const {
        while (b.waits_done < b.waits_for.size()) {
            const request& r = w_.requests[b.waits_for[b.waits_done]];
            if (!r.transferred || r.complete > c) return false;
            ++b.waits_done;
        }
        return true;
    }

    void start(unit_state& s, held_batch b, cycle_count c) {
        const uint32_t lanes = s.timing.lanes;
        b.start_tick = std::max(c * lanes, s.free_tick);
        b.end_tick = b.start_tick + b.items * s.timing.interval;
        b.finish = (b.end_tick + lanes - 1) / lanes;
        s.free_tick = b.end_tick;
        s.items += b.items;
        s.held.push_back(std::move(b));
        busy_.push_back({&s, s.held.back().start_tick, s.held.back().end_tick});
    }

    // The items (and the fragments leaving the input FIFO with them) that enter the stage in cycle c.
    bool issue(int u, cycle_count c) {
        unit_state& s = units_[u];
        bool progress = false;
        const uint64_t lanes = s.timing.lanes, interval = s.timing.interval;
        for (size_t i = s.issuing; i < s.held.size(); ++i) {
            held_batch& b = s.held[i];
            bool stalled = false;
            while (b.issued < b.items && (b.start_tick + b.shift + b.issued * interval) / lanes <= c) {
                if (u == 1 && !issue_fetch(b, c)) {
                    stall(s, b, c);
                    stalled = true;
                    break;
                }
                ++b.issued;
                progress = true;
            }
            // fragment j leaves with item j x items / n (with none, as the batch starts)
            while (b.left < b.fragments &&
                   (b.items == 0 ? b.start_tick / lanes <= c : b.left * b.items / b.fragments < b.issued)) {
                --s.fifo;
                ++b.left;
                progress = true;
            }
            if (i == s.issuing && b.issued == b.items && b.left == b.fragments) ++s.issuing;
            if (stalled) break;  // the batches behind it wait too
        }
        return progress;
    }

    // The batch's next item cannot enter in cycle c: it and the items after it enter from the
    // next cycle on at the earliest (it tries again then); the stage is free later by as much.
    void stall(unit_state& s, held_batch& b, cycle_count c) {
        const uint64_t lanes = s.timing.lanes;
        const uint64_t want = b.start_tick + b.shift + b.issued * s.timing.interval, need = (c + 1) * lanes;
        const uint64_t d = need - want;
        b.shift += d;
        b.end_tick += d;
        b.finish = (b.end_tick + lanes - 1) / lanes;
        s.free_tick = b.end_tick;
        for (auto span = busy_.rbegin(); span != busy_.rend(); ++span)  // busy up to its turn, again from `need`
            if (span->unit == &s) {
                span->end = want;
                break;
            }
        busy_.push_back({&s, need, b.end_tick});
        s.stalled_in = c;
    }

    // A fill of the texel cache's stream at memory m may be issued in cycle c: fewer than
    // miss_queue fills of that stream have their data still to come.
    bool miss_entry_free(int m, cycle_count c) {
        if (!miss_queue_) return true;
        std::deque<uint32_t>& q = fills_[m];
        while (!q.empty() && w_.requests[q.front()].transferred && w_.requests[q.front()].complete <= c) q.pop_front();
        return q.size() < miss_queue_;
    }

    // The BVF's next fetching fragment enters: its texel reads go to the memories, in order,
    // each once its memory's request queue has room and (a cache fill) its stream's miss queue
    // has a free entry. Returns false when one must wait (the fragment has not entered yet; the
    // reads already issued stay issued).
    bool issue_fetch(held_batch& b, cycle_count c) {
        const block_work& blk = w_.blocks[b.block];
        while (!w_.fragments[blk.first_fragment + b.cursor].fetching) ++b.cursor;
        const fragment_work& f = w_.fragments[blk.first_fragment + b.cursor];
        for (; b.read_cursor < f.reads; ++b.read_cursor) {
            const texel_read& t = w_.reads[f.first_read + b.read_cursor];
            if (t.sends) {
                const int m = w_.requests[t.request].memory;
                if (!memories_[m].has_room() || !miss_entry_free(m, c)) return false;
                memories_[m].issue(w_.requests, t.request, c);
                if (miss_queue_) fills_[m].push_back(t.request);
            }
            b.waits_for.push_back(t.request);
        }
        ++b.cursor;
        b.read_cursor = 0;
        return true;
    }

    bool step_unit(int u, cycle_count c) {
        unit_state& s = units_[u];
        bool progress = false;
        // pixel writes of batches that left the IU this cycle (posted)
        while (!s.posted.empty() && s.posted.front().first <= c) {
            const block_work& blk = w_.blocks[s.posted.front().second];
            for (uint32_t k = 0; k < blk.runs; ++k) {
                request r;
                r.memory = mem_framebuffer;
                r.remaining = w_.run_bytes[blk.first_run + k];
                w_.requests.push_back(r);
                memories_[mem_framebuffer].issue(w_.requests, static_cast<uint32_t>(w_.requests.size() - 1), c);
            }
            s.posted.pop_front();
            progress = true;
        }
        // the oldest batch leaves once its items are in and its data are there (in order)
        while (!s.held.empty() && s.issuing > 0 && c >= s.held.front().finish && data_in(s.held.front(), c)) {
            const cycle_count leave = c + s.timing.latency;
            const uint32_t block = s.held.front().block;
            if (u < 3) {
                units_[u + 1].inbox.push_back({block, leave + s.hop_out});
            } else {
                frame_end_ = std::max(frame_end_, leave);
                s.posted.emplace_back(leave, block);
            }
            s.held.pop_front();
            --s.issuing;
            progress = true;
        }
        // batches that have reached the input FIFO enter it when there is room for all of them
        while (!s.inbox.empty() && s.inbox.front().at <= c && room_for(s, w_.blocks[s.inbox.front().block].fragments)) {
            s.fifo += w_.blocks[s.inbox.front().block].fragments;
            s.accepted.push_back(s.inbox.front().block);
            s.inbox.pop_front();
            progress = true;
        }
        // the stage takes the next batch when it is free, its output is not blocked and every
        // item of the batches before it has entered (one per pass, so that a batch that leaves
        // at once is seen before the next one starts)
        if (!s.accepted.empty() && s.free_tick < (c + 1) * s.timing.lanes && !blocked(u, c) &&
            s.issuing == s.held.size()) {
            held_batch b;
            b.block = s.accepted.front();
            b.items = items_of(u, w_.blocks[b.block]);
            b.fragments = w_.blocks[b.block].fragments;
            s.accepted.pop_front();
            start(s, std::move(b), c);
            progress = true;
        }
        progress |= issue(u, c);
        return progress;
    }

    // The block's depth words, one request per row: read as the block starts (`reader` waits
    // for them), or written back once its tests are done (posted).
    void issue_depth(const block_work& b, cycle_count c, held_batch* reader) {
        for (int y = 0; y < b.region.height; ++y) {
            request r;
            r.memory = mem_depth;
            r.remaining = static_cast<uint32_t>(b.region.width) * depth_word_bytes;
            w_.requests.push_back(r);
            const uint32_t id = static_cast<uint32_t>(w_.requests.size() - 1);
            memories_[mem_depth].issue(w_.requests, id, c);
            if (reader)
                reader->waits_for.push_back(id);
            else
                depth_writes_.push_back(id);
        }
    }

    bool step_rasterizer(cycle_count c) {
        unit_state& s = units_[0];
        bool progress = false;
        // depth write-backs of blocks whose tests are done (posted)
        while (!s.posted.empty() && s.posted.front().first <= c) {
            issue_depth(w_.blocks[s.posted.front().second], c, nullptr);
            s.posted.pop_front();
            progress = true;
        }
        while (!s.held.empty() && s.issuing > 0 && c >= s.held.front().finish && data_in(s.held.front(), c)) {
            const uint32_t block = s.held.front().block;
            if (w_.blocks[block].fragments) units_[1].inbox.push_back({block, c + s.timing.latency + s.hop_out});
            s.held.pop_front();
            --s.issuing;
            progress = true;
        }
        if (next_block_ < w_.blocks.size() && s.free_tick < (c + 1) * s.timing.lanes && !blocked(0, c)) {
            held_batch b;
            b.block = static_cast<uint32_t>(next_block_++);
            const block_work& blk = w_.blocks[b.block];
            b.items = blk.depth_tests;
            issue_depth(blk, c, &b);  // the block's depth words, read as it starts
            start(s, std::move(b), c);
            if (blk.writes_depth) s.posted.emplace_back(s.held.back().finish, s.held.back().block);
            progress = true;
        }
        progress |= issue(0, c);
        return progress;
    }

    // Where cycle c went, for each unit.
    void account(cycle_count c) {
        for (int u = 0; u < 4; ++u) {
            unit_state& s = units_[u];
            const uint64_t lanes = s.timing.lanes;
            uint64_t busy = 0;
            for (const busy_span& b : busy_)
                if (b.unit == &s) {
                    const uint64_t lo = std::max(b.start, c * lanes), hi = std::min(b.end, (c + 1) * lanes);
                    if (hi > lo) busy += hi - lo;
                }
            const uint64_t idle = lanes - std::min(busy, lanes);
            s.busy_ticks += busy;
            if (s.stalled_in == c)  // an item waited for room in a request or miss queue
                s.memory_ticks += idle;
            else if (blocked(u, c))
                s.blocked_ticks += idle;
            else if (!s.held.empty() && s.issuing > 0 && c >= s.held.front().finish && !data_in(s.held.front(), c))
                s.memory_ticks += idle;
            else
                s.starved_ticks += idle;
            s.max_fifo = std::max(s.max_fifo, s.fifo);
            s.fifo_residency += s.fifo;
        }
        busy_.erase(std::remove_if(busy_.begin(), busy_.end(),
                                   [&](const busy_span& b) { return b.end <= (c + 1) * b.unit->timing.lanes; }),
                    busy_.end());
    }

    bool idle() const {
        if (next_block_ < w_.blocks.size()) return false;
        for (const unit_state& s : units_)
            if (!s.inbox.empty() || !s.accepted.empty() || !s.held.empty() || !s.posted.empty()) return false;
        for (const memory_model& m : memories_)
            if (!m.idle()) return false;
        return true;
    }

    struct busy_span {
        const unit_state* unit;
        uint64_t start, end;  // ticks
    };

    workload w_;
    memory_model memories_[memory_count];
    unit_state units_[4];
    std::vector<busy_span> busy_;  // stage occupancies that may still cover a cycle
    size_t next_block_ = 0;
    uint32_t miss_queue_;                // fills in flight at most per texel stream (0 = any number)
    std::deque<uint32_t> fills_[2];      // per texel stream (bvf, texture memory): fills issued, data to come
    cycle_count frame_end_ = 0;          // the IU's last batch
    std::vector<uint32_t> depth_writes_;  // request ids
};

}  // namespace

cycle_reference_result run_cycle_reference(const scene_data& scene, const pipeline_config& config) {
    return run_cycle_reference(cycle_reference_detail::extract_workload(scene, config), config);
}

cycle_reference_result run_cycle_reference(cycle_reference_detail::workload w, const pipeline_config& config) {
    reference_pipeline p(config, std::move(w));
    return p.run();
}

}  // namespace bumpsim
