// Finite resources in the LT timing model, held against closed forms (docs/pipeline.md,
// "Timing model"): a memory of latency L with K requests in flight; a FIFO of depth D between
// a fast stage and a slow one; the stall breakdown adding up to the frame's cycles.
#include "harness.h"
#include "test_scenes.h"
#include "tlm/fifo.h"
#include "tlm/memory.h"
#include "tlm/pipeline.h"

#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include <algorithm>
#include <iterator>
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

TEST_CASE("memory: a request queue of depth Q takes request i the cycle after request i - Q started", "[timing][memory]") {
    // The same 100 requests as above (K = 4, latency 20, one cycle of transfer each), all wanted
    // at cycle 0, now with at most Q = 2 waiting to start: request i (i >= 2) is taken the cycle
    // after request i - 2 started, at (i - 2) mod 4 + ((i - 2) / 4) x 21 + 1; the requester is
    // stalled until then. The memory serves them as before: the queue delays only the requester.
    test::harness h("h");
    memory_config config{20, 8, 4};
    config.queue_depth = 2;
    memory m("m", clock200, config, 4096);
    h.out.bind(m.in);
    std::vector<cycle_count> done, taken;
    h.body = [&](test::harness& self) {
        memory_port port;
        uint8_t data[8] = {};
        for (int i = 0; i < 100; ++i) {
            done.push_back(port.read(self.out, clock200, 8 * i, data, 8, 0));
            taken.push_back(port.accepted());
        }
    };
    sc_core::sc_start();
    REQUIRE(done.size() == 100);
    auto start = [](int i) { return static_cast<cycle_count>(i % 4 + (i / 4) * 21); };
    for (int i = 0; i < 100; ++i) {
        INFO("request " << i);
        CHECK(done[i] == start(i) + 21);
        CHECK(taken[i] == (i < 2 ? 0 : start(i - 2) + 1));
    }
    stat_group g;
    m.register_stats(g, [] { return cycle_count{528}; });
    CHECK(g.value("queue_depth").count == 2);
}

