// A frame shaded before the simulation (model/render/preshaded_source.h, what `bumpsim bench
// timing` times the LT timing model with) runs through the pipeline as the normal run does:
// the same frame cycles, stall breakdowns, memory traffic and image, with the units doing no
// functional work of their own.
#include "pipeline_stat.h"
#include "test_scenes.h"
#include "model/render/preshaded_source.h"
#include "tlm/pipeline.h"
#include "traces/fragment_tap.h"

#include <memory>
#include <string>
#include <vector>

using namespace bumpsim;

namespace {

using test::stat;

scene_data occluded_quad() {
    test::quad_options o;
    o.lights = 2;
    o.color_texture = true;
    scene_data quad = test::full_screen_quad(o);
    test::add_occluder(quad);
    return quad;
}

// Finite resources that bind: small FIFOs, few requests in flight, bounded request and miss queues.
std::vector<pipeline_config> bounded_configs() {
    std::vector<pipeline_config> cs;
    for (int i = 0; i < 3; ++i) {
        pipeline_config c = test::small_config();
        c.raster_bvf.depth = c.bvf_vru.depth = c.vru_iu.depth = 4u << i;
        c.bvf_memory = {20u + 40u * i, 8, 2u << i, static_cast<uint32_t>(i)};
        c.texture_memory = {30, 4, 4, 2};
        c.framebuffer = {10, 16, 2};
        c.vru.lanes = 1 + i;
        c.frame.texture.sampling = i == 1 ? sampling_mode::nearest : sampling_mode::bilinear;
        if (i != 0) c.cache = {1024, 32, 2};
        c.cache.miss_queue = static_cast<uint32_t>(i);
        cs.push_back(c);
    }
    return cs;
}

}  // namespace

TEST_CASE("a preshaded frame times as the normal run: frame cycles, stalls, traffic, image", "[frame][timing]") {
    const scene_data quad = occluded_quad();
    const std::vector<pipeline_config> configs = bounded_configs();
    std::vector<std::unique_ptr<pipeline>> normal, preshaded;
    std::vector<const preshaded_source*> sources;
    for (size_t i = 0; i < configs.size(); ++i) {
        normal.push_back(std::make_unique<pipeline>(("n" + std::to_string(i)).c_str(), quad, configs[i]));
        auto source = std::make_unique<preshaded_source>(quad, configs[i].frame, 2);
        sources.push_back(source.get());
        preshaded.push_back(
            std::make_unique<pipeline>(("p" + std::to_string(i)).c_str(), quad, configs[i], std::move(source)));
    }
    simulate();
    for (size_t i = 0; i < configs.size(); ++i) {
        INFO("configuration " << i);
        const pipeline &n = *normal[i], &p = *preshaded[i];
        REQUIRE(n.finished());
        REQUIRE(p.finished());
        CHECK(p.host_threads() == 1);  // the pipeline's own source would shade on one thread
        CHECK(p.frame_cycles() == n.frame_cycles());
        CHECK(p.frame_cycles() > 0);
        CHECK(sources[i]->fragment_count() == stat(n, "fragments.shaded"));
        for (const char* u : {"raster", "bvf", "vru", "iu"})
            for (const char* s : {"busy", "blocked", "waiting_for_memory", "starved"}) {
                const std::string path = std::string("units.") + u + ".stalls." + s;
                INFO(path);
                CHECK(p.stats().value(path).real == n.stats().value(path).real);
            }
        for (const char* s : {"memory.bvf.bytes_read", "memory.texture.bytes_read", "memory.framebuffer.bytes_written",
                              "memory.depth.bytes_written", "units.bvf.input_fifo.max_occupancy",
                              "units.iu.input_fifo.max_occupancy", "memory.bvf.in_flight.max", "units.iu.pixels_written"})
            CHECK(stat(p, s) == stat(n, s));
        CHECK(p.image() == n.image());
    }
    // the resources bind somewhere: the comparison covers back-pressure and memory waits
    CHECK(normal[0]->stats().value("units.raster.stalls.blocked").real +
              normal[0]->stats().value("units.bvf.stalls.waiting_for_memory").real > 0);
}

