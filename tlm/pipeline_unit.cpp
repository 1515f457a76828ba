#include "tlm/pipeline_unit.h"

#include <algorithm>

namespace bumpsim {

pipeline_unit::pipeline_unit(sc_core::sc_module_name name, const clock_domain& clock,
                             const unit_timing& timing)
    : sc_module(name), in("in"), clock_(clock), stage_(timing) {
    in.register_b_transport(this, &pipeline_unit::b_transport);
}

void pipeline_unit::b_transport(tlm::tlm_generic_payload& payload, sc_core::sc_time& delay) {
    fragment_batch& batch = batch_of(payload);
    const cycle_count arrival = clock_.at(delay);
    const uint64_t items = work_items(batch);
    const stage_slot slot = stage_.occupy(arrival, items);
    const cycle_count ready = process(batch, slot);
    const cycle_count leave = std::max(slot.finish, ready) + stage_.timing().latency;
    ++batches_;
    fragments_ += batch.fragments.size();
    fragments_done_.store(fragments_, std::memory_order_relaxed);
    if (tap_)  // trace tap (docs/traces.md)
        tap_->on_batch({tap_id_, batch.block, static_cast<uint32_t>(batch.fragments.size()), items, arrival,
                        slot.start_ticks / stage_.timing().lanes, stage_.next_free(), slot.finish, ready, leave});
    const cycle_count done = deliver(payload, batch, leave);
    delay = clock_.delay_until(done);
    payload.set_response_status(tlm::TLM_OK_RESPONSE);
}

void pipeline_unit::register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles,
                                   const std::string& item_unit) const {
    g.add_real("busy_cycles", [this] { return stage_.busy_cycles(); }, "cycles",
               "cycles the unit's lanes were taking items: items x interval / lanes");
    g.add_real("utilization", [this, frame_cycles] {
        const cycle_count c = frame_cycles();
        return c ? stage_.busy_cycles() / c : 0.0;
    }, "fraction", "busy_cycles / frame.cycles (1 = the bottleneck, never idle)");
    g.add_counter("batches", &batches_, "batches", "fragment batches processed");
    g.add_counter("fragments", &fragments_, "fragments", "fragments processed");
    g.add("items", item_unit, "work items the stage was occupied for (" + item_unit + ")",
          [this] { return stat_value::of(stage_.items()); });
}

cycle_count send_batch(tlm::tlm_initiator_socket<>& out, const clock_domain& clock,
                       tlm::tlm_generic_payload& payload, cycle_count at) {
    sc_core::sc_time delay = clock.delay_until(at);
    payload.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    out->b_transport(payload, delay);
    if (payload.is_response_error())
        SC_REPORT_FATAL("bumpsim/pipeline", ("batch transport failed: " + payload.get_response_string()).c_str());
    return clock.at(delay);
}

}  // namespace bumpsim
