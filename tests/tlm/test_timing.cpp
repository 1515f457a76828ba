// Finite resources in the LT timing model, held against closed forms (docs/pipeline.md,
// "Timing model"): a memory of latency L with K requests in flight; a FIFO of depth D between
// a fast stage and a slow one; the stall breakdown adding up to the frame's cycles.
#include "harness.h"
#include "test_scenes.h"
#include "tlm/memory.h"
#include "tlm/pipeline.h"

#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace bumpsim;

namespace {

const clock_domain clock200(200.0);

double real_stat(const pipeline& p, const std::string& path) {
    const stat_value v = p.stats().value(path);
    return v.integral ? static_cast<double>(v.count) : v.real;
}

std::unique_ptr<pipeline> make(const std::string& name, const scene_data& s, const pipeline_config& c) {
    return std::make_unique<pipeline>(name.c_str(), s, c);
}

}  // namespace

TEST_CASE("memory: K requests in flight over latency L sustain K / (L + transfer) per cycle", "[timing][memory]") {
    // 100 requests of 8 bytes at 8 bytes/cycle (transfer 1 cycle), latency 20, all issued at
    // cycle 0. K = 4: request i starts at (i mod 4) + (i / 4) x 21 and completes 21 later.
    // Unbounded: the port is bandwidth-bound, one request per cycle.
    test::harness h4("h4"), h0("h0");
    memory bounded("bounded", clock200, {20, 8, 4}, 4096), unbounded("unbounded", clock200, {20, 8, 0}, 4096);
    h4.out.bind(bounded.in);
    h0.out.bind(unbounded.in);
    std::vector<cycle_count> k4, k0;
    auto issue = [](std::vector<cycle_count>& done) {
        return [&done](test::harness& self) {
            memory_port port;
            uint8_t data[8] = {};
            for (int i = 0; i < 100; ++i) done.push_back(port.read(self.out, clock200, 8 * i, data, 8, 0));
        };
    };
    h4.body = issue(k4);
    h0.body = issue(k0);
    sc_core::sc_start();
    REQUIRE(k4.size() == 100);
    for (int i = 0; i < 100; ++i) {
        INFO("request " << i);
        CHECK(k4[i] == static_cast<cycle_count>(i % 4 + (i / 4) * 21 + 21));
        CHECK(k0[i] == static_cast<cycle_count>(i + 1 + 20));
    }
    // the rate: 4 requests per 21 cycles
    CHECK(100.0 / k4.back() == Approx(4.0 / 21).epsilon(0.02));
    stat_group g4, g0;
    bounded.register_stats(g4, [] { return cycle_count{528}; });
    unbounded.register_stats(g0, [] { return cycle_count{120}; });
    CHECK(g4.value("in_flight.max").count == 4);
    CHECK(g0.value("in_flight.max").count == 21);  // latency + transfer cycles of requests, one per cycle
    CHECK(g4.value("in_flight.histogram.3").count == 97);  // every request after the first 3 found 3 others
    // request i waited (i / 4) x 21 + (i mod 4) - 0 cycles for its slot and the bandwidth
    double queued = 0;
    for (int i = 0; i < 100; ++i) queued += (i / 4) * 21 + i % 4;
    CHECK(g4.value("mean_queueing_delay").real == Approx(queued / 100));
}

TEST_CASE("what-if: frame cycles grow with the memory latency once the outstanding limit binds", "[timing][frame]") {
    // 64 x 64 quad, every fragment fetches one 2-byte bump texel (nearest); with K requests in
    // flight at latency L the BVF memory serves K per L + 1 cycles: frame ~ N (L + 1) / K.
    const scene_data quad = test::full_screen_quad();
    const double n = 64 * 64;
    struct point { cycle_count latency; uint32_t k; };
    const point points[] = {{100, 4}, {400, 4}, {400, 16}, {100, 0}, {400, 0}};
    std::vector<std::unique_ptr<pipeline>> ps;
    for (const point& pt : points) {
        pipeline_config c = test::small_config();
        c.bvf_memory = {pt.latency, 8, pt.k};
        ps.push_back(make("L" + std::to_string(pt.latency) + "_K" + std::to_string(pt.k), quad, c));
    }
    simulate();
    for (size_t i = 0; i < ps.size(); ++i) {
        const point& pt = points[i];
        const double cycles = static_cast<double>(ps[i]->frame_cycles());
        INFO(ps[i]->name() << ": " << cycles << " cycles");
        if (pt.k) {
            const double closed = n * (pt.latency + 1) / pt.k;
            CHECK(cycles >= closed);
            CHECK(cycles <= closed * 1.01 + 200);
            CHECK(real_stat(*ps[i], "memory.bvf.in_flight.max") == pt.k);
        } else {
            // unbounded: the latency is paid once (the frame follows the bottleneck, 1 per cycle)
            CHECK(cycles <= n * 1.05 + pt.latency + 200);
        }
    }
    // unbounded: 300 more cycles of latency cost 300 cycles; K = 4: N x 300 / 4
    CHECK(ps[4]->frame_cycles() - ps[3]->frame_cycles() == 300);
    CHECK(static_cast<double>(ps[1]->frame_cycles() - ps[0]->frame_cycles()) == Approx(n * 300 / 4).epsilon(0.01));
}

