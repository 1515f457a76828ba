// A platform that is not bumpsim's pipeline: a driver module sends one batch of fragments to
// bumpsim's vector rotation unit (tlm/vector_rotation_unit.h) and a sink of its own receives
// the rotated batch. It prints the rotated vectors, the cycle the batch completed and the
// unit's counters, and checks them against the rotation algorithm alone (model/rotation.h,
// applied per fragment as model/render/shading.h does): exit status 0 only when the unit
// computed what the algorithm computes.
#include "model/render/shading.h"
#include "model/rotation.h"
#include "tlm/fragment_batch.h"
#include "tlm/vector_rotation_unit.h"

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <cstdio>
#include <vector>

using namespace bumpsim;

namespace {

const clock_domain platform_clock(200.0);  // MHz
constexpr int fragment_count = 8;

// The platform's source of fragments: one batch, sent at cycle 10.
struct driver : sc_core::sc_module {
    batch_out_socket<driver> out;  // the fragment-batch protocol (tlm/fragment_batch.h)
    std::vector<fragment> sent;
    cycle_count completed_at = 0;

    SC_HAS_PROCESS(driver);
    explicit driver(sc_core::sc_module_name name) : sc_module(name), out("out") { SC_THREAD(run); }

    void run() {
        batch_pool pool;
        tlm::tlm_generic_payload& payload = pool.acquire();
        fragment_batch& batch = batch_of(payload);
        for (int i = 0; i < fragment_count; ++i) {
            fragment f;
            f.x = static_cast<uint16_t>(i);
            f.specular = true;
            f.n = {0.1 * i, 0.3 + 0.05 * i};
            f.l[0] = {0.8 - 0.07 * i, 0.2 + 0.1 * i};
            f.h[0] = {0.4 + 0.02 * i, 0.1 + 0.03 * i};
            batch.fragments.push_back(f);
        }
        sent = batch.fragments;
        sc_core::sc_time delay = platform_clock.duration(10);
        out->b_transport(payload, delay);  // the returned delay: when the unit accepted the batch
        completed_at = batch.completed;     // the completion cycle travels in the batch
        payload.release();
    }
};

// The platform's end of the line: keeps what arrives.
struct sink : sc_core::sc_module {
    batch_in_socket<sink> in;
    std::vector<fragment> received;

    explicit sink(sc_core::sc_module_name name) : sc_module(name), in("in") {
        in.register_b_transport(this, &sink::b_transport);
    }
    void b_transport(tlm::tlm_generic_payload& payload, sc_core::sc_time& delay) {
        fragment_batch& batch = batch_of(payload);
        batch.completed = platform_clock.at(delay);  // the last unit of the line sets it
        received.insert(received.end(), batch.fragments.begin(), batch.fragments.end());
        payload.set_response_status(tlm::TLM_OK_RESPONSE);
    }
};

}  // namespace

int sc_main(int, char*[]) {
    numeric_config numeric;  // 10-bit tables, 16-bit entries, 32-bit datapath
    const unit_timing timing{4, 1, 2};  // latency, interval, lanes
    driver source("source");
    vector_rotation_unit vru("vru", platform_clock, timing, 1, "paper", numeric);
    sink drain("drain");
    source.out.bind(vru.in);
    vru.out.bind(drain.in);
    sc_core::sc_start();

    auto reference = make_rotation("paper", numeric);
    int mismatches = drain.received.size() == source.sent.size() ? 0 : 1;
    for (size_t i = 0; i < drain.received.size() && i < source.sent.size(); ++i) {
        const fragment& f = drain.received[i];
        fragment expected = source.sent[i];
        rotate_fragment(*reference, expected);
        const polar l = expected.l_ref[0], h = expected.h_ref[0];
        const bool same = f.l_ref[0].phi == l.phi && f.l_ref[0].theta == l.theta &&
                          f.h_ref[0].phi == h.phi && f.h_ref[0].theta == h.theta;
        if (!same) ++mismatches;
        std::printf("fragment %zu: L_ref (%.6f, %.6f) H_ref (%.6f, %.6f)%s\n", i, f.l_ref[0].phi,
                    f.l_ref[0].theta, f.h_ref[0].phi, f.h_ref[0].theta, same ? "" : "  MISMATCH");
    }
    std::printf("completed at cycle %llu; light rotations %llu, half rotations %llu\n",
                static_cast<unsigned long long>(source.completed_at),
                static_cast<unsigned long long>(vru.light_rotations()),
                static_cast<unsigned long long>(vru.half_rotations()));
    if (vru.light_rotations() != fragment_count || vru.half_rotations() != fragment_count) ++mismatches;
    std::printf("%s\n", mismatches == 0 ? "ok: the unit computed what the algorithm computes"
                                        : "FAILED: the unit differs from the algorithm");
    return mismatches == 0 ? 0 : 1;
}