TEST_CASE("memory: timed direct access gives b_transport's times, acceptances, bytes and statistics under every limit",
          "[timing][memory]") {
    // The same requests (reads and writes of 1 .. 40 bytes, several at one cycle, some long
    // after) to pairs of equal memories: one served by the standard b_transport of a generic
    // payload (with the memory_acceptance extension), the other through memory_port, which
    // takes the memory's timed direct access (memory::serve). Every limit: bandwidth a power of
    // two or not, outstanding requests bounded or not, request queue bounded or not.
    struct request {
        bool write;
        uint64_t address;
        uint32_t length;
        cycle_count at;
    };
    std::vector<request> requests;
    cycle_count at = 0;
    for (int i = 0; i < 300; ++i) {
        at += static_cast<cycle_count>((i * 7) % 5 == 0 ? (i % 3) * 9 : 0) + (i % 97 == 0 ? 500 : 0);
        requests.push_back({i % 4 == 3, static_cast<uint64_t>((i * 37) % 4000), static_cast<uint32_t>(1 + (i * 13) % 40), at});
    }
    const memory_config configs[] = {{20, 8, 0, 0}, {20, 8, 4, 0}, {20, 8, 4, 2}, {100, 3, 16, 1},
                                     {1, 2, 1, 1},  {1000, 16, 64, 16}, {0, 1, 0, 4}, {7, 5, 2, 0}};
    constexpr size_t n = std::size(configs);
    std::vector<std::unique_ptr<memory>> standard, direct;
    std::vector<std::unique_ptr<test::harness>> hs, hd;
    std::vector<std::vector<cycle_count>> done_s(n), done_d(n), taken_s(n), taken_d(n);
    std::vector<std::vector<uint8_t>> read_s(n), read_d(n);
    bool granted[n] = {};
    for (size_t k = 0; k < n; ++k) {
        const std::string name = std::to_string(k);
        standard.push_back(std::make_unique<memory>(("s" + name).c_str(), clock200, configs[k], 4096, 0x5a));
        direct.push_back(std::make_unique<memory>(("d" + name).c_str(), clock200, configs[k], 4096, 0x5a));
        hs.push_back(std::make_unique<test::harness>(("hs" + name).c_str()));
        hd.push_back(std::make_unique<test::harness>(("hd" + name).c_str()));
        hs[k]->out.bind(standard[k]->in);
        hd[k]->out.bind(direct[k]->in);
        hs[k]->body = [&, k](test::harness& self) {
            tlm::tlm_generic_payload p;
            memory_acceptance a;
            p.set_extension(&a);
            uint8_t buf[64];
            for (const request& r : requests) {
                for (uint32_t b = 0; b < r.length; ++b) buf[b] = static_cast<uint8_t>(r.address + b * 3);
                p.set_command(r.write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
                p.set_address(r.address);
                p.set_data_ptr(buf);
                p.set_data_length(r.length);
                p.set_streaming_width(r.length);
                p.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
                const sc_core::sc_time delay = self.send(p, clock200.delay_until(r.at));
                REQUIRE(p.is_response_ok());
                done_s[k].push_back(clock200.at(delay));
                taken_s[k].push_back(a.accepted);
                if (!r.write) read_s[k].insert(read_s[k].end(), buf, buf + r.length);
            }
            p.clear_extension(&a);
        };
        hd[k]->body = [&, k](test::harness& self) {
            timed_access t;
            tlm::tlm_generic_payload probe;
            tlm::tlm_dmi dmi;
            CHECK_FALSE(self.out->get_direct_mem_ptr(probe, dmi));  // no timed_access: refused
            probe.set_extension(&t);
            granted[k] = self.out->get_direct_mem_ptr(probe, dmi) && t.target == direct[k].get();
            probe.clear_extension(&t);
            memory_port port;
            uint8_t buf[64];
            for (const request& r : requests) {
                for (uint32_t b = 0; b < r.length; ++b) buf[b] = static_cast<uint8_t>(r.address + b * 3);
                done_d[k].push_back(r.write ? port.write(self.out, clock200, r.address, buf, r.length, r.at)
                                            : port.read(self.out, clock200, r.address, buf, r.length, r.at));
                taken_d[k].push_back(port.accepted());
                if (!r.write) read_d[k].insert(read_d[k].end(), buf, buf + r.length);
            }
        };
    }
    sc_core::sc_start();
    for (size_t k = 0; k < n; ++k) {
        INFO("memory " << k << ": latency " << configs[k].latency << ", " << configs[k].bytes_per_cycle
                       << " bytes/cycle, K = " << configs[k].max_outstanding << ", Q = " << configs[k].queue_depth);
        CHECK(granted[k]);
        REQUIRE(done_s[k].size() == requests.size());
        CHECK(done_d[k] == done_s[k]);
        CHECK(taken_d[k] == taken_s[k]);
        CHECK(read_d[k] == read_s[k]);
        CHECK(direct[k]->contents() == standard[k]->contents());
        stat_group gs, gd;
        standard[k]->register_stats(gs, [] { return cycle_count{100000}; });
        direct[k]->register_stats(gd, [] { return cycle_count{100000}; });
        for (const char* path : {"bytes_read", "bytes_written", "reads", "writes", "in_flight.max", "in_flight.histogram.0",
                                 "in_flight.histogram.3", "in_flight.histogram.8"})
            CHECK(gd.value(path).count == gs.value(path).count);
        for (const char* path : {"busy_cycles", "in_flight.mean", "mean_queueing_delay"})
            CHECK(gd.value(path).real == gs.value(path).real);
    }
    // the limits bind somewhere: otherwise the comparison would not test them
    CHECK(done_s[1] != done_s[0]);
    CHECK(taken_s[2] != std::vector<cycle_count>(taken_s[2].size(), 0));
    bool queued = false;
    for (size_t i = 0; i < requests.size(); ++i) queued = queued || taken_s[2][i] > requests[i].at;
    CHECK(queued);
}

TEST_CASE("memory: a timing-only read through the direct access counts and times the bytes but copies none",
          "[timing][memory]") {
    test::harness h("h");
    memory m("m", clock200, {10, 4, 2, 1}, 256, 0x77);
    h.out.bind(m.in);
    std::vector<cycle_count> with, without;
    h.body = [&](test::harness& self) {
        memory_port port;
        uint8_t buf[16] = {};
        for (int i = 0; i < 8; ++i) with.push_back(port.read(self.out, clock200, 16 * i, buf, 16, 0));
        CHECK(buf[0] == 0x77);
        for (int i = 0; i < 8; ++i) without.push_back(port.read(self.out, clock200, 16 * i, nullptr, 16, 1000) - 1000);
    };
    sc_core::sc_start();
    REQUIRE(with.size() == 8);
    CHECK(without == with);  // idle again at 1000: the same pattern of completions
    CHECK(m.bytes_read() == 2 * 8 * 16);
    CHECK(m.reads() == 16);
}

TEST_CASE("what-if: a bounded request queue or miss queue stalls the fetch, as the closed forms say", "[timing][frame]") {
    // 64 x 64 quad, one bump texel per fragment. (a) K = 4 in flight at latency 100, queue depth
    // 1: the frame still follows N (L + 1) / K, and the BVF, stalled on the queue, now spends
    // that time waiting for memory instead of running ahead. (b) A texel cache of 4-byte lines
    // (two texels) with a miss queue of M fills at latency 1000: at most M fills per L + 1
    // cycles, frame >= misses x (L + 1) / M, and close to it (the misses dominate).
    const scene_data quad = test::full_screen_quad();
    const double n = 64 * 64;
    pipeline_config unbounded = test::small_config();
    unbounded.bvf_memory = {100, 8, 4};
    pipeline_config queued = unbounded;
    queued.bvf_memory.queue_depth = 1;
    std::vector<std::unique_ptr<pipeline>> ps;
    ps.push_back(make("Q0", quad, unbounded));
    ps.push_back(make("Q1", quad, queued));
    const uint32_t entries[] = {1, 4};
    for (uint32_t m : entries) {
        pipeline_config c = test::small_config();
        c.bvf_memory = {1000, 8, 0};
        c.cache = {64, 4, 1, m};
        ps.push_back(make("M" + std::to_string(m), quad, c));
    }
    simulate();
    const double closed = n * 101 / 4;
    for (int i = 0; i < 2; ++i) {
        INFO(ps[i]->name() << ": " << ps[i]->frame_cycles());
        CHECK(static_cast<double>(ps[i]->frame_cycles()) >= closed);
        CHECK(static_cast<double>(ps[i]->frame_cycles()) <= closed * 1.01 + 200);
    }
    const double busy = real_stat(*ps[1], "units.bvf.busy_cycles");
    CHECK(busy == Approx(n));
    // stalled: the BVF's time is its items and its waits for room, nothing else to speak of
    CHECK(real_stat(*ps[1], "units.bvf.stalls.waiting_for_memory") + busy ==
          Approx(static_cast<double>(ps[1]->frame_cycles())).epsilon(0.01));
    CHECK(real_stat(*ps[1], "memory.bvf.mean_queueing_delay") <= real_stat(*ps[0], "memory.bvf.mean_queueing_delay") / 10);
    for (int i = 2; i < 4; ++i) {
        const double misses = real_stat(*ps[i], "cache.bvf.misses");
        const double bound = misses * 1001 / entries[i - 2];
        INFO(ps[i]->name() << ": " << ps[i]->frame_cycles() << " cycles, " << misses << " misses");
        CHECK(bound > 4 * n);
        CHECK(static_cast<double>(ps[i]->frame_cycles()) >= bound);
        CHECK(static_cast<double>(ps[i]->frame_cycles()) <= bound * 1.02 + 400);
        CHECK(real_stat(*ps[i], "memory.bvf.in_flight.max") <= entries[i - 2]);
        for (const char* unit : {"raster", "bvf", "vru", "iu"}) {
            const std::string g = std::string("units.") + unit + ".stalls.";
            CHECK(real_stat(*ps[i], g + "busy") + real_stat(*ps[i], g + "blocked") +
                      real_stat(*ps[i], g + "waiting_for_memory") + real_stat(*ps[i], g + "starved") ==
                  Approx(static_cast<double>(ps[i]->frame_cycles())));
        }
    }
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

TEST_CASE("cycle_queue: past its first 64 entries it grows, wraps and drops in order", "[timing][fifo]") {
    // Pushes outrun the drops (three in, one out) over 200 cycles, so the ring wraps while
    // full and doubles twice; what is left after each drop is what a plain deque holds.
    cycle_queue q;
    std::vector<cycle_count> model;  // the queue's cycles, oldest first
    size_t dropped = 0;
    for (cycle_count c = 1; c <= 200; ++c) {
        for (int k = 0; k < 3; ++k) {
            q.push(3 * c + k);
            model.push_back(3 * c + k);
        }
        const cycle_count through = c;  // drops 3 c - 3 .. c: one per step on average
        while (dropped < model.size() && model[dropped] <= through) ++dropped;
        REQUIRE(q.drop_through(through) == model.size() - dropped);
    }
    CHECK(q.size() == model.size() - dropped);
    CHECK(q.size() > 256);  // it grew past 64, 128 and 256 while wrapped
    CHECK(q.drop_through(601) == 1);  // 602, the last pushed
    CHECK(q.drop_through(602) == 0);
}

TEST_CASE("fifo: a batch's fragments leave at their stage entries; residency, occupancy and acceptance follow", "[timing][fifo]") {
    // Depth 4, batches of 2: batch k offered at cycle k; its fragments enter the stage at
    // 10 k + j (a slow stage). From k = 2 on batch k is accepted once fragment 2 k - 3 (the
    // last one of batch k - 2) has left, at 10 (k - 2) + 1, or at k if that is later.
    batch_fifo f(4);
    uint64_t residency = 0;
    for (cycle_count k = 0; k < 6; ++k) {
        const cycle_count accepted = f.accept(k, 2);
        CHECK(accepted == std::max<cycle_count>(k, k < 2 ? 0 : 10 * (k - 2) + 1));
        f.started(2, [k](uint64_t j) { return 10 * k + j; });
        for (uint64_t j = 0; j < 2; ++j) residency += 10 * k + j - accepted;
    }
    CHECK(f.residency_cycles() == residency);
    CHECK(f.max_occupancy() == 4);  // the FIFO full: the batch ahead waits, its own just in
    CHECK(f.histogram()[2] == 2);   // the first two batches found only themselves
    CHECK(f.histogram()[4] == 4);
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
