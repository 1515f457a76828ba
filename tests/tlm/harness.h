// Small SystemC test harnesses: an initiator that runs a test body in a thread (so that
// sockets are bound and b_transport may be called), and a sink target for fragment batches
// that records what reached it.
#pragma once

#include "tlm/fragment_batch.h"
#include "tlm/timing.h"

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <functional>
#include <vector>

namespace bumpsim::test {

// `Types`: the protocol of its socket (tlm_base_protocol_types to a memory,
// batch_protocol_types to a unit).
template <typename Types>
struct basic_harness : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<basic_harness, 32, Types> out;
    std::function<void(basic_harness&)> body;
    bool ran = false;

    SC_HAS_PROCESS(basic_harness);
    explicit basic_harness(sc_core::sc_module_name name) : sc_module(name), out("out") { SC_THREAD(run); }
    void run() {
        if (body) body(*this);
        ran = true;
    }
    // Send `payload` with `delay`; returns the delay the target returned.
    sc_core::sc_time send(tlm::tlm_generic_payload& payload, sc_core::sc_time delay) {
        out->b_transport(payload, delay);
        return delay;
    }
};
using harness = basic_harness<tlm::tlm_base_protocol_types>;    // drives a memory
using batch_harness = basic_harness<batch_protocol_types>;     // drives a unit

struct batch_sink : sc_core::sc_module {
    batch_in_socket<batch_sink> in;
    std::vector<sc_core::sc_time> arrivals;  // the delay each batch arrived with
    std::vector<fragment> fragments;         // everything that arrived, in order

    explicit batch_sink(sc_core::sc_module_name name) : sc_module(name), in("in") {
        in.register_b_transport(this, &batch_sink::b_transport);
    }
    void b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
        arrivals.push_back(delay);
        const fragment_batch& b = batch_of(p);
        fragments.insert(fragments.end(), b.fragments.begin(), b.fragments.end());
        p.set_response_status(tlm::TLM_OK_RESPONSE);
    }
};

}  // namespace bumpsim::test
