#include "traces/trace_vcd.h"

#include <sysc/tracing/sc_tracing_ids.h>

#include <sstream>

namespace bumpsim {

namespace {

uint64_t power_of_ten_dividing(uint64_t ps) {
    uint64_t unit = 1;
    while (ps % (unit * 10) == 0 && unit < 1000000) unit *= 10;  // at most 1 us
    return unit;
}

}  // namespace

vcd_tap::vcd_tap(sc_core::sc_module_name name, const clock_domain& clock, const std::string& file_base,
                 const std::vector<std::string>& comments)
    : sc_module(name),
      clock_(clock) {
    // The time unit's advisory message would land in the program's output.
    sc_core::sc_report_handler::set_actions(sc_core::SC_ID_TRACING_TIMESCALE_UNIT_, sc_core::SC_INFO,
                                            sc_core::SC_DO_NOTHING);
    file_ = sc_core::sc_create_vcd_trace_file(file_base.c_str());
    const uint64_t period_ps = clock.period().value() / sc_core::sc_time(1, sc_core::SC_PS).value();
    unit_ps_ = power_of_ten_dividing(period_ps);
    file_->set_time_unit(static_cast<double>(unit_ps_), sc_core::SC_PS);
    std::ostringstream time;
    time << "time: 1 cycle of the " << clock.mhz() << " MHz clock = " << period_ps / unit_ps_
         << " time units; cycle = time / " << period_ps / unit_ps_;
    file_->write_comment(time.str());
    for (const std::string& c : comments) file_->write_comment(c);
    SC_THREAD(play);
}

void vcd_tap::begin(const trace_sources& sources) {
    units_ = static_cast<int>(sources.units.size());
    const int memories = static_cast<int>(sources.memories.size());
    signal_total_ = units_ * unit_signal_count + memories * memory_signal_count;
    values_.reset(new sc_dt::uint64[signal_total_]());
    busy_.reset(new bool[units_]());
    for (int u = 0; u < units_; ++u) {
        const std::string prefix = std::string(unit_group) + "." + sources.units[u].name + ".";
        for (int s = 0; s < unit_signal_count; ++s) {
            const auto sig = static_cast<unit_signal>(s);
            if (!sources.units[u].has_input && sig == unit_signal::queue) continue;  // nothing queues in front
            if (sig == unit_signal::busy)
                sc_core::sc_trace(file_, busy_[u], prefix + unit_signal_name(sig));
            else
                sc_core::sc_trace(file_, values_[unit_base(u) + s], prefix + unit_signal_name(sig), 64);
        }
    }
    for (int m = 0; m < memories; ++m) {
        const std::string prefix = std::string(memory_group) + "." + sources.memories[m] + ".";
        for (int s = 0; s < memory_signal_count; ++s)
            sc_core::sc_trace(file_, values_[memory_base(m) + s],
                              prefix + memory_signal_name(static_cast<memory_signal>(s)), 64);
    }
}

vcd_tap::~vcd_tap() { close(); }

void vcd_tap::close() {
    if (!file_) return;
    sc_core::sc_close_vcd_trace_file(file_);
    file_ = nullptr;
}

void vcd_tap::on_batch(const batch_record& b) { queue_changes(changes_of(b), unit_base(b.unit)); }

void vcd_tap::on_memory(const memory_record& r) { queue_changes(changes_of(r), memory_base(r.memory)); }

void vcd_tap::queue_changes(const signal_changes& c, uint32_t first_signal) {
    const cycle_count now = clock_.at(sc_core::SC_ZERO_TIME);
    for (int i = 0; i < c.count; ++i) {
        cycle_count cycle = c.list[i].cycle;
        if (cycle < now) {
            ++late_;
            cycle = now;
        }
        auto [node, added] = queue_.try_emplace(cycle);
        if (added) node->second.assign(signal_total_, 0);
        node->second[first_signal + c.list[i].signal] += c.list[i].delta;
        if (cycle < wake_cycle_) {
            wake_cycle_ = cycle;
            wake_.notify(clock_.delay_until(cycle));  // keeps the earliest pending notification
        }
    }
}

void vcd_tap::play() {
    for (;;) {
        const cycle_count now = clock_.at(sc_core::SC_ZERO_TIME);
        bool applied = false;
        while (!queue_.empty() && queue_.begin()->first <= now) {
            const deltas& d = queue_.begin()->second;
            for (int s = 0; s < signal_total_; ++s) values_[s] += static_cast<sc_dt::uint64>(d[s]);
            queue_.erase(queue_.begin());
            applied = true;
        }
        for (int u = 0; u < units_; ++u)
            busy_[u] = values_[unit_base(u) + static_cast<int>(unit_signal::busy)] != 0;
        // SystemC writes a time step's values when time advances past it, so after the last
        // change one more (empty) wake, a cycle later, lets it write them.
        wake_cycle_ = !queue_.empty() ? queue_.begin()->first : applied ? now + 1 : ~cycle_count{0};
        if (wake_cycle_ != ~cycle_count{0}) wake_.notify(clock_.delay_until(wake_cycle_));
        wait(wake_);
    }
}

}  // namespace bumpsim