// The threads' hand-over (model/render/block_shading.h): whichever thread shades a range, the
// consumer gets every block in order with the fragments one thread alone makes, each range is
// shaded exactly once (by a worker or by the consumer instead of waiting), and the wait figures
// of report.json's host section are sane.
TEST_CASE("shading ahead: every range once, by a worker or the consumer, the same blocks for any thread count",
          "[frame][threads]") {
    test::quad_options o;
    o.width = 200;  // 100 x 60 blocks of 2 x 2: 6,000 blocks, 47 ranges of 128, the last one partial
    o.height = 120;
    o.lights = 2;
    o.color_texture = true;
    scene_data quad = test::full_screen_quad(o);
    test::add_occluder(quad);
    const pipeline_config c = test::small_config();
    struct taken {
        int index;
        block_result result;
        std::vector<uint32_t> depth;
        std::vector<fragment> fragments;       // whole fragments
        std::vector<fragment_timing> timing;   // timing records (a timing_only source)
    };
    const auto take_all = [&](shading_ahead& source) {
        std::vector<taken> blocks;
        int index = 0;
        raster_block region;
        while (source.next_block(index, region)) {
            taken t{index, {}, std::vector<uint32_t>(static_cast<size_t>(region.width) * region.height, depth_clear), {}, {}};
            t.result = source.timing_only() ? source.process_block_timing(index, t.depth.data(), t.timing)
                                            : source.process_block(index, t.depth.data(), t.fragments);
            blocks.push_back(std::move(t));
        }
        return blocks;
    };
    frame_options whole = c.frame;  // whole fragments cross (as for a fragment file)
    whole.raster.every_field = true;
    frame_options timing = c.frame;  // only what the timing reads crosses (fragment_timing)
    timing.raster.every_field = false;
    shading_ahead alone(quad, whole, 1);
    REQUIRE(!alone.timing_only());
    const std::vector<taken> reference = take_all(alone);
    const uint64_t ranges = static_cast<uint64_t>(alone.range_count());
    REQUIRE(ranges > 8);
    CHECK(alone.waits().consumer_ranges == ranges);  // no worker: the consumer shades every range
    CHECK(alone.waits().worker_ranges == 0);
    CHECK(alone.waits().consumer_waits == 0);
    REQUIRE(reference.size() > 100);
    for (int threads : {1, 2, 3, 7})
        for (const frame_options* options : {&whole, &timing}) {
            const bool timing_only = options == &timing;
            if (threads == 1 && !timing_only) continue;  // the reference
            INFO(threads << " threads, " << (timing_only ? "timing records" : "whole fragments"));
            shading_ahead ahead(quad, *options, threads);
            REQUIRE(ahead.timing_only() == timing_only);
            const std::vector<taken> blocks = take_all(ahead);
            const thread_waits w = ahead.waits();
            CHECK(w.consumer_ranges + w.worker_ranges == ranges);
            CHECK(w.consumer_waits <= ranges);
            CHECK(w.consumer_seconds >= 0);
            CHECK(w.worker_seconds_max <= w.worker_seconds);
            CHECK(w.tail_seconds >= 0);
            CHECK(ahead.counts().fragments_shaded == alone.counts().fragments_shaded);
            CHECK(ahead.counts().depth_tests == alone.counts().depth_tests);
            REQUIRE(blocks.size() == reference.size());
            size_t differing = 0;  // fragments (or their records) not equal to the one thread's whole ones
            size_t textured = 0;   // fragments with u, v not both zero (the taps' coordinates are compared)
            for (size_t b = 0; b < blocks.size(); ++b) {
                INFO("block " << blocks[b].index);
                REQUIRE(blocks[b].index == reference[b].index);
                CHECK(blocks[b].result.shaded == reference[b].result.shaded);
                CHECK(blocks[b].depth == reference[b].depth);
                // a source hands over one kind: records or whole fragments
                CHECK((timing_only ? blocks[b].fragments.empty() : blocks[b].timing.empty()));
                const size_t n = timing_only ? blocks[b].timing.size() : blocks[b].fragments.size();
                REQUIRE(n == reference[b].fragments.size());
                for (size_t f = 0; f < n; ++f) {
                    const fragment& y = reference[b].fragments[f];
                    const fragment_timing x = timing_only ? blocks[b].timing[f] : timing_of(blocks[b].fragments[f]);
                    // u, v: where a map is read (raster_options::every_field: else not computed)
                    const scene_object& o = quad.objects[static_cast<size_t>(y.object)];
                    const bool mapped = o.bump_map >= 0 || o.color_texture >= 0;
                    textured += mapped && (y.u != 0 || y.v != 0);
                    differing += !(x.x == y.x && x.y == y.y && x.object == y.object &&
                                   ((timing_only && !mapped) || (x.u == y.u && x.v == y.v)) &&
                                   x.pixel == y.pixel && x.light_count == y.light_count && x.specular == y.specular &&
                                   x.unrotated == y.unrotated);
                    if (!timing_only) {
                        const fragment& w = blocks[b].fragments[f];
                        differing += !(w.intensity == y.intensity && w.n_perturbed.theta == y.n_perturbed.theta &&
                                       w.l_ref[1].phi == y.l_ref[1].phi && w.h_ref[0].theta == y.h_ref[0].theta &&
                                       w.base_color == y.base_color && w.depth == y.depth);
                    }
                }
            }
            CHECK(differing == 0);
            CHECK(textured > 100);
        }
    // a source hands over the kind it holds: the other kind asked of it is a model bug
    shading_ahead records(quad, timing, 2);
    int index = 0;
    raster_block region;
    REQUIRE(records.next_block(index, region));
    std::vector<uint32_t> words(static_cast<size_t>(region.width) * region.height, depth_clear);
    std::vector<fragment> fragments;
    CHECK_THROWS_AS(records.process_block(index, words.data(), fragments), model_bug);
    CHECK(fragments.empty());
}

TEST_CASE("a fragment tap on fragments shaded ahead without their vectors stops the run", "[frame][guard]") {
    // raster_options::every_field unset: only the timing records cross the threads, so a tap
    // would read fields that were never handed over. The illumination unit refuses.
    struct counting_tap final : fragment_tap {
        int batches = 0;
        void shaded(const fragment_batch&) override { ++batches; }
    } tap;
    const scene_data quad = test::full_screen_quad();
    pipeline_config c = test::small_config();
    c.frame.raster.every_field = false;
    auto source = std::make_unique<preshaded_source>(quad, c.frame, 2);
    REQUIRE(source->timing_only());
    pipeline p("p", quad, c, std::move(source));
    p.iu.tap = &tap;
    CHECK_THROWS_WITH(simulate(), Catch::Contains("fragment tap") && Catch::Contains("every_field"));
    CHECK(tap.batches == 0);
}
