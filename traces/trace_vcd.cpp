#include "traces/trace_vcd.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

namespace bumpsim {

namespace {

struct vcd_signal {
    std::string scope;  // dotted: units.bvf, units.bvf.stalls, memory.depth
    std::string name;
    int width;
};

// Identifier codes in lowercase letters: a, b, ..., z, ba, bb, ...
std::string vcd_id(size_t i) {
    std::string id;
    do {
        id.insert(id.begin(), static_cast<char>('a' + i % 26));
        i /= 26;
    } while (i);
    return id;
}

std::string binary(uint64_t v) {
    std::string s;
    do {
        s.insert(s.begin(), static_cast<char>('0' + (v & 1)));
        v >>= 1;
    } while (v);
    return s;
}

std::string time_unit_text(uint64_t ps) {
    if (ps >= 1000000) return std::to_string(ps / 1000000) + " us";
    if (ps >= 1000) return std::to_string(ps / 1000) + " ns";
    return std::to_string(ps) + " ps";
}

// "units.bvf" + "stalls.busy" -> scope "units.bvf.stalls", name "busy".
vcd_signal make_signal(const std::string& group, const std::string& source, const std::string& signal, int width) {
    const size_t dot = signal.rfind('.');
    std::string scope = group + "." + source;
    if (dot != std::string::npos) scope += "." + signal.substr(0, dot);
    return {scope, dot == std::string::npos ? signal : signal.substr(dot + 1), width};
}

void write_scopes(std::ostream& out, const std::vector<vcd_signal>& signals) {
    std::vector<std::string> open;  // the scope path currently open
    auto split = [](const std::string& s) {
        std::vector<std::string> parts;
        size_t from = 0;
        for (size_t dot; (dot = s.find('.', from)) != std::string::npos; from = dot + 1)
            parts.push_back(s.substr(from, dot - from));
        parts.push_back(s.substr(from));
        return parts;
    };
    for (size_t i = 0; i < signals.size(); ++i) {
        const std::vector<std::string> path = split(signals[i].scope);
        size_t common = 0;
        while (common < open.size() && common < path.size() && open[common] == path[common]) ++common;
        for (; open.size() > common; open.pop_back()) out << "$upscope $end\n";
        for (; open.size() < path.size(); open.push_back(path[open.size()]))
            out << "$scope module " << path[open.size()] << " $end\n";
        out << "$var wire " << signals[i].width << " " << vcd_id(i) << " " << signals[i].name;
        if (signals[i].width > 1) out << " [" << signals[i].width - 1 << ":0]";
        out << " $end\n";
    }
    for (; !open.empty(); open.pop_back()) out << "$upscope $end\n";
}

void write_value(std::ostream& out, const vcd_signal& s, size_t id, uint64_t v) {
    if (s.width == 1)
        out << (v ? '1' : '0') << vcd_id(id) << "\n";
    else
        out << "b" << binary(v) << " " << vcd_id(id) << "\n";
}

}  // namespace

uint64_t vcd_time_unit_ps(double clock_mhz) {
    const uint64_t period_ps = static_cast<uint64_t>(1e6 / clock_mhz + 0.5);  // as tlm/timing.h clock_domain
    uint64_t unit = 1;
    while (period_ps % (unit * 10) == 0 && unit < 1000000) unit *= 10;
    return unit;
}

void write_vcd(std::ostream& out, const trace_recorder& rec, const trace_header& h) {
    const trace_sources& sources = rec.sources();
    // Signals: unit u's signal s at u * unit_signal_count + s, then the memories'. A unit without
    // an input (the rasterizer) has no queue and no FIFO: those are left undeclared.
    std::vector<vcd_signal> declared;
    std::vector<size_t> declared_index;  // per global signal: index in `declared`, or npos
    for (const trace_sources::unit& u : sources.units)
        for (int s = 0; s < unit_signal_count; ++s) {
            const auto sig = static_cast<unit_signal>(s);
            if (!u.has_input && (sig == unit_signal::queue || sig == unit_signal::fifo)) {
                declared_index.push_back(std::string::npos);
                continue;
            }
            declared_index.push_back(declared.size());
            declared.push_back(make_signal(unit_group, u.name, unit_signal_name(sig), is_bit(sig) ? 1 : 64));
        }
    const size_t memory_base = declared_index.size();
    for (const std::string& m : sources.memories)
        for (int s = 0; s < memory_signal_count; ++s) {
            declared_index.push_back(declared.size());
            declared.push_back(make_signal(memory_group, m, memory_signal_name(static_cast<memory_signal>(s)), 64));
        }

    struct change {
        cycle_count cycle;
        uint32_t signal;  // global
        int64_t delta;
    };
    std::vector<change> changes;
    auto add = [&changes](const signal_changes& c, size_t base) {
        for (int i = 0; i < c.count; ++i)
            changes.push_back({c.list[i].cycle, static_cast<uint32_t>(base + c.list[i].signal), c.list[i].delta});
    };
    for (const batch_record& b : rec.batches()) add(changes_of(b), size_t(b.unit) * unit_signal_count);
    for (const stall_record& s : rec.stalls()) add(changes_of(s), size_t(s.unit) * unit_signal_count);
    for (const fifo_record& f : rec.fifo_changes()) add(changes_of(f), size_t(f.unit) * unit_signal_count);
    for (const memory_record& r : rec.requests())
        add(changes_of(r), memory_base + size_t(r.memory) * memory_signal_count);
    std::stable_sort(changes.begin(), changes.end(),
                     [](const change& a, const change& b) { return a.cycle < b.cycle; });

    const uint64_t unit_ps = vcd_time_unit_ps(h.clock_mhz);
    const uint64_t per_cycle = static_cast<uint64_t>(1e6 / h.clock_mhz + 0.5) / unit_ps;
    out << "$version\n\tbumpsim run (docs/traces.md)\n$end\n\n";
    out << "$comment\n\ttime: 1 cycle of the " << h.clock_mhz << " MHz clock = " << per_cycle
        << " time units; cycle = time / " << per_cycle << "\n$end\n\n";
    out << "$comment\n\tbumpsim run, scene " << header_text(h.scene, true)
        << ": units and memories (docs/traces.md)\n$end\n\n";
    for (const std::string& line : configuration_lines(h.configuration))
        out << "$comment\n\tconfiguration: " << header_text(line, true) << "\n$end\n\n";
    out << "$timescale\n\t" << time_unit_text(unit_ps) << "\n$end\n\n";
    write_scopes(out, declared);
    out << "$enddefinitions $end\n\n";

    // Counts are kept modulo 2^64, so that the -1 and +1 of one cycle may come in any order.
    std::vector<uint64_t> value(declared_index.size(), 0), written(declared_index.size(), 0);
    size_t i = 0;
    auto apply_cycle = [&](cycle_count c) {
        for (; i < changes.size() && changes[i].cycle == c; ++i)
            value[changes[i].signal] += static_cast<uint64_t>(changes[i].delta);
    };
    if (!changes.empty() && changes[0].cycle == 0) apply_cycle(0);
    out << "#0\n$dumpvars\n";
    for (size_t g = 0; g < value.size(); ++g)
        if (declared_index[g] != std::string::npos) {
            write_value(out, declared[declared_index[g]], declared_index[g], value[g]);
            written[g] = value[g];
        }
    out << "$end\n";
    while (i < changes.size()) {
        const cycle_count c = changes[i].cycle;
        apply_cycle(c);
        bool stamped = false;
        for (size_t g = 0; g < value.size(); ++g)
            if (value[g] != written[g] && declared_index[g] != std::string::npos) {
                if (!stamped) out << "\n#" << c * per_cycle << "\n";
                stamped = true;
                write_value(out, declared[declared_index[g]], declared_index[g], value[g]);
                written[g] = value[g];
            }
    }
}

}  // namespace bumpsim
