#include "tlm/memory.h"

#include <cstring>
#include <string>
#include <utility>

namespace bumpsim {

memory::memory(sc_core::sc_module_name name, const clock_domain& clock, const memory_config& config,
               byte_count size, uint8_t fill)
    : memory(name, clock, config, std::vector<uint8_t>(size, fill)) {}

memory::memory(sc_core::sc_module_name name, const clock_domain& clock, const memory_config& config,
               std::vector<uint8_t> contents)
    : sc_module(name),
      in("in"),
      clock_(clock),
      channel_(config.latency, config.bytes_per_cycle, config.max_outstanding, config.queue_depth),
      data_(std::move(contents)) {
    in.register_b_transport(this, &memory::b_transport);
    in.register_get_direct_mem_ptr(this, &memory::get_direct_mem_ptr);
}

void memory::b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
    const uint64_t address = p.get_address();
    const uint32_t length = p.get_data_length();
    if (p.get_byte_enable_ptr() || p.get_streaming_width() != length) {
        p.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        return;
    }
    if (!in_range(address, length)) {
        p.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    if (length && !p.get_data_ptr()) {
        p.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
        return;
    }
    if (!p.is_read() && !p.is_write()) {
        p.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    cycle_count accepted = 0;
    const cycle_count complete = serve(p.is_write(), address, p.get_data_ptr(), length, clock_.at(delay), accepted);
    if (memory_acceptance* a = p.get_extension<memory_acceptance>()) a->accepted = accepted;
    delay = clock_.delay_until(complete);
    p.set_response_status(tlm::TLM_OK_RESPONSE);
}

cycle_count memory::serve(bool write, uint64_t address, uint8_t* data, uint32_t length, cycle_count issued,
                          cycle_count& accepted) {
    if (write) {
        std::memcpy(&data_[address], data, length);
        bytes_written_ += length;
        ++writes_;
    } else {
        if (data) std::memcpy(data, &data_[address], length);
        bytes_read_ += length;
        ++reads_;
    }
    cycle_count started = issued;
    accepted = issued;
    const cycle_count complete = channel_.access(issued, length, &accepted, &started);
    if (tap_)  // trace tap (docs/traces.md)
        tap_->on_memory({tap_id_, write, length, address, issued, complete, started});
    return complete;
}

bool memory::get_direct_mem_ptr(tlm::tlm_generic_payload& p, tlm::tlm_dmi& dmi) {
    timed_access* t = p.get_extension<timed_access>();
    if (!t) return false;  // an untimed DMI would bypass the latency, bandwidth and limits
    t->target = this;
    dmi.set_dmi_ptr(data_.data());
    dmi.set_start_address(0);
    dmi.set_end_address(data_.empty() ? 0 : data_.size() - 1);
    dmi.allow_read_write();
    return true;
}

void memory::register_stats(stat_group& g, const std::function<cycle_count()>& frame_cycles) const {
    g.add("bytes_read", stat_unit::bytes, "bytes read from this memory", &bytes_read_);
    g.add("bytes_written", stat_unit::bytes, "bytes written to this memory", &bytes_written_);
    g.add("reads", stat_unit::transactions, "read transactions", &reads_);
    g.add("writes", stat_unit::transactions, "write transactions", &writes_);
    add_busy_stats(g, [this] { return channel_.busy_cycles(); }, frame_cycles,
                   "cycles the port spent transferring data (bytes / bytes per cycle)",
                   "busy_cycles / frame.cycles: the share of the port's bandwidth used");
    g.add("max_outstanding", stat_unit::requests,
          "requests in flight at most (memory.<m>.max_outstanding; 0 = unbounded)",
          [this] { return channel_.max_outstanding(); });
    g.add("queue_depth", stat_unit::requests,
          "requests waiting to start at most; a request beyond stalls its requester (memory.<m>.queue_depth, a key of the "
          "texel memories bvf and texture; 0 = unbounded)",
          [this] { return channel_.queue_depth(); });
    stat_group& f = g.group("in_flight");
    f.add("mean", stat_unit::requests,
          "time-averaged requests in flight, transfer start to data complete (residency / frame.cycles)",
          [this, frame_cycles] {
              return ratio(static_cast<double>(channel_.residency_cycles()), static_cast<double>(frame_cycles()));
          });
    f.add("max", stat_unit::requests, "most requests in flight seen by a request as its transfer started, itself included",
          [this] { return channel_.max_in_flight(); });
    add_histogram(f.group("histogram"), stat_unit::requests, channel_.in_flight_histogram(),
                  memory_channel::histogram_buckets,
                  [](const std::string& bucket) { return "requests that found " + bucket + " others in flight as they started"; });
    g.add("achieved_bytes_per_cycle", stat_unit::bytes_per_cycle, "bytes read and written / frame.cycles",
          [this, frame_cycles] {
              return ratio(static_cast<double>(bytes_read_ + bytes_written_), static_cast<double>(frame_cycles()));
          });
    g.add("mean_queueing_delay", stat_unit::cycles,
          "mean cycles a request waited before its transfer started (bandwidth or outstanding limit)",
          [this] {
              return ratio(static_cast<double>(channel_.queueing_cycles()), static_cast<double>(channel_.requests()));
          });
}

memory_port::memory_port() { payload_.set_extension(&acceptance_); }

// The extension is the port's own member: take it off before the payload's destructor would free it.
memory_port::~memory_port() { payload_.clear_extension(&acceptance_); }

memory* memory_port::probe(tlm::tlm_initiator_socket<>& target) {
    probed_ = &target;
    timed_access t;
    tlm::tlm_generic_payload request;
    request.set_extension(&t);
    request.set_command(tlm::TLM_READ_COMMAND);
    tlm::tlm_dmi dmi;
    direct_ = target->get_direct_mem_ptr(request, dmi) ? t.target : nullptr;
    request.clear_extension(&t);
    return direct_;
}

cycle_count memory_port::transport(tlm::tlm_initiator_socket<>& target, const clock_domain& clock, bool write,
                                   uint64_t address, uint8_t* data, uint32_t length, cycle_count at) {
    if (direct_)  // granted, but the range is not the memory's
        SC_REPORT_FATAL("bumpsim/memory", ("memory access out of range at address " + std::to_string(address)).c_str());
    if (!data) SC_REPORT_FATAL("bumpsim/memory", "a timing-only read needs a memory with timed direct access");
    payload_.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    payload_.set_address(address);
    payload_.set_data_ptr(data);
    payload_.set_data_length(length);
    payload_.set_streaming_width(length);
    payload_.set_byte_enable_ptr(nullptr);
    payload_.set_dmi_allowed(false);
    payload_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time delay = clock.delay_until(at);
    acceptance_.accepted = clock.at(delay);
    target->b_transport(payload_, delay);
    if (payload_.is_response_error())
        SC_REPORT_FATAL("bumpsim/memory", ("memory access failed: " + payload_.get_response_string() +
                                           " at address " + std::to_string(address)).c_str());
    return clock.at(delay);
}

void memory::declare_parameters(parameter_set& p, const std::string& name, const std::string& what,
                                const memory_config& defaults, bool request_queue) {
    p.declare_int(name + ".latency", static_cast<int64_t>(defaults.latency), "cycles",
                  "latency of the " + what + ": cycles from a request's last byte to its data", 0,
                  max_parameter_cycles);
    p.declare_int(name + ".bytes_per_cycle", defaults.bytes_per_cycle, "bytes/cycle", "bandwidth of the " + what,
                  1, 1024);
    p.declare_int(name + ".max_outstanding", defaults.max_outstanding, "requests",
                  "requests in flight at most at the " + what + "; a request beyond waits in its queue "
                  "(K requests over latency L: K / (L + transfer) per cycle); 0 = unbounded", 0, 1 << 20);
    if (request_queue)
        p.declare_int(name + ".queue_depth", defaults.queue_depth, "requests",
                      "requests waiting to start at most at the " + what + " (in front of the max_outstanding "
                      "in flight); a request that finds the queue full stalls the bump vector fetch until "
                      "one starts; 0 = unbounded", 0, 1 << 20);
}

memory_config memory::read_parameters(const parameter_set& p, const std::string& name, bool request_queue) {
    return {static_cast<cycle_count>(p.get_int(name + ".latency")),
            static_cast<uint32_t>(p.get_int(name + ".bytes_per_cycle")),
            static_cast<uint32_t>(p.get_int(name + ".max_outstanding")),
            request_queue ? static_cast<uint32_t>(p.get_int(name + ".queue_depth")) : 0u};
}
}  // namespace bumpsim
