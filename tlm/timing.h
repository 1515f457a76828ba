// The timing model: cycles of one clock, pipelined stages that keep their own next-free time,
// and memory channels with a latency and a bandwidth. No wait() anywhere: a stage computes
// when a batch starts and leaves, and the TLM delays carry those times (STYLE.md 6, 7).
#pragma once

#include <systemc>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bumpsim {

using cycle_count = uint64_t;  // clock cycles, absolute (since time 0) or a duration
using byte_count = uint64_t;

// A queue of cycles that never decrease (completions, stage entries): pushed at the back,
// dropped from the front once past. A ring that grows to the most it held at once: no
// allocation in steady state.
class cycle_queue {
public:
    void push(cycle_count c) {
        if (size_ == capacity_) grow();
        ring_[(head_ + size_) & (capacity_ - 1)] = c;
        ++size_;
    }
    // Drop the cycles at or before c; returns how many are left. (Head and size are kept in
    // locals: a store to the ring's words could otherwise alias them at every step.)
    size_t drop_through(cycle_count c) {
        size_t head = head_, size = size_;
        const size_t mask = capacity_ - 1;
        const cycle_count* ring = ring_.data();
        while (size && ring[head] <= c) {
            head = (head + 1) & mask;
            --size;
        }
        head_ = head;
        size_ = size;
        return size;
    }
    size_t size() const { return size_; }

private:
    void grow() {
        std::vector<cycle_count> r(capacity_ ? capacity_ * 2 : 64);  // a power of two
        for (size_t i = 0; i < size_; ++i) r[i] = ring_[(head_ + i) & (capacity_ - 1)];
        ring_.swap(r);
        capacity_ = ring_.size();
        head_ = 0;
    }
    std::vector<cycle_count> ring_;
    size_t capacity_ = 0;  // ring_.size()
    size_t head_ = 0, size_ = 0;
};

// A unit's pipeline: a batch's items (fragments, or rotations for the VRU) enter at one per
// `interval` cycles on each of `lanes` lanes; each item spends `latency` cycles in flight.
struct unit_timing {
    cycle_count latency = 1;
    cycle_count interval = 1;
    uint32_t lanes = 1;
};

// The one clock: conversion between cycles and SystemC time. The shell keeps its times in
// integer cycles and converts only at a socket (a b_transport's delay); the current time is
// read inline (the simulation context's time stamp, what sc_time_stamp() returns, without the
// library call).
class clock_domain {
public:
    explicit clock_domain(double mhz)
        : mhz_(mhz), period_ps_(static_cast<uint64_t>(1e6 / mhz + 0.5)) {}
    double mhz() const { return mhz_; }
    sc_core::sc_time period() const { return sc_core::sc_time::from_value(unit()); }
    // Absolute cycle of the time `delay` after now.
    cycle_count at(const sc_core::sc_time& delay) const { return (now_value() + delay.value()) / unit(); }
    // The delay from now until absolute cycle c (never negative).
    sc_core::sc_time delay_until(cycle_count c) const {
        const uint64_t t = c * unit(), now = now_value();
        return t > now ? sc_core::sc_time::from_value(t - now) : sc_core::SC_ZERO_TIME;
    }
    // Cycle c, or the current cycle if c is already past: at(delay_until(c)) without the
    // conversions (one multiplication when c is not past).
    cycle_count not_before_now(cycle_count c) const {
        const uint64_t now = now_value(), u = unit();
        return c * u >= now ? c : now / u;
    }
    sc_core::sc_time duration(cycle_count c) const { return sc_core::sc_time::from_value(c * unit()); }
    double nanoseconds(cycle_count c) const { return c * 1e3 / mhz_; }

private:
    // SystemC time units per picosecond (1 at the default resolution).
    static uint64_t ps_units() {
        static const uint64_t u = sc_core::sc_time(1, sc_core::SC_PS).value();
        return u;
    }
    // SystemC time units per cycle.
    uint64_t unit() const { return period_ps_ * ps_units(); }
    // sc_time_stamp().value(), inline.
    static uint64_t now_value() { return sc_core::sc_get_curr_simcontext()->time_stamp().value(); }
    double mhz_;
    uint64_t period_ps_;
};

