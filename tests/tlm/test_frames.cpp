// Whole frames with closed-form answers, and the SystemC image against the plain loop. Several
// pipelines may share one simulation (one elaboration per process): each keeps its own time.
#include "pipeline_stat.h"
#include "test_scenes.h"
#include "tlm/pipeline.h"


#include <memory>
#include <set>
#include <string>

using namespace bumpsim;

namespace {

using test::stat;

// What one fragment costs the two units, from one call of each algorithm.
op_counts per_fragment(const shading_options& s, const phong_params& phong) {
    auto r = make_rotation(s.rotation, s.numeric);
    auto il = make_illumination(s.illumination, s.numeric, phong);
    const polar n{0.3, 0.4}, l{1.0, 0.8}, h{0.7, 0.5}, np{0.2, 0.1};
    const bool specular = specular_enabled(phong);
    r->rotate(l, n);
    if (specular) r->rotate(h, n);
    il->shade(l, specular ? &h : nullptr, np);
    op_counts c = r->counts();
    c += il->counts();
    return c;
}

std::unique_ptr<pipeline> make(const std::string& name, const scene_data& s, const pipeline_config& c) {
    return std::make_unique<pipeline>(name.c_str(), s, c);
}

}  // namespace

TEST_CASE("a full-screen quad gives W x H fragments whatever the batch shape", "[frame]") {
    const scene_data quad = test::full_screen_quad({50, 30});
    pipeline_config quads = test::small_config(), spans = quads, tiles = quads;
    spans.frame.raster.block_width = 16;
    spans.frame.raster.block_height = 1;
    tiles.frame.raster.block_width = tiles.frame.raster.block_height = 8;
    auto a = make("quads", quad, quads), b = make("spans", quad, spans), c = make("tiles", quad, tiles);
    simulate();
    for (pipeline* p : {a.get(), b.get(), c.get()}) {
        INFO(p->name());
        REQUIRE(p->finished());
        CHECK(stat(*p, "fragments.generated") == 50 * 30);
        CHECK(stat(*p, "fragments.shaded") == 50 * 30);
        CHECK(stat(*p, "units.iu.pixels_written") == 50 * 30);
        CHECK(stat(*p, "memory.framebuffer.bytes_written") == 50 * 30 * 4);
        CHECK(stat(*p, "memory.depth.bytes_read") == 50 * 30 * 4);
        CHECK(stat(*p, "memory.depth.bytes_written") == 50 * 30 * 4);
        CHECK(p->raster.payloads_allocated() == 1);  // pooled: one payload reused for every batch
        // temporal decoupling: a wait() per quantum, not per batch
        CHECK(stat(*p, "units.raster.quantum_syncs") <= p->frame_cycles() / quads.quantum_cycles + 1);
        CHECK(stat(*p, "units.raster.quantum_syncs") < stat(*p, "units.raster.batches"));
    }
    CHECK(stat(*a, "units.raster.batches") == 25 * 15);
    CHECK(stat(*b, "units.raster.batches") == 4 * 30);
    CHECK(stat(*c, "units.raster.batches") == 7 * 4);
}

TEST_CASE("table accesses are fragments x the algorithms' per-fragment counts", "[frame]") {
    const scene_data quad = test::full_screen_quad();
    const char* pairs[][2] = {{"paper", "paper"}, {"exact-angular", "kim"}, {"cartesian", "cartesian"}};
    std::vector<std::unique_ptr<pipeline>> ps;
    std::vector<pipeline_config> configs;
    for (auto& pr : pairs) {
        pipeline_config c = test::small_config();
        c.frame.shading.rotation = pr[0];
        c.frame.shading.illumination = pr[1];
        configs.push_back(c);
        ps.push_back(make(std::string(pr[0]) + "_" + pr[1], quad, c));
    }
    simulate();
    const uint64_t fragments = 64 * 64;
    for (size_t i = 0; i < ps.size(); ++i) {
        INFO(ps[i]->name());
        const op_counts one = per_fragment(configs[i].frame.shading, quad.objects[0].phong);
        const op_counts all = ps[i]->ops();
        CHECK(stat(*ps[i], "ops.table_accesses") == fragments * one.table_accesses());
        CHECK(stat(*ps[i], "ops.multiplies") == fragments * one.multiplies);
        CHECK(stat(*ps[i], "ops.adds") == fragments * one.adds);
        for (int t = 0; t < table_count; ++t) {
            INFO(table_name(static_cast<table_id>(t)));
            CHECK(all.table_reads[t] == fragments * one.table_reads[t]);
            CHECK(stat(*ps[i], std::string("tables.") + table_name(static_cast<table_id>(t)) + ".accesses") ==
                  fragments * one.table_reads[t]);
        }
    }
    // the paper's units: 9 reads per rotation, L and H, then 6 cosines, diffuse, specular
    CHECK(stat(*ps[0], "ops.table_accesses") == fragments * (2 * 9 + 8));
}

