#include "tlm/pipeline_unit.h"

#include <algorithm>

namespace bumpsim {

pipeline_unit::pipeline_unit(sc_core::sc_module_name name, const clock_domain& clock,
                             const unit_timing& timing, uint32_t input_depth, cycle_count output_hop_latency)
    : sc_module(name),
      in("in"),
      clock_(clock),
      stage_(timing),
      stalls_(timing.lanes),
      fifo_(input_depth),
      output_hop_latency_(output_hop_latency) {
    in.register_b_transport(this, &pipeline_unit::b_transport);
}

void pipeline_unit::b_transport(tlm::tlm_generic_payload& payload, sc_core::sc_time& delay) {
    fragment_batch& batch = batch_of(payload);
    const cycle_count arrival = clock_.at(delay);
    const uint64_t n = batch.size();
    const cycle_count accepted = fifo_.accept(arrival, n);
    const uint64_t items = work_items(batch);
    hold_while_blocked(std::max(accepted * stage_.timing().lanes, stage_.next_free_ticks()));
    stage_slot& slot = slot_;
    stage_.occupy(slot, accepted, items);
    const cycle_count ready = process(batch, slot);
    const uint32_t lanes = stage_.timing().lanes;
    const auto entry = [&](uint64_t j) { return stage_.issue(slot, j * items / n); };  // with item j x items / n
    fifo_.started(n, entry);
    if (tap_) {  // trace tap (docs/traces.md): the batch in, its fragments out (one change per cycle)
        tap_->on_fifo({tap_id_, accepted, static_cast<int64_t>(n)});
        int64_t leaving = 0;  // fragments leaving the FIFO at cycle `left`
        cycle_count left = 0;
        for (uint64_t j = 0; j < n; ++j) {
            const cycle_count c = entry(j);
            if (leaving && c != left) {
                tap_->on_fifo({tap_id_, left, -leaving});
                leaving = 0;
            }
            left = c;
            ++leaving;
        }
        if (leaving) tap_->on_fifo({tap_id_, left, -leaving});
    }
    const cycle_count leave = std::max(slot.finish, ready) + stage_.timing().latency;
    const stall_account::gap idle = stalls_.batch(slot.start_ticks, slot.end_ticks, ready, slot.stalled_ticks());
    ++batches_;
    fragments_ += n;
    fragments_done_.store(fragments_, std::memory_order_relaxed);
    if (tap_)  // trace tap (docs/traces.md)
        trace_batch(tap_, tap_id_, lanes, idle, slot,
                    {tap_id_, batch.block, static_cast<uint32_t>(n), items, arrival, slot.start_ticks / lanes,
                     stage_.next_free(), slot.finish, ready, leave});
    offered_ = leave;
    const cycle_count taken = deliver(payload, batch, leave);
    blocking_.sent(offered_, taken);  // back-pressure when the next unit's FIFO was full
    delay = clock_.delay_until(accepted);
    payload.set_response_status(tlm::TLM_OK_RESPONSE);
}

void pipeline_unit::trace_frame_end(cycle_count frame_end) {
    if (tap_) trace_gap(tap_, tap_id_, stage_.timing().lanes, stalls_.last_gap(frame_end));
}

void trace_gap(trace_tap* tap, uint8_t unit, uint32_t lanes, const stall_account::gap& g) {
    if (g.to > g.from) tap->on_stall({unit, g.from / lanes, g.blocked_to / lanes, g.memory_to / lanes, g.to / lanes});
}

void trace_batch(trace_tap* tap, uint8_t unit, uint32_t lanes, const stall_account::gap& before,
                 const stage_slot& slot, batch_record b) {
    trace_gap(tap, unit, lanes, before);
    const uint64_t busy_end = slot.end_ticks - slot.stalled_ticks();
    b.busy_end = busy_end / lanes;
    tap->on_batch(b);
    if (slot.stalled_ticks())  // the items' waits inside the batch, shown at the end of its occupancy
        tap->on_stall({unit, b.busy_end, b.busy_end, slot.end_ticks / lanes, slot.end_ticks / lanes});
}

void pipeline_unit::hold_while_blocked(uint64_t start_ticks) {
    const uint32_t lanes = stage_.timing().lanes;
    const uint64_t free = blocking_.first_free(start_ticks, lanes);
    if (free > start_ticks) {  // whole cycles: the end of a blocked interval
        stage_.hold_until(free / lanes);
        stalls_.hold(free / lanes);
    }
}

cycle_count pipeline_unit::send(batch_initiator_socket& out, tlm::tlm_generic_payload& payload, cycle_count leave) {
    cycle_count offered = 0;
    const cycle_count taken = send_batch(out, clock_, payload, leave + output_hop_latency_, &offered);
    offered_ = offered;
    return taken;
}

void pipeline_unit::register_unit_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles,
                                        stat_unit item_unit) const {
    add_busy_stats(g, [this] { return stage_.busy_cycles(); }, frame_cycles,
                   "cycles the unit's lanes were taking items: items x interval / lanes",
                   "busy_cycles / frame.cycles (1 = the bottleneck, never idle)");
    g.add("batches", stat_unit::batches, "fragment batches processed", &batches_);
    g.add("fragments", stat_unit::fragments, "fragments processed", &fragments_);
    g.add("items", item_unit, std::string("work items the stage was occupied for (") + unit_text(item_unit) + ")",
          [this] { return stage_.items(); });
    register_stall_stats(g.group("stalls"), stalls_, frame_cycles);
    register_fifo_stats(g.group("input_fifo"), fifo_, frame_cycles);
}

