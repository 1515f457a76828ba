// Tracing as a tap you switch on (STYLE.md 12). A module with a tap attached reports each of
// its events as it computes it; without one it pays a null-pointer test per batch, fragment
// (its input FIFO) or memory request, nothing else (no virtual call, no record). The writers (VCD waveforms, Perfetto
// trace events, DRAMSys .stl memory traces: docs/traces.md) are taps or read a recorder.
//
// Times are absolute cycles of the pipeline clock. The model is loosely timed: a module computes
// an event's cycles when it handles the batch or request, ahead of SystemC time, never behind
// it (every cycle reported is >= the cycle of sc_time_stamp() at the call: arrivals are
// clock.at(delay) with delay >= 0, and every later time of a batch is computed from its arrival).
#pragma once

#include "tlm/timing.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim {

// The groups of the sources, in the report and in every trace: units.<name>, memory.<name>.
constexpr const char* unit_group = "units";
constexpr const char* memory_group = "memory";

// The sources of a pipeline's events, in the order of its SystemC hierarchy, each named by its
// module's SystemC name (tlm/pipeline.h); a record's `unit` or `memory` is an index here.
struct trace_sources {
    struct unit {
        std::string name;
        bool has_input = true;  // false for the source of the batches (the rasterizer): no queue
    };
    std::vector<unit> units;
    std::vector<std::string> memories;
};

// One batch through one unit (the rasterizer: one block it depth-tested).
struct batch_record {
    uint8_t unit = 0;        // trace_sources::units index
    int block = 0;           // the rasterizer's block index: the batch's name in every unit
    uint32_t fragments = 0;  // in the batch (rasterizer: visible fragments sent; 0: nothing sent)
    uint64_t items = 0;      // work items the stage was occupied for
    cycle_count arrival = 0; // at the unit's input (rasterizer: when it could take the block)
    cycle_count start = 0;   // the stage starts taking the items (rounded down)
    cycle_count end = 0;     // the stage can take the next batch (rounded down, like start, so
                             // that the [start, end) of one unit never overlap)
    cycle_count finish = 0;  // the last item has entered (rounded up)
    cycle_count ready = 0;   // the memory data it needed are in (0: none needed)
    cycle_count leave = 0;   // the batch leaves the unit (before the socket hop)
    cycle_count busy_end = 0;  // end of the stage's busy time: `end` less the cycles its items
                               // waited for room in a request or miss queue (stall_record)
};

// Where an idle stretch [from, to) of a unit's stage went, as units.<u>.stalls in report.json
// counts it (tlm/timing.h stall_account): blocked [from, blocked_to), waiting for memory
// [blocked_to, memory_to), starved [memory_to, to). A unit reports the gap before each batch
// when the batch starts, the time its items waited inside a batch (as waiting for memory, at
// the end of the batch's occupancy) and, at the frame's end, the gap after its last batch.
struct stall_record {
    uint8_t unit = 0;
    cycle_count from = 0, blocked_to = 0, memory_to = 0, to = 0;
};

// Fragments entering (delta > 0) or leaving for the stage (delta < 0) a unit's input FIFO.
struct fifo_record {
    uint8_t unit = 0;
    cycle_count cycle = 0;
    int64_t delta = 0;
};

// One generic-payload request to a memory.
struct memory_record {
    uint8_t memory = 0;        // trace_sources::memories index
    bool write = false;
    uint32_t length = 0;       // bytes
    uint64_t address = 0;      // byte offset in the memory
    cycle_count issued = 0;    // arrival at the memory
    cycle_count complete = 0;  // the data are complete (latency included)
    cycle_count started = 0;   // its transfer started (in flight from here to complete)
};

class trace_tap {
public:
    virtual ~trace_tap() = default;
    // The sources the records will name; called once, before the first record.
    virtual void begin(const trace_sources&) {}
    virtual void on_batch(const batch_record& b) = 0;
    virtual void on_memory(const memory_record& r) = 0;
    virtual void on_stall(const stall_record&) {}
    virtual void on_fifo(const fifo_record&) {}
};