// When a batch occupies a stage. Times in whole cycles; `start_ticks` keeps the fraction.
struct stage_slot {
    uint64_t start_ticks = 0;  // 1 tick = 1 / lanes cycle
    uint64_t end_ticks = 0;    // the last item has entered
    cycle_count finish = 0;    // the cycle the last item has entered (before the latency)
    // Items that could not enter when their turn came (a full memory request queue or texel
    // miss queue, pipeline_stage::stall): from item `first` on, every item enters `shift`
    // ticks later than its turn. In item order; empty when nothing stalled.
    struct stall_point {
        uint64_t first, shift;
    };
    std::vector<stall_point> stalls;
    uint64_t stalled_ticks() const { return stalls.empty() ? 0 : stalls.back().shift; }
};

// A pipelined stage. Its next-free time is kept in ticks of 1 / lanes cycle, so that a batch
// whose item count is not a multiple of the lanes loses nothing to rounding: a long run of
// batches takes exactly items x interval / lanes cycles.
class pipeline_stage {
public:
    explicit pipeline_stage(const unit_timing& t) : timing_(t) {}

    // A batch of `items` arriving at cycle `arrival` occupies slot `s` (its stall list is
    // emptied, its storage kept: a unit reuses one slot, no allocation per batch).
    void occupy(stage_slot& s, cycle_count arrival, uint64_t items) {
        s.stalls.clear();
        s.start_ticks = std::max(arrival * timing_.lanes, next_free_ticks_);
        next_free_ticks_ = s.start_ticks + items * timing_.interval;
        s.end_ticks = next_free_ticks_;
        busy_ticks_ += items * timing_.interval;
        items_ += items;
        s.finish = ceil_cycles(next_free_ticks_);
    }
    // The cycle item i of the batch enters the stage.
    cycle_count issue(const stage_slot& s, uint64_t i) const { return issue_ticks(s, i) / timing_.lanes; }
    uint64_t issue_ticks(const stage_slot& s, uint64_t i) const {
        uint64_t shift = 0;
        for (auto p = s.stalls.rbegin(); p != s.stalls.rend(); ++p)
            if (p->first <= i) {
                shift = p->shift;
                break;
            }
        return s.start_ticks + i * timing_.interval + shift;
    }
    // Item i of the batch just occupied (the last slot) could not enter before cycle c: it and
    // every later item enter later; the stage is free later by as much.
    void stall(stage_slot& s, uint64_t i, cycle_count c) {
        const uint64_t want = issue_ticks(s, i), need = c * timing_.lanes;
        if (need <= want) return;
        const uint64_t d = need - want;
        if (!s.stalls.empty() && s.stalls.back().first == i)
            s.stalls.back().shift += d;
        else
            s.stalls.push_back({i, s.stalled_ticks() + d});
        s.end_ticks += d;
        s.finish = ceil_cycles(s.end_ticks);
        next_free_ticks_ = std::max(next_free_ticks_, s.end_ticks);
    }
    // The cycle the stage can take new work (rounded down: the fraction is kept inside).
    cycle_count next_free() const { return next_free_ticks_ / timing_.lanes; }
    uint64_t next_free_ticks() const { return next_free_ticks_; }
    // Back-pressure: the stage takes no new work before cycle c (its output is not yet taken).
    void hold_until(cycle_count c) { next_free_ticks_ = std::max(next_free_ticks_, c * timing_.lanes); }

    const unit_timing& timing() const { return timing_; }
    double busy_cycles() const { return static_cast<double>(busy_ticks_) / timing_.lanes; }
    uint64_t items() const { return items_; }

private:
    cycle_count ceil_cycles(uint64_t ticks) const { return (ticks + timing_.lanes - 1) / timing_.lanes; }
    unit_timing timing_;
    uint64_t next_free_ticks_ = 0;
    uint64_t busy_ticks_ = 0;
    uint64_t items_ = 0;
};

// Where a stage's time went, as a partition of [0, frame end) in ticks of 1 / lanes cycle:
// busy (taking items), blocked (its output not taken: back-pressure), waiting for memory (idle
// while data of a batch it holds are outstanding), starved (idle with nothing to do: input
// empty). An idle gap is blocked first, up to the hold; then waiting for memory, up to the
// data of the batches before it; the rest is starved.
struct stall_breakdown {
    double busy = 0, blocked = 0, memory = 0, starved = 0;  // cycles
};