void register_stall_stats(stat_group& g, const stall_account& s, const std::function<cycle_count()>& frame_cycles) {
    g.add("busy", stat_unit::cycles, "cycles taking items (= busy_cycles)",
          [&s, frame_cycles] { return s.at(frame_cycles()).busy; });
    g.add("blocked", stat_unit::cycles, "idle cycles with its output not taken (the next unit's input FIFO full)",
          [&s, frame_cycles] { return s.at(frame_cycles()).blocked; });
    g.add("waiting_for_memory", stat_unit::cycles, "idle cycles while memory data of a batch it holds were outstanding, or while "
          "an item waited for room in a memory's request queue or the texel cache's miss queue",
          [&s, frame_cycles] { return s.at(frame_cycles()).memory; });
    g.add("starved", stat_unit::cycles,
          "idle cycles with nothing to do (input empty); busy + blocked + waiting_for_memory + starved = frame.cycles",
          [&s, frame_cycles] { return s.at(frame_cycles()).starved; });
}

void register_fifo_stats(stat_group& g, const batch_fifo& f, const std::function<cycle_count()>& frame_cycles) {
    g.add("depth", stat_unit::fragments, "input FIFO depth (hop.<from>_<to>.depth; 0 = unbounded)",
          [&f] { return f.depth(); });
    g.add("mean_occupancy", stat_unit::fragments,
          "time-averaged fragments waiting in the FIFO (residency / frame.cycles)", [&f, frame_cycles] {
              return ratio(static_cast<double>(f.residency_cycles()), static_cast<double>(frame_cycles()));
          });
    g.add("max_occupancy", stat_unit::fragments, "most fragments in the FIFO seen by an arriving batch, its own included",
          [&f] { return f.max_occupancy(); });
    add_histogram(g.group("occupancy_histogram"), stat_unit::batches, f.histogram(), batch_fifo::histogram_buckets,
                  [](const std::string& bucket) { return "batches that found " + bucket + " fragments in the FIFO, their own included"; });
}

cycle_count send_batch(batch_initiator_socket& out, const clock_domain& clock,
                       tlm::tlm_generic_payload& payload, cycle_count at, cycle_count* offered) {
    sc_core::sc_time delay = clock.delay_until(at);
    if (offered) *offered = clock.at(delay);
    payload.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    out->b_transport(payload, delay);
    if (payload.is_response_error())
        SC_REPORT_FATAL("bumpsim/pipeline", ("batch transport failed: " + payload.get_response_string()).c_str());
    return clock.at(delay);
}

}  // namespace bumpsim