TEST_CASE("without a cache BVF bytes = fragments x texel size x taps", "[frame]") {
    const scene_data quad = test::full_screen_quad();
    pipeline_config nearest = test::small_config(), bilinear = nearest, cartesian = nearest, wide = nearest;
    bilinear.frame.texture.sampling = sampling_mode::bilinear;
    cartesian.frame.texture.normal_format = texel_format::cartesian;
    wide.frame.texture.phi_bits = 10;
    wide.frame.texture.theta_bits = 9;
    wide.frame.texture.sampling = sampling_mode::bilinear;
    auto a = make("nearest", quad, nearest), b = make("bilinear", quad, bilinear),
         c = make("cartesian", quad, cartesian), d = make("wide", quad, wide);
    simulate();
    const uint64_t f = 64 * 64;
    CHECK(stat(*a, "memory.bvf.bytes_read") == f * 2 * 1);
    CHECK(stat(*b, "memory.bvf.bytes_read") == f * 2 * 4);
    CHECK(stat(*c, "memory.bvf.bytes_read") == f * 3 * 1);
    CHECK(stat(*d, "memory.bvf.bytes_read") == f * 3 * 4);  // 19 bits round up to 3 bytes
    CHECK(stat(*b, "units.bvf.bump_texel_reads") == f * 4);
    CHECK(stat(*a, "memory.texture.bytes_read") == 0);  // no color texture
}

TEST_CASE("cycles follow the bottleneck: fragments x interval / lanes + the fill latency", "[frame][timing]") {
    // Margin: the fill is bounded by every latency (units, hops, memories) plus one batch's work
    // in each of the other stages and its transfers; it is under 2% of the frame here.
    const scene_data quad = test::full_screen_quad();
    const uint64_t f = 64 * 64;
    pipeline_config iu4 = test::small_config(), iu6x2 = iu4, vru2 = iu4, memory_bound = iu4;
    iu4.iu = {8, 4, 1};       // 4 cycles per fragment
    iu6x2.iu = {8, 6, 2};     // 3 cycles per fragment
    vru2.vru = {12, 2, 1};    // 2 rotations per fragment x 2 cycles = 4 cycles per fragment
    memory_bound.frame.texture.sampling = sampling_mode::bilinear;
    memory_bound.bvf_memory = {20, 1};  // 4 taps x 2 bytes at 1 byte/cycle = 8 cycles per fragment
    struct expectation { pipeline_config config; double per_fragment; };
    const expectation cases[] = {{iu4, 4.0}, {iu6x2, 3.0}, {vru2, 4.0}, {memory_bound, 8.0}};
    std::vector<std::unique_ptr<pipeline>> ps;
    for (size_t i = 0; i < 4; ++i) ps.push_back(make("case" + std::to_string(i), quad, cases[i].config));
    simulate();
    for (size_t i = 0; i < 4; ++i) {
        const pipeline_config& c = cases[i].config;
        const double body = f * cases[i].per_fragment;
        const double batch = 4;  // fragments per quad
        const double fill = c.raster.latency + c.bvf.latency + c.vru.latency + c.iu.latency + 3.0 * c.hop_latency +
                            c.depth_buffer.latency + c.bvf_memory.latency + c.framebuffer.latency +
                            batch * (c.raster.interval + c.bvf.interval + 2.0 * c.vru.interval + c.iu.interval) +
                            batch * 8.0 / c.bvf_memory.bytes_per_cycle + 16;
        const double cycles = static_cast<double>(ps[i]->frame_cycles());
        INFO("case " << i << ": " << cycles << " cycles, closed form " << body << " + fill <= " << fill);
        CHECK(cycles >= body);
        CHECK(cycles <= body + fill);
        CHECK(fill < 0.02 * body);
        CHECK(ps[i]->stats().value("throughput.fragments_per_cycle").real ==
              Approx(1.0 / cases[i].per_fragment).epsilon(0.01));
    }
    // the bottleneck unit is busy all the time, the others are not
    CHECK(ps[0]->stats().value("units.iu.utilization").real == Approx(1.0).epsilon(0.01));
    CHECK(ps[0]->stats().value("units.vru.utilization").real < 0.3);
    CHECK(ps[3]->stats().value("memory.bvf.utilization").real == Approx(1.0).epsilon(0.01));
}

