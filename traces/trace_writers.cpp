#include "traces/trace_writers.h"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace bumpsim {

namespace {

using json = nlohmann::json;

void flatten(const json& j, const std::string& prefix, std::vector<std::string>& out) {
    if (!j.is_object()) {
        out.push_back(prefix + " = " + j.dump());
        return;
    }
    for (const auto& item : j.items()) flatten(item.value(), prefix.empty() ? item.key() : prefix + "." + item.key(), out);
}

std::string clock_text(double mhz) { return json(mhz).dump(); }

// Per window [k W, min((k + 1) W, end)) of W = perfetto_window_cycles: each level signal's
// mean and each count signal's sum, both divided by the window's length.
std::vector<std::vector<double>> per_window(std::vector<signal_change> changes, const std::vector<bool>& level,
                                            cycle_count end) {
    std::stable_sort(changes.begin(), changes.end(),
                     [](const signal_change& a, const signal_change& b) { return a.cycle < b.cycle; });
    const size_t n = level.size();
    std::vector<int64_t> current(n, 0), acc(n, 0);  // acc: integral (level) or sum (count)
    cycle_count t = 0;
    auto advance = [&](cycle_count to) {
        for (size_t s = 0; s < n; ++s)
            if (level[s]) acc[s] += current[s] * static_cast<int64_t>(to - t);
        t = to;
    };
    std::vector<std::vector<double>> out;
    size_t i = 0;
    for (cycle_count w0 = 0; w0 < end; w0 += perfetto_window_cycles) {
        const cycle_count w1 = std::min(w0 + perfetto_window_cycles, end);
        for (; i < changes.size() && changes[i].cycle < w1; ++i) {
            advance(changes[i].cycle);
            (level[changes[i].signal] ? current : acc)[changes[i].signal] += changes[i].delta;
        }
        advance(w1);
        std::vector<double> v(n);
        for (size_t s = 0; s < n; ++s) {
            v[s] = static_cast<double>(acc[s]) / static_cast<double>(w1 - w0);
            acc[s] = 0;
        }
        out.push_back(std::move(v));
    }
    return out;
}

class event_writer {
public:
    explicit event_writer(std::ostream& out) : out_(out) {}
    // The stream, ready for the next event.
    std::ostream& next() {
        out_ << (first_ ? "" : ",\n");
        first_ = false;
        return out_;
    }
    void operator()(const json& e) { next() << e.dump(); }

private:
    std::ostream& out_;
    bool first_ = true;
};

json counter(const std::string& name, cycle_count ts, json args) {
    return {{"name", name}, {"ph", "C"}, {"ts", ts}, {"pid", 1}, {"args", std::move(args)}};
}

}  // namespace

std::string header_text(const std::string& text, bool vcd) {
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (u < 0x20 || u == 0x7f || (vcd && c == '$')) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", u);
            out += buf;
        } else out += c;
    }
    return out;
}

std::vector<std::string> configuration_lines(const nlohmann::json& configuration) {
    std::vector<std::string> out;
    flatten(configuration, "", out);
    return out;
}

