// A memory target: real bytes behind a TLM-2.0 target socket, with a latency and a bandwidth
// (tlm/timing.h memory_channel). Reads and writes of the generic payload copy real data; the
// delay each returns is the time until its data are complete. Byte counters per direction.
//
// Timed direct access: an initiator that asks for a direct memory interface
// (get_direct_mem_ptr) with a timed_access extension on the request is granted one, and the
// extension names the memory; the initiator then calls memory::serve() per request, in integer
// cycles, instead of b_transport. serve() is what b_transport does after checking the payload
// (the same channel recurrence, counters and trace), so both paths give the same times and
// statistics; the direct one costs no transaction and no SystemC time conversion. A request
// without the extension is refused, as before (a standard initiator's DMI would bypass the
// timing). memory_port below uses the direct access where it is granted.
#pragma once

#include "tlm/parameter_set.h"
#include "tlm/pipeline_component.h"

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim {

struct memory_config {
    cycle_count latency = 10;
    uint32_t bytes_per_cycle = 8;
    uint32_t max_outstanding = 0;  // requests in flight at most (0 = unbounded)
    uint32_t queue_depth = 0;      // requests waiting to start at most; the requester waits (0 = unbounded)
};

// On a memory request: the memory sets `accepted`, the cycle its request queue took the
// request (later than issued when the queue was full: the requester was stalled until then).
// The b_transport delay keeps its meaning, the time until the data are complete.
struct memory_acceptance : tlm::tlm_extension<memory_acceptance> {
    cycle_count accepted = 0;
    tlm::tlm_extension_base* clone() const override { return new memory_acceptance(*this); }
    void copy_from(const tlm::tlm_extension_base& e) override {
        accepted = static_cast<const memory_acceptance&>(e).accepted;
    }
};

class memory;

// The extension of a timed direct access request (get_direct_mem_ptr): the granting memory sets `target`.
struct timed_access : tlm::tlm_extension<timed_access> {
    memory* target = nullptr;
    tlm::tlm_extension_base* clone() const override { return new timed_access(*this); }
    void copy_from(const tlm::tlm_extension_base& e) override { target = static_cast<const timed_access&>(e).target; }
};

class memory : public sc_core::sc_module, public pipeline_component {
public:
    tlm_utils::simple_target_socket<memory> in;

    memory(sc_core::sc_module_name name, const clock_domain& clock, const memory_config& config,
           byte_count size, uint8_t fill = 0);
    // A memory holding `contents` from the start (its size): no fill that the contents would
    // replace at once.
    memory(sc_core::sc_module_name name, const clock_domain& clock, const memory_config& config,
           std::vector<uint8_t> contents);

    // Its configuration keys <name>.latency, .bytes_per_cycle, .max_outstanding and, with
    // `request_queue` (the memories the bump vector fetch reads: a full queue stalls it,
    // tlm/timing.h memory_channel), .queue_depth (tlm/parameter_set.h; `name` is the full key
    // prefix, memory.<SystemC name>); `what` names the memory in the descriptions.
    static void declare_parameters(parameter_set& p, const std::string& name, const std::string& what,
                                   const memory_config& defaults, bool request_queue);
    static memory_config read_parameters(const parameter_set& p, const std::string& name, bool request_queue);

    // One request of `length` bytes at `address`, issued at cycle `issued`: copies the bytes
    // (a read with `data` null copies none: the requester wants only the timing), counts and
    // traces it; returns the cycle its data are complete and sets `accepted`, the cycle the
    // request queue took it. The range must lie inside the memory (b_transport checks it;
    // memory_port checks it before calling).
    cycle_count serve(bool write, uint64_t address, uint8_t* data, uint32_t length, cycle_count issued,
                      cycle_count& accepted);
    bool in_range(uint64_t address, uint32_t length) const {
        return address <= data_.size() && length <= data_.size() - address;
    }

    // Backdoor (contents at elaboration, image read-back): not timed, not counted.
    std::vector<uint8_t>& contents() { return data_; }
    const std::vector<uint8_t>& contents() const { return data_; }

    component_kind role() const override { return component_kind::memory; }
    // bytes and transactions per direction, busy_cycles, utilization, requests in flight
    void register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const override;
    uint64_t bytes_read() const { return bytes_read_; }
    uint64_t bytes_written() const { return bytes_written_; }
    uint64_t reads() const { return reads_; }
    uint64_t writes() const { return writes_; }
    // Report every request to `tap` (nullptr: none) as memory `source`; before sc_start() (docs/traces.md).
    void trace_to(trace_tap* tap, uint8_t source) override {
        tap_ = tap;
        tap_id_ = source;
    }

private:
    void b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay);
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& p, tlm::tlm_dmi& dmi);

    const clock_domain& clock_;
    memory_channel channel_;
    std::vector<uint8_t> data_;
    uint64_t bytes_read_ = 0, bytes_written_ = 0, reads_ = 0, writes_ = 0;
    trace_tap* tap_ = nullptr;
    uint8_t tap_id_ = 0;
};

// An initiator's memory accesses: through the memory's timed direct access where the target
// grants it (asked once, at the first access), else by one reusable generic payload per access
// (no allocation per access).
class memory_port {
public:
    memory_port();
    ~memory_port();
    memory_port(const memory_port&) = delete;
    memory_port& operator=(const memory_port&) = delete;

    // Read or write `length` bytes at `address`, issued at cycle `at` (or now, if that is
    // later); returns the cycle the access is complete. A read into `data` null reads no bytes
    // (timing only; direct access only: a b_transport read needs a buffer). A response other
    // than OK, or an address out of range, is a model bug (SC_REPORT_FATAL).
    cycle_count read(tlm::tlm_initiator_socket<>& target, const clock_domain& clock, uint64_t address,
                     uint8_t* data, uint32_t length, cycle_count at) {
        return access(target, clock, false, address, data, length, at);
    }
    // The cycle the memory's request queue took the last access (>= its issue cycle).
    cycle_count accepted() const { return acceptance_.accepted; }
    cycle_count write(tlm::tlm_initiator_socket<>& target, const clock_domain& clock, uint64_t address,
                      const uint8_t* data, uint32_t length, cycle_count at) {
        return access(target, clock, true, address, const_cast<uint8_t*>(data), length, at);
    }

private:
    // The direct access inline (one pointer compare for the probe, one range check); the
    // transport, the first probe and an access out of range out of line.
    cycle_count access(tlm::tlm_initiator_socket<>& target, const clock_domain& clock, bool write,
                       uint64_t address, uint8_t* data, uint32_t length, cycle_count at) {
        memory* m = probed_ == &target ? direct_ : probe(target);
        if (m && m->in_range(address, length))
            return m->serve(write, address, data, length, clock.not_before_now(at), acceptance_.accepted);
        return transport(target, clock, write, address, data, length, at);
    }
    // Asks `target` once for timed direct access: the memory behind it, or null.
    memory* probe(tlm::tlm_initiator_socket<>& target);
    // The access by b_transport of the reusable payload (a direct access out of range is fatal).
    cycle_count transport(tlm::tlm_initiator_socket<>& target, const clock_domain& clock, bool write,
                          uint64_t address, uint8_t* data, uint32_t length, cycle_count at);
    tlm::tlm_generic_payload payload_;
    memory_acceptance acceptance_;
    const void* probed_ = nullptr;  // the socket `direct_` was asked of
    memory* direct_ = nullptr;
};

}  // namespace bumpsim
