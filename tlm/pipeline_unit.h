// The common shell of the units that take fragment batches (BVF, VRU, IU): a target socket
// `in`, a pipeline stage with its next-free time, and counters. A unit says how many items a
// batch occupies it for, does its work (possibly reading memory) and delivers the batch.
//
// Timing of a batch arriving at cycle a (tlm/timing.h):
//   start  = max(a, next free)            occupancy = items x interval / lanes
//   ready  = when the last memory data needed are in (0 = none)
//   leave  = max(start + occupancy, ready) + latency
// Back-pressure (docs/pipeline.md, "Timing model"): the batch first enters the unit's input
// FIFO (tlm/fifo.h, depth `hop.<from>_<to>.depth` fragments, 0 = unbounded): start is then
// max(accepted, next free). When the next unit accepts a batch later than it was offered
// (leave + hop latency), the unit is blocked from the offer to the acceptance: it starts no
// new batch in that interval (tlm/fifo.h output_blocking; a started batch runs on).
// The delay returned through `in` is the time the batch was accepted (the base protocol's
// meaning); the cycle the batch is complete at the framebuffer travels in the batch.
#pragma once

#include "tlm/fifo.h"
#include "tlm/fragment_batch.h"
#include "tlm/pipeline_component.h"

#include <atomic>
#include <systemc>
#include <tlm>

#include <functional>
#include <string>

namespace bumpsim {

class pipeline_unit : public sc_core::sc_module, public pipeline_component {
public:
    batch_in_socket<pipeline_unit> in;

    const pipeline_stage& stage() const { return stage_; }
    uint64_t batches() const { return batches_; }
    uint64_t fragments() const { return fragments_; }
    // fragments(), readable from another thread while the simulation runs (a progress display).
    uint64_t fragments_done() const { return fragments_done_.load(std::memory_order_relaxed); }
    const batch_fifo& input_fifo() const { return fifo_; }
    component_kind role() const override { return component_kind::unit; }
    // Report every batch to `tap` (nullptr: none) as unit `source`; before sc_start() (docs/traces.md).
    void trace_to(trace_tap* tap, uint8_t source) override {
        tap_ = tap;
        tap_id_ = source;
    }
    void trace_frame_end(cycle_count frame_end) override;

protected:
    // `input_depth`: the input FIFO's depth in fragments (0 = unbounded); `output_hop_latency`:
    // cycles of the hop to the next unit (send()).
    pipeline_unit(sc_core::sc_module_name name, const clock_domain& clock, const unit_timing& timing,
                  uint32_t input_depth, cycle_count output_hop_latency);

    // busy_cycles, utilization, batches, fragments, items (in `item_unit`), stall breakdown and
    // input FIFO: the statistics every unit has; a unit's register_stats adds its own after them.
    void register_unit_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles,
                             stat_unit item_unit) const;

    virtual uint64_t work_items(const fragment_batch& batch) const = 0;
    // The unit's arithmetic on the batch; returns when memory data it needed are in (0: none).
    // A unit whose items must wait to enter moves them on with stage_.stall(slot, ...).
    virtual cycle_count process(fragment_batch& batch, stage_slot& slot) = 0;
    // Hand the batch on at cycle `leave`; returns the cycle the next unit accepted it (`leave`
    // for the last unit, which sets batch.completed).
    virtual cycle_count deliver(tlm::tlm_generic_payload& payload, fragment_batch& batch,
                                cycle_count leave) = 0;
    // Send the batch down `out` after the output hop; returns when the next unit accepted it.
    cycle_count send(batch_initiator_socket& out, tlm::tlm_generic_payload& payload, cycle_count leave);
    // A batch that would start at `start_ticks` waits while the unit's output is blocked.
    void hold_while_blocked(uint64_t start_ticks);

    const clock_domain& clock_;
    pipeline_stage stage_;
    stall_account stalls_;

private:
    void b_transport(tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
    stage_slot slot_;  // the batch in hand's (reused)
    batch_fifo fifo_;
    output_blocking blocking_;
    cycle_count output_hop_latency_;
    cycle_count offered_ = 0;  // set by send(): when the batch reached the next unit's input
    uint64_t batches_ = 0, fragments_ = 0;
    std::atomic<uint64_t> fragments_done_{0};
    uint64_t blocked_cycles_ = 0, memory_wait_cycles_ = 0;
    trace_tap* tap_ = nullptr;
    uint8_t tap_id_ = 0;
};

// The stall breakdown (tlm/timing.h stall_account) and an input FIFO's occupancy, as statistics.
void register_stall_stats(stat_group& g, const stall_account& s, const std::function<cycle_count()>& frame_cycles);
void register_fifo_stats(stat_group& g, const batch_fifo& f, const std::function<cycle_count()>& frame_cycles);

// A batch to a trace tap (docs/traces.md): the idle gap `before` it and its own stalls
// (traces/trace_tap.h stall_record), then the batch with its busy_end; times in whole cycles
// (ticks of 1 / lanes cycle rounded down).
void trace_gap(trace_tap* tap, uint8_t unit, uint32_t lanes, const stall_account::gap& g);
void trace_batch(trace_tap* tap, uint8_t unit, uint32_t lanes, const stall_account::gap& before,
                 const stage_slot& slot, batch_record b);

// Send a batch through a batch socket at cycle `at`; returns the cycle the target accepted it.
// `offered` (optional) receives the cycle it reached the target (`at`, or now if later).
cycle_count send_batch(batch_initiator_socket& out, const clock_domain& clock,
                       tlm::tlm_generic_payload& payload, cycle_count at, cycle_count* offered = nullptr);

}  // namespace bumpsim