class stall_account {
public:
    explicit stall_account(uint32_t lanes) : lanes_(lanes) {}

    // An idle gap [from, to) split in ticks: blocked [from, blocked_to), waiting for memory
    // [blocked_to, memory_to), starved [memory_to, to) (what a trace shows, traces/trace_tap.h).
    struct gap {
        uint64_t from, blocked_to, memory_to, to;
    };

    // The stage may not start new work before cycle c (back-pressure).
    void hold(cycle_count c) { hold_ticks_ = std::max(hold_ticks_, c * lanes_); }
    // A batch occupied the stage over ticks [start, end), of which `stalled` ticks its items
    // waited to enter (a full request or miss queue: waiting for memory); its memory data were
    // in at cycle `ready`. Returns the idle gap before it.
    gap batch(uint64_t start_ticks, uint64_t end_ticks, cycle_count ready, uint64_t stalled = 0) {
        const gap g = split(start_ticks);
        add(g, totals_);
        totals_[0] += end_ticks - start_ticks - stalled;
        totals_[2] += stalled;
        end_ticks_ = end_ticks;
        ready_ticks_ = std::max(ready_ticks_, ready * lanes_);
        return g;
    }
    // The idle gap after the last batch of a frame that ended at cycle `frame_end`.
    gap last_gap(cycle_count frame_end) const { return split(std::max(frame_end * lanes_, end_ticks_)); }
    // The breakdown of a frame that ended at cycle `frame_end`.
    stall_breakdown at(cycle_count frame_end) const {
        uint64_t t[4] = {totals_[0], totals_[1], totals_[2], totals_[3]};
        add(last_gap(frame_end), t);
        const double l = lanes_;
        return {t[0] / l, t[1] / l, t[2] / l, t[3] / l};
    }
    uint32_t lanes() const { return lanes_; }

private:
    // The idle gap from the last batch's end to `to`.
    gap split(uint64_t to) const {
        const uint64_t end = std::min(end_ticks_, to), gap_ticks = to - end;
        const uint64_t blocked = std::min(gap_ticks, hold_ticks_ > end ? hold_ticks_ - end : 0);
        const uint64_t from = end + blocked;
        const uint64_t memory = std::min(gap_ticks - blocked, ready_ticks_ > from ? ready_ticks_ - from : 0);
        return {end, from, from + memory, to};
    }
    static void add(const gap& g, uint64_t* t) {
        t[1] += g.blocked_to - g.from;
        t[2] += g.memory_to - g.blocked_to;
        t[3] += g.to - g.memory_to;
    }
    uint32_t lanes_;
    uint64_t hold_ticks_ = 0, end_ticks_ = 0, ready_ticks_ = 0;
    uint64_t totals_[4] = {};  // busy, blocked, memory, starved
};

// A memory port: requests are served in arrival order at `bytes_per_cycle`, and each one's
// data are there `latency` cycles after its last byte was transferred (a pipelined memory:
// latency overlaps, bandwidth does not). Time kept in ticks of 1 / bytes_per_cycle cycle.
// With `max_outstanding` K > 0 at most K requests are in flight: request i starts its transfer
// no earlier than request i - K completed (K requests over a latency L sustain K / (L + transfer)
// requests per cycle). 0 = unbounded. Requests that cannot start wait in the port's queue.
// With `queue_depth` Q > 0 at most Q requests wait (arrived, transfer not started): request i
// is taken into the queue no earlier than the cycle after request i - Q started its transfer,
// and the requester waits until then (it learns the cycle from access()'s `accepted`).
class memory_channel {
public:
    memory_channel(cycle_count latency, uint32_t bytes_per_cycle, uint32_t max_outstanding = 0,
                   uint32_t queue_depth = 0)
        : latency_(latency), bytes_per_cycle_(bytes_per_cycle), max_outstanding_(max_outstanding),
          queue_depth_(queue_depth) {
        if (max_outstanding_) completions_.assign(max_outstanding_, 0);
        if (queue_depth_) starts_.assign(queue_depth_, 0);
        if ((bytes_per_cycle_ & (bytes_per_cycle_ - 1)) == 0)
            while ((1u << tick_shift_) < bytes_per_cycle_) ++tick_shift_;
        else
            tick_shift_ = no_shift;
    }