// Several taps on one pipeline (e.g. a VCD player and a recorder).
class trace_fanout : public trace_tap {
public:
    void add(trace_tap* t) { taps_.push_back(t); }
    void begin(const trace_sources& s) override;
    void on_batch(const batch_record& b) override;
    void on_memory(const memory_record& r) override;
    void on_stall(const stall_record& r) override;
    void on_fifo(const fifo_record& r) override;

private:
    std::vector<trace_tap*> taps_;
};

// Keeps every record, for the writers that run after the frame (Perfetto, .stl).
class trace_recorder : public trace_tap {
public:
    void begin(const trace_sources& s) override { sources_ = s; }
    void on_batch(const batch_record& b) override { batches_.push_back(b); }
    void on_memory(const memory_record& r) override { requests_.push_back(r); }
    void on_stall(const stall_record& r) override { stalls_.push_back(r); }
    void on_fifo(const fifo_record& r) override { fifo_.push_back(r); }
    const trace_sources& sources() const { return sources_; }
    const std::vector<batch_record>& batches() const { return batches_; }
    const std::vector<memory_record>& requests() const { return requests_; }
    const std::vector<stall_record>& stalls() const { return stalls_; }
    const std::vector<fifo_record>& fifo_changes() const { return fifo_; }

private:
    trace_sources sources_;
    std::vector<batch_record> batches_;
    std::vector<memory_record> requests_;
    std::vector<stall_record> stalls_;
    std::vector<fifo_record> fifo_;
};

// What the waveforms show, as changes of per-source signals: the one definition of busy,
// queue, ... that the VCD and the Perfetto counters share.
//   level signals (a count of intervals open at a cycle): busy [start, end), mem_wait
//   [finish, ready), queue [arrival, start), in_flight [start, leave); fifo: fragments in the
//   unit's input FIFO (fifo_record); stalls.busy [start, busy_end), stalls.blocked,
//   stalls.waiting_for_memory, stalls.starved (stall_record): at every cycle of the frame
//   exactly one of the four is 1, and their totals are report.json's units.<u>.stalls;
//   memory outstanding [issued, complete), in_flight [started, complete);
//   running counters (incremented at one cycle): batches and fragments when a batch leaves
//   (batches: only batches with fragments, as units.<u>.batches counts), bytes when a request
//   is issued.
enum class unit_signal : uint8_t {
    busy, mem_wait, queue, in_flight, batches, fragments, fifo,
    stall_busy, stall_blocked, stall_memory, stall_starved
};
enum class memory_signal : uint8_t { outstanding, bytes_read, bytes_written, in_flight };
constexpr int unit_signal_count = 11;
constexpr int memory_signal_count = 4;
const char* unit_signal_name(unit_signal s);  // "busy", ..., "stalls.busy", ...
const char* memory_signal_name(memory_signal s);
inline bool is_level(unit_signal s) { return s != unit_signal::batches && s != unit_signal::fragments; }
inline bool is_level(memory_signal s) { return s == memory_signal::outstanding || s == memory_signal::in_flight; }
// Signals that are 0 or 1 (one bit in the VCD).
inline bool is_bit(unit_signal s) { return s == unit_signal::busy || s >= unit_signal::stall_busy; }

struct signal_change {
    cycle_count cycle;
    uint8_t signal;  // a unit_signal or memory_signal
    int64_t delta;
};

// The changes of one record, at most 12 (no change for an empty interval).
struct signal_changes {
    std::array<signal_change, 12> list;
    int count = 0;
    void add(cycle_count c, uint8_t s, int64_t d) { list[count++] = {c, s, d}; }
};
signal_changes changes_of(const batch_record& b);
signal_changes changes_of(const memory_record& r);
signal_changes changes_of(const stall_record& r);
signal_changes changes_of(const fifo_record& r);

}  // namespace bumpsim