TEST_CASE("doubling a non-bottleneck latency barely moves the cycles", "[frame][timing]") {
    const scene_data quad = test::full_screen_quad();
    pipeline_config base = test::small_config();
    base.iu = {8, 4, 1};  // the bottleneck
    pipeline_config slower_vru = base, slower_memory = base;
    slower_vru.vru.latency *= 2;
    slower_memory.bvf_memory.latency *= 2;
    auto a = make("base", quad, base), b = make("slower_vru", quad, slower_vru),
         c = make("slower_memory", quad, slower_memory);
    simulate();
    const cycle_count ca = a->frame_cycles(), cb = b->frame_cycles(), cc = c->frame_cycles();
    INFO(ca << " " << cb << " " << cc);
    // each latency adds to the fill once, not per fragment
    CHECK(cb >= ca);
    CHECK(cb - ca <= base.vru.latency);
    CHECK(cc >= ca);
    CHECK(cc - ca <= base.bvf_memory.latency);
    CHECK(static_cast<double>(cb - ca) / ca < 0.001);
}

TEST_CASE("the SystemC frame equals the plain loop's bit for bit", "[frame][image]") {
    scene_data bumped = test::full_screen_quad({64, 64, true, true, 0.3});
    scene_data occluded = test::full_screen_quad({64, 48, true, false, 0.3});
    test::add_occluder(occluded);
    std::vector<std::pair<scene_data, pipeline_config>> cases;
    pipeline_config c = test::small_config();
    cases.push_back({bumped, c});
    c.frame.texture.sampling = sampling_mode::bilinear;
    c.frame.texture.layout = texel_layout::morton;
    c.cache = {1024, 32, 2};
    cases.push_back({bumped, c});
    c = test::small_config();
    c.frame.raster.interpolation = interpolation_mode::cartesian;
    c.frame.raster.block_width = c.frame.raster.block_height = 8;
    c.frame.texture.normal_format = texel_format::cartesian;
    c.frame.texture.layout = texel_layout::tiled;
    c.frame.shading.rotation = "exact-angular";
    c.frame.shading.illumination = "kim";
    cases.push_back({bumped, c});
    c = test::small_config();
    c.frame.shading.numeric.float_mode = true;
    c.frame.shading.rotation = "cartesian";
    c.frame.shading.illumination = "cartesian";
    cases.push_back({occluded, c});
    scene_data two_lights = test::full_screen_quad({64, 64, true, true, 0.3, 2});
    test::add_occluder(two_lights);
    two_lights.objects[1].phong.ks = 0.0;  // a matte occluder: a second material
    cases.push_back({two_lights, test::small_config()});
    c = test::small_config();
    c.frame.texture.twist_correction = false;
    c.frame.shading.rotation = "reference";
    c.frame.shading.illumination = "reference";
    cases.push_back({two_lights, c});
    std::vector<std::unique_ptr<pipeline>> ps;
    for (size_t i = 0; i < cases.size(); ++i)
        ps.push_back(make("case" + std::to_string(i), cases[i].first, cases[i].second));
    simulate();
    for (size_t i = 0; i < cases.size(); ++i) {
        INFO("case " << i);
        REQUIRE(ps[i]->finished());
        const reference_result ref = render_reference(cases[i].first, cases[i].second.frame);
        REQUIRE(ps[i]->image().size() == ref.rgba.size());
        CHECK(ps[i]->image() == ref.rgba);
        CHECK(stat(*ps[i], "fragments.shaded") == ref.raster.fragments_shaded);
        CHECK(ps[i]->ops() == [&] { op_counts o = ref.rotation_ops; o += ref.illumination_ops; return o; }());
        // not a blank image: several distinct grey levels
        std::set<uint8_t> levels;
        for (size_t k = 0; k < ref.rgba.size(); k += 4) levels.insert(ref.rgba[k]);
        CHECK(levels.size() > 10);
    }
}

