// VCD waveforms of a frame through SystemC's own tracing (sc_trace), viewable in GTKWave or
// Surfer: per unit busy (the stage is taking items), mem_wait, queue and in_flight (batches),
// batches and fragments (running counts); per memory outstanding (requests) and bytes_read,
// bytes_written (running counts). Definitions: trace_tap.h (signal_changes).
//
// The model is loosely timed: units compute their times and never wait, so a variable traced
// inside a unit would only be seen at quantum boundaries. Instead this tap (a trace player)
// owns the traced variables: each event's changes are queued with their cycle, and an
// SC_THREAD wakes at each queued cycle (an sc_event notified with a delay, which keeps the
// earliest pending notification) and applies every change up to now; SystemC then writes the
// values of each time step. A change is never due before the current time (trace_tap.h); one
// that were would be applied at once and counted in late_changes().
//
// Build it and attach it (begin() declares the signals) before sc_start(): sc_trace needs
// elaboration time; close() after the simulation.
#pragma once

#include "traces/trace_tap.h"

#include <systemc>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

class vcd_tap : public sc_core::sc_module, public trace_tap {
public:
    SC_HAS_PROCESS(vcd_tap);
    // Writes `file_base`.vcd (SystemC appends the extension). Time unit: the largest power of
    // ten that divides the clock period, so that every cycle boundary is a whole number (1 ns at
    // 200 MHz: cycle = time / 5). `comments`: one line each, as $comment blocks at the top.
    vcd_tap(sc_core::sc_module_name name, const clock_domain& clock, const std::string& file_base,
            const std::vector<std::string>& comments);
    ~vcd_tap() override;

    void begin(const trace_sources& sources) override;
    void on_batch(const batch_record& b) override;
    void on_memory(const memory_record& r) override;

    // Finish the file (after the simulation); the destructor does it if not done.
    void close();
    // Changes recorded for a cycle already past, applied at the current time instead. 0 as
    // long as no module reports an event behind SystemC time (tested).
    uint64_t late_changes() const { return late_; }
    // The VCD time unit in picoseconds.
    uint64_t time_unit_ps() const { return unit_ps_; }

private:
    // Signal numbering: unit u's signal s, then memory m's signal s.
    uint32_t unit_base(int u) const { return static_cast<uint32_t>(u * unit_signal_count); }
    uint32_t memory_base(int m) const {
        return static_cast<uint32_t>(units_ * unit_signal_count + m * memory_signal_count);
    }
    using deltas = std::vector<int64_t>;
    void play();
    void queue_changes(const signal_changes& c, uint32_t first_signal);

    const clock_domain& clock_;
    uint64_t unit_ps_ = 1;
    sc_core::sc_trace_file* file_ = nullptr;
    int units_ = 0, signal_total_ = 0;
    // Traced storage, allocated once (sc_trace keeps references). Counts are applied modulo
    // 2^64, so that the -1 and +1 of one cycle may come in any order.
    std::unique_ptr<sc_dt::uint64[]> values_;
    std::unique_ptr<bool[]> busy_;  // per unit: values_ of its busy signal != 0
    // Pending changes summed per cycle: one node per cycle with changes (units run ahead by
    // up to a quantum, so thousands are pending, and a node serves every change of its cycle).
    std::map<cycle_count, deltas> queue_;
    sc_core::sc_event wake_;
    cycle_count wake_cycle_ = ~cycle_count{0};  // the cycle wake_ is notified for (none: max)
    uint64_t late_ = 0;
};

}  // namespace bumpsim
