// The timing model: cycles of one clock, pipelined stages that keep their own next-free time,
// and memory channels with a latency and a bandwidth. No wait() anywhere: a stage computes
// when a batch starts and leaves, and the TLM delays carry those times (STYLE.md 6, 7).
#pragma once

#include <systemc>

#include <algorithm>
#include <cstdint>

namespace bumpsim {

using cycle_count = uint64_t;  // clock cycles, absolute (since time 0) or a duration
using byte_count = uint64_t;

// A unit's pipeline: a batch's items (fragments, or rotations for the VRU) enter at one per
// `interval` cycles on each of `lanes` lanes; each item spends `latency` cycles in flight.
struct unit_timing {
    cycle_count latency = 1;
    cycle_count interval = 1;
    uint32_t lanes = 1;
};

// The one clock: conversion between cycles and SystemC time.
class clock_domain {
public:
    explicit clock_domain(double mhz)
        : mhz_(mhz), period_ps_(static_cast<uint64_t>(1e6 / mhz + 0.5)) {}
    double mhz() const { return mhz_; }
    sc_core::sc_time period() const { return sc_core::sc_time::from_value(period_ps_ * ps_units()); }
    // Absolute cycle of the time `delay` after now.
    cycle_count at(const sc_core::sc_time& delay) const {
        return (sc_core::sc_time_stamp() + delay).value() / (period_ps_ * ps_units());
    }
    // The delay from now until absolute cycle c (never negative).
    sc_core::sc_time delay_until(cycle_count c) const {
        const sc_core::sc_time t = sc_core::sc_time::from_value(c * period_ps_ * ps_units());
        const sc_core::sc_time now = sc_core::sc_time_stamp();
        return t > now ? t - now : sc_core::SC_ZERO_TIME;
    }
    sc_core::sc_time duration(cycle_count c) const {
        return sc_core::sc_time::from_value(c * period_ps_ * ps_units());
    }
    double nanoseconds(cycle_count c) const { return c * 1e3 / mhz_; }

private:
    // SystemC time units per picosecond (1 at the default resolution).
    static uint64_t ps_units() {
        static const uint64_t u = sc_core::sc_time(1, sc_core::SC_PS).value();
        return u;
    }
    double mhz_;
    uint64_t period_ps_;
};

// When a batch occupies a stage. Times in whole cycles; `start_ticks` keeps the fraction.
struct stage_slot {
    uint64_t start_ticks = 0;  // 1 tick = 1 / lanes cycle
    cycle_count finish = 0;    // the cycle the last item has entered (before the latency)
};

// A pipelined stage. Its next-free time is kept in ticks of 1 / lanes cycle, so that a batch
// whose item count is not a multiple of the lanes loses nothing to rounding: a long run of
// batches takes exactly items x interval / lanes cycles.
class pipeline_stage {
public:
    explicit pipeline_stage(const unit_timing& t) : timing_(t) {}

    // A batch of `items` arriving at cycle `arrival`.
    stage_slot occupy(cycle_count arrival, uint64_t items) {
        stage_slot s;
        s.start_ticks = std::max(arrival * timing_.lanes, next_free_ticks_);
        next_free_ticks_ = s.start_ticks + items * timing_.interval;
        busy_ticks_ += items * timing_.interval;
        items_ += items;
        s.finish = ceil_cycles(next_free_ticks_);
        return s;
    }
    // The cycle item i of the batch enters the stage.
    cycle_count issue(const stage_slot& s, uint64_t i) const {
        return (s.start_ticks + i * timing_.interval) / timing_.lanes;
    }
    // The cycle the stage can take new work (rounded down: the fraction is kept inside).
    cycle_count next_free() const { return next_free_ticks_ / timing_.lanes; }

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

// A memory port: requests are served in arrival order at `bytes_per_cycle`, and each one's
// data are there `latency` cycles after its last byte was transferred (a pipelined memory:
// latency overlaps, bandwidth does not). Time kept in ticks of 1 / bytes_per_cycle cycle.
class memory_channel {
public:
    memory_channel(cycle_count latency, uint32_t bytes_per_cycle)
        : latency_(latency), bytes_per_cycle_(bytes_per_cycle) {}

    // The cycle the data of a request of `bytes` arriving at `arrival` are complete.
    cycle_count access(cycle_count arrival, byte_count bytes) {
        const uint64_t start = std::max(arrival * bytes_per_cycle_, next_free_ticks_);
        next_free_ticks_ = start + bytes;
        busy_ticks_ += bytes;
        return (next_free_ticks_ + bytes_per_cycle_ - 1) / bytes_per_cycle_ + latency_;
    }
    double busy_cycles() const { return static_cast<double>(busy_ticks_) / bytes_per_cycle_; }
    cycle_count latency() const { return latency_; }
    uint32_t bytes_per_cycle() const { return bytes_per_cycle_; }

private:
    cycle_count latency_;
    uint32_t bytes_per_cycle_;
    uint64_t next_free_ticks_ = 0;
    uint64_t busy_ticks_ = 0;
};

}  // namespace bumpsim