TEST_CASE("the plain loop's renderer gives the same frame every time (the bench's steady state)", "[frame][image]") {
    scene_data two_lights = test::full_screen_quad({64, 48, true, true, 0.3, 2});
    test::add_occluder(two_lights);
    pipeline_config c = test::small_config();
    std::vector<pipeline_config> configs{c};
    c.frame.shading.numeric.float_mode = true;
    configs.push_back(c);
    c.frame.shading.rotation = "exact-angular";
    c.frame.shading.illumination = "kim";
    configs.push_back(c);
    c.frame.shading.numeric.float_mode = false;
    configs.push_back(c);
    for (size_t i = 0; i < configs.size(); ++i) {
        INFO("config " << i);
        const reference_result once = render_reference(two_lights, configs[i].frame);
        reference_renderer renderer(two_lights, configs[i].frame);
        for (int frame = 0; frame < 3; ++frame) {
            INFO("frame " << frame);
            const reference_result r = renderer.render();
            CHECK(r.rgba == once.rgba);
            CHECK(r.raster.fragments_shaded == once.raster.fragments_shaded);
            CHECK(r.raster.depth_tests == once.raster.depth_tests);
            CHECK(r.raster.triangles == once.raster.triangles);
            CHECK(r.rotation_ops == once.rotation_ops);
            CHECK(r.illumination_ops == once.illumination_ops);
            CHECK(r.bump_samples == once.bump_samples);
        }
        CHECK(once.raster.fragments_shaded > 1000u);
        CHECK(once.rotation_ops.table_accesses() > 1000u);
    }
}

TEST_CASE("ks = 0: no half vector interpolated or rotated no specular table read", "[frame][skip]") {
    const scene_data matte = test::full_screen_quad({64, 64, true, false, 0.0});
    auto p = make("matte", matte, test::small_config());
    simulate();
    const uint64_t f = 64 * 64;
    CHECK(stat(*p, "fragments.shaded") == f);
    CHECK(stat(*p, "tables.specular.accesses") == 0);
    CHECK(stat(*p, "tables.diffuse.accesses") == f);
    CHECK(stat(*p, "units.vru.half_rotations") == 0);
    CHECK(stat(*p, "units.vru.light_rotations") == f);
    CHECK(stat(*p, "units.vru.items") == f);
    CHECK(stat(*p, "fragments.h_interpolated") == 0);
    CHECK(stat(*p, "ops.vru.table_accesses") == f * 9);   // L only
    CHECK(stat(*p, "ops.iu.table_accesses") == f * 4);    // 3 cosines + diffuse
}

TEST_CASE("two lights: each light's L and H rotated and shaded, ambient once, materials per object",
          "[frame][lights]") {
    const scene_data one = test::full_screen_quad({64, 64, true, false, 0.3, 1});
    const scene_data two = test::full_screen_quad({64, 64, true, false, 0.3, 2});
    scene_data mixed = two;  // the occluder (left half) is matte: no H there
    test::add_occluder(mixed);
    mixed.objects[1].phong.ks = 0.0;
    auto p1 = make("one", one, test::small_config()), p2 = make("two", two, test::small_config()),
         pm = make("mixed", mixed, test::small_config());
    simulate();
    const uint64_t f = 64 * 64, half = 32 * 64;
    CHECK(stat(*p2, "units.vru.light_rotations") == 2 * f);
    CHECK(stat(*p2, "units.vru.half_rotations") == 2 * f);
    CHECK(stat(*p2, "units.vru.items") == 4 * f);
    CHECK(stat(*p2, "fragments.l_interpolated") == 2 * f);
    CHECK(stat(*p2, "fragments.h_interpolated") == 2 * f);
    CHECK(stat(*p2, "ops.vru.table_accesses") == 2 * stat(*p1, "ops.vru.table_accesses"));
    CHECK(stat(*p2, "ops.iu.table_accesses") == 2 * stat(*p1, "ops.iu.table_accesses"));
    // light 2 adds its intensity less the ambient term: two adders per fragment
    CHECK(stat(*p2, "ops.iu.adds") == 2 * stat(*p1, "ops.iu.adds") + 2 * f);
    // the VRU is the bottleneck at 12 cycles per rotation, 2 lanes: twice the rotations, about
    // twice the cycles
    CHECK(static_cast<double>(p2->frame_cycles()) / p1->frame_cycles() == Approx(2.0).epsilon(0.05));

    // per object: the matte occluder's fragments need no H; having no bump map, they are not
    // rotated at all (model/render/shading.h)
    CHECK(stat(*pm, "units.vru.light_rotations") == 2 * (f - half));
    CHECK(stat(*pm, "units.vru.fragments_unrotated") == half);
    CHECK(stat(*pm, "units.vru.half_rotations") == 2 * (f - half));
    CHECK(stat(*pm, "tables.specular.accesses") == 2 * (f - half));
    CHECK(pm->iu.algorithms().materials() == 2);

    // ambient once: where neither light reaches (an intensity of ka Ia only), the two-light
    // image is no brighter than the one-light image's darkest pixels would allow
    const phong_params& ph = two.objects[0].phong;
    auto il = make_illumination("paper", numeric_config{}, ph);
    const polar away{0.0, pi};  // a light straight below the surface
    const double dark1 = il->shade(away, nullptr, polar{}).intensity;
    const double dark2 = il->accumulate_light(dark1, il->shade(away, nullptr, polar{}).intensity);
    CHECK(dark2 == Approx(dark1).margin(1e-3));
    CHECK(dark1 == Approx(ph.ambient_intensity * ph.ka).margin(2e-3));
}

