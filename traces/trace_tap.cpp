#include "traces/trace_tap.h"

namespace bumpsim {

const char* unit_signal_name(unit_signal s) {
    static const char* const names[unit_signal_count] = {
        "busy", "mem_wait", "queue", "in_flight", "batches", "fragments", "fifo",
        "stalls.busy", "stalls.blocked", "stalls.waiting_for_memory", "stalls.starved"};
    return names[static_cast<int>(s)];
}

const char* memory_signal_name(memory_signal s) {
    static const char* const names[memory_signal_count] = {"outstanding", "bytes_read", "bytes_written",
                                                             "in_flight"};
    return names[static_cast<int>(s)];
}

void trace_fanout::begin(const trace_sources& s) {
    for (trace_tap* t : taps_) t->begin(s);
}

void trace_fanout::on_batch(const batch_record& b) {
    for (trace_tap* t : taps_) t->on_batch(b);
}

void trace_fanout::on_memory(const memory_record& r) {
    for (trace_tap* t : taps_) t->on_memory(r);
}

void trace_fanout::on_stall(const stall_record& r) {
    for (trace_tap* t : taps_) t->on_stall(r);
}

void trace_fanout::on_fifo(const fifo_record& r) {
    for (trace_tap* t : taps_) t->on_fifo(r);
}

namespace {

template <class S>
void add_interval(signal_changes& c, S s, cycle_count from, cycle_count to) {
    if (to <= from) return;
    c.add(from, static_cast<uint8_t>(s), +1);
    c.add(to, static_cast<uint8_t>(s), -1);
}

}  // namespace

signal_changes changes_of(const batch_record& b) {
    signal_changes c;
    add_interval(c, unit_signal::queue, b.arrival, b.start);
    add_interval(c, unit_signal::busy, b.start, b.end);
    add_interval(c, unit_signal::mem_wait, b.finish, b.ready);
    add_interval(c, unit_signal::in_flight, b.start, b.leave);
    add_interval(c, unit_signal::stall_busy, b.start, b.busy_end);
    if (b.fragments) {
        c.add(b.leave, static_cast<uint8_t>(unit_signal::batches), 1);
        c.add(b.leave, static_cast<uint8_t>(unit_signal::fragments), b.fragments);
    }
    return c;
}

signal_changes changes_of(const memory_record& r) {
    signal_changes c;
    add_interval(c, memory_signal::outstanding, r.issued, r.complete);
    add_interval(c, memory_signal::in_flight, r.started, r.complete);
    c.add(r.issued, static_cast<uint8_t>(r.write ? memory_signal::bytes_written : memory_signal::bytes_read),
          r.length);
    return c;
}

signal_changes changes_of(const stall_record& r) {
    signal_changes c;
    add_interval(c, unit_signal::stall_blocked, r.from, r.blocked_to);
    add_interval(c, unit_signal::stall_memory, r.blocked_to, r.memory_to);
    add_interval(c, unit_signal::stall_starved, r.memory_to, r.to);
    return c;
}

signal_changes changes_of(const fifo_record& r) {
    signal_changes c;
    if (r.delta) c.add(r.cycle, static_cast<uint8_t>(unit_signal::fifo), r.delta);
    return c;
}

}  // namespace bumpsim