TEST_CASE("fifo: a stage of II 2 behind one of II 1 blocks it once the FIFO of depth D between them is full", "[timing][fifo]") {
    // ks = 0: one rotation per fragment; the VRU at 2 cycles per rotation on one lane is the
    // bottleneck, the BVF (1 per cycle) fills the FIFO between them and is then blocked about
    // one cycle per fragment. With the FIFO unbounded nothing is ever blocked. The depths are
    // ones that cover the BVF's refill (its memory latency and pipeline, 28 cycles, 14 fragments
    // at the VRU's rate); a shallower FIFO (8) costs bubbles, the same in the cycle-stepped
    // reference (tests/tlm/test_cycle_reference.cpp; docs/pipeline.md, "Timing model").
    test::quad_options o;
    o.ks = 0;
    const scene_data quad = test::full_screen_quad(o);
    const double n = 64 * 64;
    const uint32_t depths[] = {0, 16, 32};
    std::vector<std::unique_ptr<pipeline>> ps;
    for (uint32_t d : depths) {
        pipeline_config c = test::small_config();
        c.vru = {12, 2, 1};
        c.bvf_vru.depth = d;
        ps.push_back(make("D" + std::to_string(d), quad, c));
    }
    simulate();
    for (size_t i = 0; i < ps.size(); ++i) {
        const pipeline& p = *ps[i];
        const uint32_t d = depths[i];
        INFO("depth " << d << ": " << p.frame_cycles() << " cycles");
        // the bottleneck sets the frame whatever the depth
        CHECK(static_cast<double>(p.frame_cycles()) == Approx(2 * n).epsilon(0.02));
        const double max_occupancy = real_stat(p, "units.vru.input_fifo.max_occupancy");
        const double blocked = real_stat(p, "units.bvf.stalls.blocked");
        if (d == 0) {
            CHECK(blocked == 0);
            CHECK(max_occupancy > n / 4);  // the backlog grows without bound
        } else {
            CHECK(max_occupancy == d);
            CHECK(real_stat(p, "units.vru.input_fifo.mean_occupancy") <= d);
            CHECK(blocked == Approx(n).epsilon(0.05));
        }
        for (const char* unit : {"raster", "bvf", "vru", "iu"}) {
            INFO(unit);
            const std::string g = std::string("units.") + unit + ".stalls.";
            const double sum = real_stat(p, g + "busy") + real_stat(p, g + "blocked") +
                               real_stat(p, g + "waiting_for_memory") + real_stat(p, g + "starved");
            CHECK(sum == Approx(static_cast<double>(p.frame_cycles())));
            CHECK(real_stat(p, g + "busy") == Approx(real_stat(p, std::string("units.") + unit + ".busy_cycles")));
        }
    }
}

namespace {

// Whether `a.bind(b)` compiles.
template <typename A, typename B, typename = void>
struct can_bind : std::false_type {};
template <typename A, typename B>
struct can_bind<A, B, std::void_t<decltype(std::declval<A&>().bind(std::declval<B&>()))>> : std::true_type {};

struct any_module : sc_core::sc_module {};

}  // namespace

TEST_CASE("batch protocol: a batch socket binds to a unit's input, not to a memory", "[timing][protocol]") {
    using batch_out = batch_out_socket<any_module>;
    static_assert(can_bind<batch_out, batch_in_socket<any_module>>::value, "batch -> unit binds");
    static_assert(!can_bind<batch_out, tlm_utils::simple_target_socket<memory>>::value,
                  "a batch socket bound to a memory must not compile");
    static_assert(!can_bind<tlm_utils::simple_initiator_socket<any_module>, batch_in_socket<any_module>>::value,
                  "a memory port bound to a unit must not compile");
    SUCCEED("checked at compile time");
}