TEST_CASE("an object without a bump map reads no BVF bytes", "[frame][skip]") {
    const scene_data flat = test::full_screen_quad({64, 64, false, false, 0.3});
    auto p = make("flat", flat, test::small_config());
    simulate();
    CHECK(stat(*p, "fragments.shaded") == 64 * 64);
    CHECK(stat(*p, "memory.bvf.bytes_read") == 0);
    CHECK(stat(*p, "memory.bvf.reads") == 0);
    CHECK(stat(*p, "fragments.bump_fetched") == 0);
    CHECK(stat(*p, "units.bvf.items") == 0);
    CHECK(p->stats().value("units.bvf.busy_cycles").real == 0.0);
}

TEST_CASE("occluded fragments cost their depth test only", "[frame][skip]") {
    scene_data s = test::full_screen_quad({64, 64, true, false, 0.3});
    test::add_occluder(s);  // nearer, over the left half, no bump map
    auto p = make("occluded", s, test::small_config());
    simulate();
    const uint64_t f = 64 * 64, half = 32 * 64;
    CHECK(stat(*p, "fragments.generated") == f + half);
    CHECK(stat(*p, "fragments.shaded") == f);
    CHECK(stat(*p, "fragments.occluded") == half);
    CHECK(stat(*p, "units.raster.items") == f + half);  // every depth test takes a slot
    CHECK(stat(*p, "units.iu.fragments") == f);
    CHECK(stat(*p, "fragments.bump_fetched") == half);      // the visible right half only
    CHECK(stat(*p, "memory.bvf.bytes_read") == half * 2);
    CHECK(stat(*p, "units.vru.light_rotations") == half);  // the occluder has no bump map: not rotated
}

TEST_CASE("a texel cache: fills whole lines hits plus misses = texel reads same image", "[frame][cache]") {
    const scene_data quad = test::full_screen_quad();
    pipeline_config none = test::small_config();
    none.frame.texture.sampling = sampling_mode::bilinear;
    pipeline_config cached = none;
    cached.cache = {512, 16, 2};
    auto a = make("none", quad, none), b = make("cached", quad, cached);
    simulate();
    const uint64_t hits = stat(*b, "cache.hits"), misses = stat(*b, "cache.misses");
    CHECK(hits + misses == stat(*b, "units.bvf.bump_texel_reads"));
    CHECK(stat(*b, "memory.bvf.bytes_read") == misses * 16);
    CHECK(stat(*b, "cache.bvf.misses") == misses);
    CHECK(hits > 10 * misses);  // a 16 x 16 map of 512 bytes fits: misses are the first touches
    CHECK(misses == 512 / 16);
    CHECK(stat(*a, "cache.hits") == 0);
    CHECK(a->image() == b->image());
}

TEST_CASE("the same frame twice gives the same statistics", "[frame][determinism]") {
    const scene_data quad = test::full_screen_quad({64, 64, true, true, 0.3});
    pipeline_config c = test::small_config();
    c.cache = {1024, 32, 4};
    c.frame.texture.sampling = sampling_mode::bilinear;
    auto a = make("first", quad, c), b = make("second", quad, c);
    simulate();
    std::vector<std::string> paths;
    a->stats().walk([&](const std::string& path, const stat_group::entry&) { paths.push_back(path); });
    REQUIRE(paths.size() > 50);
    for (const std::string& path : paths) {
        INFO(path);
        CHECK(a->stats().value(path).as_double() == b->stats().value(path).as_double());
    }
    CHECK(a->image() == b->image());
}
