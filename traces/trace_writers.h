// The trace files written from a frame's records (traces/trace_tap.h trace_recorder), after the
// frame: Chrome/Perfetto trace-event JSON and DRAMSys .stl memory traces (docs/traces.md).
// Both carry the effective configuration. Deterministic: the same run gives the same bytes.
#pragma once

#include "traces/trace_tap.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace bumpsim {

struct trace_header {
    std::string scene;
    double clock_mhz = 200.0;
    nlohmann::json configuration;  // effective values, nested by the keys' dots
};

// `text` on one line for a trace file's header or comment: control characters (a newline in a
// scene path, say) as \n, \t or \xNN, so that no header line can become a data line. With
// `vcd`, '$' too (a "$end" would close a VCD comment).
std::string header_text(const std::string& text, bool vcd = false);

// "key = value" for every configuration value (keys with dots, values as JSON).
std::vector<std::string> configuration_lines(const nlohmann::json& configuration);

// Counters of the Perfetto trace are averaged over windows of this many cycles.
constexpr cycle_count perfetto_window_cycles = 256;

// Trace-event JSON (ui.perfetto.dev, chrome://tracing). Time: 1 us in the trace = 1 clock
// cycle (stated in the metadata). One thread per unit with a complete ("X") slice per batch:
// the stage's occupancy [start, end), which never overlaps within a unit, so slices never
// partly overlap; counters ("C") per window: per unit utilization, mem_wait, queue,
// in_flight (mean over the window), fifo (mean fragments in the input FIFO) and
// fragments_per_cycle, and units.<u>.stalls: the fraction of the window busy, blocked, waiting
// for memory and starved; per memory read and write bytes per cycle (by issue cycle),
// outstanding and in_flight requests (mean).
void write_perfetto_json(std::ostream& out, const trace_recorder& rec, const trace_header& h);

// The requests of memory `m` (an index of rec.sources().memories) in DRAMSys's .stl
// trace-player format, in issue order:
//   CYCLE: (LENGTH) read|write 0xADDRESS
// CYCLE in pipeline clock cycles, LENGTH in bytes, ADDRESS the byte offset in that memory;
// '#' comment lines first (memory, clock, totals, configuration).
void write_stl(std::ostream& out, const trace_recorder& rec, int m, const trace_header& h);

}  // namespace bumpsim
