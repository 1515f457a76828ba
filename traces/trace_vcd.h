// VCD waveforms of a frame (IEEE 1364 value change dump), viewable in GTKWave or Surfer: per
// unit busy, the stall state (stalls.busy, .blocked, .waiting_for_memory, .starved: one of them
// is 1 at every cycle), fifo (fragments in the input FIFO), mem_wait, queue and in_flight
// (batches), batches and fragments (running counts); per memory outstanding and in_flight
// (requests), bytes_read and bytes_written (running counts). Definitions: trace_tap.h
// (signal_changes).
//
// Written after the frame from the recorded events (trace_recorder), not while SystemC time
// runs: how a unit's idle gap splits into blocked, waiting for memory and starved is known only
// when its next batch starts (tlm/timing.h stall_account), which in a loosely-timed model may be
// after SystemC time has passed the gap's start.
#pragma once

#include "traces/trace_writers.h"

#include <cstdint>
#include <iosfwd>

namespace bumpsim {

// The time unit of the VCD in picoseconds: the largest power of ten (at most 1 us) that divides
// the clock period, so that every cycle boundary is a whole number (1 ns at 200 MHz: cycle =
// time / 5).
uint64_t vcd_time_unit_ps(double clock_mhz);

// Scopes units.<u> and memory.<m> (dotted signal names nest further: units.<u>.stalls); 1-bit
// wires for busy and the stall states, 64-bit ones for the rest. $comment blocks at the top: the
// time scale, the scene, one "configuration: key = value" line per parameter. No $date, so that
// the same run gives the same bytes.
void write_vcd(std::ostream& out, const trace_recorder& rec, const trace_header& h);

}  // namespace bumpsim