void write_perfetto_json(std::ostream& out, const trace_recorder& rec, const trace_header& h) {
    const std::string scale = "1 us in this trace = 1 cycle of the " + clock_text(h.clock_mhz) + " MHz clock";
    json other = {{"generator", "bumpsim run (docs/traces.md)"},
                  {"scene", h.scene},
                  {"clock_mhz", h.clock_mhz},
                  {"time_scale", scale},
                  {"counter_window_cycles", perfetto_window_cycles},
                  {"configuration", h.configuration}};
    out << "{\"otherData\":" << other.dump() << ",\n\"traceEvents\":[\n";
    event_writer emit(out);
    emit({{"name", "process_name"}, {"ph", "M"}, {"pid", 1},
          {"args", {{"name", "bumpsim " + h.scene + " (" + scale + ")"}, {"configuration", h.configuration}}}});

    const trace_sources& sources = rec.sources();
    const int units = static_cast<int>(sources.units.size()), memories = static_cast<int>(sources.memories.size());
    cycle_count end = 0;
    std::vector<std::vector<signal_change>> unit_changes(units), memory_changes(memories);
    for (const batch_record& b : rec.batches()) {
        const signal_changes c = changes_of(b);
        for (int i = 0; i < c.count; ++i) {
            unit_changes[b.unit].push_back(c.list[i]);
            end = std::max(end, c.list[i].cycle + 1);
        }
    }
    auto add_unit = [&](uint8_t u, const signal_changes& c) {
        for (int i = 0; i < c.count; ++i) {
            unit_changes[u].push_back(c.list[i]);
            end = std::max(end, c.list[i].cycle + 1);
        }
    };
    for (const stall_record& s : rec.stalls()) add_unit(s.unit, changes_of(s));
    for (const fifo_record& f : rec.fifo_changes()) add_unit(f.unit, changes_of(f));
    for (const memory_record& r : rec.requests()) {
        const signal_changes c = changes_of(r);
        for (int i = 0; i < c.count; ++i) {
            memory_changes[r.memory].push_back(c.list[i]);
            end = std::max(end, c.list[i].cycle + 1);
        }
    }

    // One thread per unit, a slice per batch.
    for (int u = 0; u < units; ++u) {
        const int tid = u + 1;
        emit({{"name", "thread_name"}, {"ph", "M"}, {"pid", 1}, {"tid", tid},
              {"args", {{"name", sources.units[u].name}}}});
        emit({{"name", "thread_sort_index"}, {"ph", "M"}, {"pid", 1}, {"tid", tid}, {"args", {{"sort_index", tid}}}});
    }
    // Written directly: a frame has one per batch and unit, and only integers in them.
    for (const batch_record& b : rec.batches())
        emit.next() << "{\"name\":\"block " << b.block << "\",\"cat\":\"batch\",\"ph\":\"X\",\"ts\":" << b.start
                    << ",\"dur\":" << b.end - b.start << ",\"pid\":1,\"tid\":" << b.unit + 1
                    << ",\"args\":{\"fragments\":" << b.fragments << ",\"items\":" << b.items
                    << ",\"arrival\":" << b.arrival << ",\"finish\":" << b.finish << ",\"ready\":" << b.ready
                    << ",\"leave\":" << b.leave << "}}";

    // Counters per window, then zeros at the end (every interval has closed by then).
    std::vector<bool> unit_level(unit_signal_count), memory_level(memory_signal_count);
    for (int s = 0; s < unit_signal_count; ++s) unit_level[s] = is_level(static_cast<unit_signal>(s));
    for (int s = 0; s < memory_signal_count; ++s) memory_level[s] = is_level(static_cast<memory_signal>(s));
    auto at = [](const std::vector<double>& v, unit_signal s) { return v[static_cast<size_t>(s)]; };
    for (int u = 0; u < units; ++u) {
        const std::string name = std::string(unit_group) + "." + sources.units[u].name;
        const bool has_queue = sources.units[u].has_input;
        const auto windows = per_window(std::move(unit_changes[u]), unit_level, end);
        auto args = [&](const std::vector<double>& v) {
            json a = {{"utilization", at(v, unit_signal::busy)}, {"mem_wait", at(v, unit_signal::mem_wait)},
                      {"in_flight", at(v, unit_signal::in_flight)},
                      {"fragments_per_cycle", at(v, unit_signal::fragments)}};
            if (has_queue) {
                a["queue"] = at(v, unit_signal::queue);
                a["fifo"] = at(v, unit_signal::fifo);
            }
            return a;
        };
        // The stall breakdown: the fraction of each window in each state (they add up to 1).
        auto stalls = [&](const std::vector<double>& v) {
            return json{{"busy", at(v, unit_signal::stall_busy)}, {"blocked", at(v, unit_signal::stall_blocked)},
                        {"waiting_for_memory", at(v, unit_signal::stall_memory)},
                        {"starved", at(v, unit_signal::stall_starved)}};
        };
        const std::vector<double> zeros(unit_signal_count, 0.0);
        for (size_t k = 0; k < windows.size(); ++k) emit(counter(name, k * perfetto_window_cycles, args(windows[k])));
        emit(counter(name, end, args(zeros)));
        for (size_t k = 0; k < windows.size(); ++k)
            emit(counter(name + ".stalls", k * perfetto_window_cycles, stalls(windows[k])));
        emit(counter(name + ".stalls", end, stalls(zeros)));
    }
    for (int m = 0; m < memories; ++m) {
        const std::string name = std::string(memory_group) + "." + sources.memories[m];
        const auto windows = per_window(std::move(memory_changes[m]), memory_level, end);
        auto args = [](const std::vector<double>& v) {
            return json{{"outstanding", v[static_cast<size_t>(memory_signal::outstanding)]},
                        {"in_flight", v[static_cast<size_t>(memory_signal::in_flight)]},
                        {"read_bytes_per_cycle", v[static_cast<size_t>(memory_signal::bytes_read)]},
                        {"write_bytes_per_cycle", v[static_cast<size_t>(memory_signal::bytes_written)]}};
        };
        for (size_t k = 0; k < windows.size(); ++k) emit(counter(name, k * perfetto_window_cycles, args(windows[k])));
        emit(counter(name, end, args(std::vector<double>(memory_signal_count, 0.0))));
    }
    out << "\n]}\n";
}

void write_stl(std::ostream& out, const trace_recorder& rec, int m, const trace_header& h) {
    std::vector<const memory_record*> rs;
    uint64_t reads = 0, writes = 0, bytes_read = 0, bytes_written = 0;
    for (const memory_record& r : rec.requests()) {
        if (r.memory != m) continue;
        rs.push_back(&r);
        (r.write ? writes : reads) += 1;
        (r.write ? bytes_written : bytes_read) += r.length;
    }
    // DRAMSys plays an absolute trace in time order; a unit may issue a posted write after a
    // later read (e.g. the rasterizer's depth write-back with several lanes).
    std::stable_sort(rs.begin(), rs.end(),
                     [](const memory_record* a, const memory_record* b) { return a->issued < b->issued; });
    out << "# bumpsim memory trace of " << memory_group << "." << rec.sources().memories[m] << ", scene " << header_text(h.scene) << " (docs/traces.md)\n"
        << "# DRAMSys .stl: cycle: (length) read|write 0xaddress\n"
        << "# cycles of the " << clock_text(h.clock_mhz) << " MHz pipeline clock (the trace player's clkMhz),"
        << " in issue order; length in bytes; address = byte offset in this memory\n"
        << "# requests: " << reads << " reads, " << writes << " writes; bytes_read " << bytes_read
        << ", bytes_written " << bytes_written << "\n"
        << "# configuration:\n";
    for (const std::string& line : configuration_lines(h.configuration)) out << "#   " << line << "\n";
    for (const memory_record* r : rs)
        out << r->issued << ": (" << r->length << ") " << (r->write ? "write" : "read") << " 0x" << std::hex
            << r->address << std::dec << "\n";
}

}  // namespace bumpsim