    // The cycle the data of a request of `bytes` arriving at `arrival` are complete;
    // `accepted` (optional) receives the cycle the request queue took it.
    // `started` (optional) the cycle its transfer started.
    cycle_count access(cycle_count arrival, byte_count bytes, cycle_count* accepted = nullptr,
                       cycle_count* started = nullptr) {
        if (queue_depth_ && requests_ >= queue_depth_)
            arrival = std::max(arrival, starts_[queue_slot_] + 1);
        if (accepted) *accepted = arrival;
        uint64_t start = std::max(arrival * bytes_per_cycle_, next_free_ticks_);
        if (max_outstanding_) start = std::max(start, completions_[outstanding_slot_] * bytes_per_cycle_);
        next_free_ticks_ = start + bytes;
        busy_ticks_ += bytes;
        const cycle_count complete = cycles(next_free_ticks_ + bytes_per_cycle_ - 1) + latency_;
        const cycle_count start_cycle = cycles(start);
        if (max_outstanding_) {  // request i - K's slot, now request i's
            completions_[outstanding_slot_] = complete;
            if (++outstanding_slot_ == max_outstanding_) outstanding_slot_ = 0;
        }
        if (queue_depth_) {
            starts_[queue_slot_] = start_cycle;
            if (++queue_slot_ == queue_depth_) queue_slot_ = 0;
        }
        account(arrival, start_cycle, complete);
        if (started) *started = start_cycle;
        ++requests_;
        return complete;
    }
    double busy_cycles() const { return static_cast<double>(busy_ticks_) / bytes_per_cycle_; }
    cycle_count latency() const { return latency_; }
    uint32_t bytes_per_cycle() const { return bytes_per_cycle_; }
    uint32_t max_outstanding() const { return max_outstanding_; }
    uint32_t queue_depth() const { return queue_depth_; }

    uint64_t requests() const { return requests_; }
    // Sum over requests of (completion - transfer start): mean in flight = this / frame cycles (Little).
    uint64_t residency_cycles() const { return residency_; }
    // Sum over requests of (transfer start - arrival): the cycles requests waited in the queue
    // for bandwidth or for a free outstanding slot.
    uint64_t queueing_cycles() const { return queueing_; }
    // The most requests in flight (transfer started, data not yet complete) seen by a request as
    // its transfer starts, itself included (at most max_outstanding when bounded).
    uint64_t max_in_flight() const { return max_in_flight_; }
    // in_flight_histogram()[k]: requests that found k others in flight as they started (last bucket: k or more).
    static constexpr size_t histogram_buckets = 17;
    const uint64_t* in_flight_histogram() const { return histogram_; }

private:
    // Whole cycles of `ticks` (rounded down): a shift for a power-of-two bandwidth, else a division.
    cycle_count cycles(uint64_t ticks) const {
        return tick_shift_ != no_shift ? ticks >> tick_shift_ : ticks / bytes_per_cycle_;
    }
    // Starts and completions never decrease (served in order, one latency): a FIFO of the
    // requests still in flight gives their number as each one starts.
    void account(cycle_count arrival, cycle_count start, cycle_count complete) {
        const uint64_t others = in_flight_.drop_through(start);
        in_flight_.push(complete);
        max_in_flight_ = std::max(max_in_flight_, others + 1);
        ++histogram_[std::min<uint64_t>(others, histogram_buckets - 1)];
        residency_ += complete - start;
        queueing_ += start > arrival ? start - arrival : 0;
    }

    cycle_count latency_;
    uint32_t bytes_per_cycle_;
    uint32_t max_outstanding_;
    uint32_t queue_depth_;
    static constexpr uint32_t no_shift = 64;
    uint32_t tick_shift_ = 0;  // log2(bytes_per_cycle), or no_shift when it is not a power of two
    uint64_t next_free_ticks_ = 0;
    uint64_t busy_ticks_ = 0;
    std::vector<cycle_count> completions_;  // ring: completion of the last K requests
    std::vector<cycle_count> starts_;       // ring: transfer start of the last Q requests
    uint32_t outstanding_slot_ = 0, queue_slot_ = 0;  // = requests % K, requests % Q
    uint64_t requests_ = 0, residency_ = 0, queueing_ = 0, max_in_flight_ = 0;
    cycle_queue in_flight_;  // completions of the requests in flight
    uint64_t histogram_[histogram_buckets] = {};
};

}  // namespace bumpsim
