// The common shell of the units that take fragment batches (BVF, VRU, IU): a target socket
// `in`, a pipeline stage with its next-free time, and counters. A unit says how many items a
// batch occupies it for, does its work (possibly reading memory) and delivers the batch.
//
// Timing of a batch arriving at cycle a (tlm/timing.h):
//   start  = max(a, next free)            occupancy = items x interval / lanes
//   ready  = when the last memory data needed are in (0 = none)
//   leave  = max(start + occupancy, ready) + latency
// The delay returned through `in` is the time until the batch is complete downstream (at the
// framebuffer); the caller does not wait for it.
#pragma once

#include "tlm/fragment_batch.h"
#include "tlm/statistics.h"
#include "tlm/timing.h"
#include "traces/trace_tap.h"

#include <atomic>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <functional>
#include <string>

namespace bumpsim {

class pipeline_unit : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<pipeline_unit> in;

    const pipeline_stage& stage() const { return stage_; }
    uint64_t batches() const { return batches_; }
    uint64_t fragments() const { return fragments_; }
    // fragments(), readable from another thread while the simulation runs (a progress display).
    uint64_t fragments_done() const { return fragments_done_.load(std::memory_order_relaxed); }
    // busy_cycles, utilization, batches, fragments, items (under the unit's group)
    void register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles,
                        const std::string& item_unit) const;
    // Report every batch to `tap` (nullptr: none) as unit `id`; before sc_start() (docs/traces.md).
    void trace_to(trace_tap* tap, trace_unit id) {
        tap_ = tap;
        tap_id_ = id;
    }

protected:
    pipeline_unit(sc_core::sc_module_name name, const clock_domain& clock, const unit_timing& timing);

    virtual uint64_t work_items(const fragment_batch& batch) const = 0;
    // The unit's arithmetic on the batch; returns when memory data it needed are in (0: none).
    virtual cycle_count process(fragment_batch& batch, const stage_slot& slot) = 0;
    // Hand the batch on at cycle `leave`; returns the cycle it is complete downstream.
    virtual cycle_count deliver(tlm::tlm_generic_payload& payload, fragment_batch& batch,
                                cycle_count leave) = 0;

    const clock_domain& clock_;
    pipeline_stage stage_;

private:
    void b_transport(tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
    uint64_t batches_ = 0, fragments_ = 0;
    std::atomic<uint64_t> fragments_done_{0};
    trace_tap* tap_ = nullptr;
    trace_unit tap_id_ = trace_unit::bvf;
};

// Send a batch through an initiator socket at cycle `at`; returns the cycle it completes.
cycle_count send_batch(tlm::tlm_initiator_socket<>& out, const clock_domain& clock,
                       tlm::tlm_generic_payload& payload, cycle_count at);

}  // namespace bumpsim
