// Each module on its own, driven through its socket by a small harness: the delay it returns
// equals its configured latency (plus what its items and bytes occupy), and its counters count
// what it did.
#include "harness.h"
#include "test_scenes.h"
#include "tlm/bump_vector_fetch.h"
#include "tlm/illumination_unit.h"
#include "tlm/memory.h"
#include "tlm/vector_rotation_unit.h"
#include "model/render/shading.h"

#include <systemc>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>
#undef CHECK
#include <catch2/catch.hpp>

using namespace bumpsim;
using sc_core::sc_time;
using sc_core::SC_NS;

namespace {

const clock_domain clock200(200.0);  // 5 ns per cycle

cycle_count cycles_of(const sc_time& t) { return t.value() / clock200.period().value(); }

// n fragments with varied vectors, object 0.
void fill_batch(fragment_batch& b, int n, bool specular = true) {
    b.fragments.clear();
    for (int i = 0; i < n; ++i) {
        fragment f;
        f.x = static_cast<uint16_t>(i);
        f.y = 3;
        f.u = (i + 0.5) / 16.0;
        f.v = 0.3;
        f.n = {0.1 * i, 0.4 + 0.02 * i};
        f.specular = specular;
        f.l[0] = {1.0 + 0.05 * i, 0.7};
        f.h[0] = {0.8, 0.3 + 0.01 * i};
        f.l_ref[0] = {0.2 * i, 0.5};
        f.h_ref[0] = {0.1, 0.2};
        b.fragments.push_back(f);
    }
}

}  // namespace

TEST_CASE("memory: an idle memory returns its latency plus the transfer and real bytes", "[module][memory]") {
    test::harness h("h");
    memory mem("mem", clock200, {7, 4}, 4096);
    h.out.bind(mem.in);
    std::vector<cycle_count> extra;
    std::vector<uint8_t> back(16);
    h.body = [&](test::harness&) {
        memory_port port;
        std::vector<uint8_t> data(16);
        for (int i = 0; i < 16; ++i) data[i] = static_cast<uint8_t>(i * 11);
        // idle: 16 bytes at 4 bytes/cycle = 4 cycles, + latency 7
        extra.push_back(port.write(h.out, clock200, 100, data.data(), 16, 10) - 10);
        // issued at cycle 1000 (idle again): 3 bytes -> 1 cycle + 7
        extra.push_back(port.read(h.out, clock200, 100, back.data(), 3, 1000) - 1000);
        // two back-to-back at cycle 2000: the second waits for the first's 8 bytes (2 cycles)
        extra.push_back(port.read(h.out, clock200, 100, back.data(), 8, 2000) - 2000);
        extra.push_back(port.read(h.out, clock200, 108, back.data() + 8, 8, 2000) - 2000);
    };
    sc_core::sc_start();
    REQUIRE(h.ran);
    CHECK(extra == std::vector<cycle_count>{4 + 7, 1 + 7, 2 + 7, 4 + 7});
    for (int i = 0; i < 16; ++i) CHECK(back[i] == static_cast<uint8_t>(i * 11));
    CHECK(mem.bytes_written() == 16);
    CHECK(mem.bytes_read() == 3 + 8 + 8);
    CHECK(mem.reads() == 3);
    CHECK(mem.writes() == 1);
}

TEST_CASE("memory: an access beyond its end is an address error", "[module][memory]") {
    test::harness h("h");
    memory mem("mem", clock200, {1, 1}, 64);
    h.out.bind(mem.in);
    tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
    h.body = [&](test::harness& self) {
        uint8_t buf[8];
        tlm::tlm_generic_payload p;
        p.set_command(tlm::TLM_READ_COMMAND);
        p.set_address(60);
        p.set_data_ptr(buf);
        p.set_data_length(8);
        p.set_streaming_width(8);
        self.send(p, sc_core::SC_ZERO_TIME);
        status = p.get_response_status();
    };
    sc_core::sc_start();
    CHECK(status == tlm::TLM_ADDRESS_ERROR_RESPONSE);
    CHECK(mem.bytes_read() == 0);
}

namespace {

// One VRU between a harness and a sink (several of them can share one simulation).
struct vru_rig {
    bool specular_;
    test::batch_harness h;
    test::batch_sink sink;
    vector_rotation_unit vru;
    sc_time returned;
    vru_rig(const char* name, bool specular, const unit_timing& timing)
        : specular_(specular), h((std::string(name) + "_h").c_str()),
          sink((std::string(name) + "_sink").c_str()),
          vru(name, clock200, timing, 2, "paper", numeric_config{}) {
        h.out.bind(vru.in);
        vru.out.bind(sink.in);
        h.body = [this](test::batch_harness& self) {
            batch_pool pool;
            tlm::tlm_generic_payload& p = pool.acquire();
            fill_batch(batch_of(p), 10, specular_);
            returned = self.send(p, clock200.duration(100));
            p.release();
        };
    }
};

}  // namespace

TEST_CASE("vru: delay = items x interval / lanes + latency + hop: counts rotations and table reads", "[module][vru]") {
    const unit_timing timing{12, 3, 2};
    vru_rig with_h("vru_h", true, timing), without_h("vru_no_h", false, timing);
    sc_core::sc_start();
    for (vru_rig* r : {&with_h, &without_h}) {
        const bool specular = r == &with_h;
        INFO("specular " << specular);
        REQUIRE(r->sink.fragments.size() == 10);
        const cycle_count items = specular ? 20 : 10;
        const cycle_count leave = 100 + items * 3 / 2 + 12;
        CHECK(cycles_of(r->sink.arrivals.at(0)) == leave + 2);  // + the hop
        CHECK(cycles_of(r->returned) == 100);  // accepted on arrival (unbounded input FIFO)
        CHECK(r->vru.light_rotations() == 10);
        CHECK(r->vru.half_rotations() == (specular ? 10u : 0u));
        CHECK(r->vru.stage().busy_cycles() == Approx(items * 3 / 2.0));
        // the paper's rotation reads 9 table entries per vector (docs/numeric_core.md; the paper's section 5.1)
        CHECK(r->vru.algorithm().counts().table_accesses() == items * 9);
        CHECK(r->vru.algorithm().counts().multiplies == items * 3);
        // what it computed is what the algorithm computes
        auto reference = make_rotation("paper", numeric_config{});
        const fragment& f = r->sink.fragments[4];
        const polar l_ref = reference->rotate(f.l[0], f.n);
        CHECK(f.l_ref[0].phi == l_ref.phi);
        CHECK(f.l_ref[0].theta == l_ref.theta);
    }
}

TEST_CASE("iu: delay = fragments x interval / lanes + latency + the framebuffer write", "[module][iu]") {
    test::batch_harness h("h");
    memory fb("fb", clock200, {10, 8}, 64 * 64 * 4);
    const unit_timing timing{8, 2, 1};
    scene_data scene;
    scene.width = 64;
    scene.objects.resize(1);
    const phong_params phong = scene.objects[0].phong;
    illumination_unit iu("iu", clock200, timing, scene, shading_options{});
    h.out.bind(iu.in);
    iu.mem.bind(fb.in);
    sc_time returned;
    cycle_count completed = 0;
    h.body = [&](test::batch_harness& self) {
        batch_pool pool;
        tlm::tlm_generic_payload& p = pool.acquire();
        fill_batch(batch_of(p), 6);  // one run of 6 pixels on row 3
        returned = self.send(p, clock200.duration(50));
        completed = batch_of(p).completed;
        p.release();
    };
    sc_core::sc_start();
    // 6 fragments x 2 cycles + latency 8, then 24 bytes at 8 bytes/cycle (3) + latency 10
    CHECK(completed == 50 + 12 + 8 + 3 + 10);
    CHECK(cycles_of(returned) == 50);  // the delay returned: when the IU accepted the batch
    CHECK(fb.bytes_written() == 6 * 4);
    CHECK(fb.writes() == 1);
    CHECK(iu.fragments() == 6);
    // 6 cos + diffuse + specular per shade with H (docs/numeric_core.md; the paper's section 5.2)
    CHECK(iu.algorithms().counts().table_accesses() == 6 * 8);
    const uint8_t* px = &fb.contents()[(3 * 64 + 2) * 4];
    auto reference = make_illumination("paper", numeric_config{}, phong);
    fragment f;
    f.l_ref[0] = {0.4, 0.5};
    f.h_ref[0] = {0.1, 0.2};
    const shade_result r = reference->shade(f.l_ref[0], &f.h_ref[0], polar{});
    CHECK(int(px[0]) == to_8bit(r.intensity));
}

namespace {

// One BVF with its two memories between a harness and a sink.
struct bvf_rig {
    test::batch_harness h;
    test::batch_sink sink;
    encoded_texture map;
    memory mem, tex;
    bump_vector_fetch bvf;
    sc_time returned_bumped, returned_plain;

    static std::vector<scene_object> objects(const scene_data& scene) {
        std::vector<scene_object> o = scene.objects;
        o.push_back({"plain", -1, -1, {10, 20, 30, 255}, phong_params{}});  // object 1: no maps
        return o;
    }
    static mapped_texture mapped(encoded_texture t) {
        t.bytes.clear();
        return {t, 0};
    }
    bvf_rig(const std::string& name, const scene_data& scene, const texture_options& topt)
        : h((name + "_h").c_str()),
          sink((name + "_sink").c_str()),
          map(encode_normal_map(scene.bump_maps[0], topt)),
          mem((name + "_mem").c_str(), clock200, {20, 4}, 4096),
          tex((name + "_tex").c_str(), clock200, {20, 4}, 4096),
          bvf(name.c_str(), clock200, {2, 1, 1}, 1, topt, cache_config{}, objects(scene),
              {mapped(map)}, {}) {
        std::copy(map.bytes.begin(), map.bytes.end(), mem.contents().begin());
        h.out.bind(bvf.in);
        bvf.out.bind(sink.in);
        bvf.mem.bind(mem.in);
        bvf.tex_mem.bind(tex.in);
        h.body = [this](test::batch_harness& self) {
            batch_pool pool;
            tlm::tlm_generic_payload& p = pool.acquire();
            fill_batch(batch_of(p), 1);
            returned_bumped = self.send(p, clock200.duration(100));
            fill_batch(batch_of(p), 4);
            for (fragment& f : batch_of(p).fragments) f.object = 1;
            returned_plain = self.send(p, clock200.duration(1000));
            p.release();
        };
    }
};

}  // namespace

TEST_CASE("bvf: texel reads through the memory socket: no reads for an object without a bump map", "[module][bvf]") {
    const scene_data scene = test::full_screen_quad();
    texture_options nearest, bilinear;
    bilinear.sampling = sampling_mode::bilinear;
    bvf_rig n("bvf_nearest", scene, nearest), b("bvf_bilinear", scene, bilinear);
    sc_core::sc_start();
    for (bvf_rig* r : {&n, &b}) {
        const sampling_mode mode = r == &n ? sampling_mode::nearest : sampling_mode::bilinear;
        INFO(sampling_mode_name(mode));
        const int taps = mode == sampling_mode::bilinear ? 4 : 1;
        CHECK(r->mem.bytes_read() == static_cast<uint64_t>(taps) * r->map.texel_bytes);
        CHECK(r->mem.reads() == static_cast<uint64_t>(taps));
        CHECK(r->bvf.bump_samples() == 1);
        // one fragment: 1 cycle in the stage; its taps are issued at cycle 100 and are in after
        // taps x 2 bytes at 4 bytes/cycle + the memory's latency 20; then the unit's latency 2
        // and the hop 1
        const cycle_count data = 100 + (taps * 2 + 3) / 4 + 20;
        REQUIRE(r->sink.arrivals.size() == 2);
        CHECK(cycles_of(r->sink.arrivals[0]) == std::max<cycle_count>(101, data) + 2 + 1);
        // object 1 has no bump map: no item, no read; the unit's latency and the hop only
        CHECK(cycles_of(r->sink.arrivals[1]) == 1000 + 2 + 1);
        // the delays returned: when the BVF accepted each batch (unbounded input FIFO: on arrival)
        CHECK(cycles_of(r->returned_bumped) == 100);
        CHECK(cycles_of(r->returned_plain) == 1000);
        CHECK(r->bvf.stage().items() == 1);
        REQUIRE(r->sink.fragments.size() == 5);
        const polar expect = sample_normal(r->map, 0.5 / 16, 0.3, mode);
        CHECK(r->sink.fragments[0].n_perturbed.phi == expect.phi);
        CHECK(r->sink.fragments[0].n_perturbed.theta == expect.theta);
        CHECK(r->sink.fragments[2].n_perturbed.theta == 0.0);
        CHECK(int(r->sink.fragments[2].base_color[2]) == 30);
    }
}

TEST_CASE("texture decode: a polar texel's vector is its encoding's decode of its codes, every code", "[module][layout]") {
    const normal_map one{"n", 1, 1, {polar{0.3, 1.1}}};
    for (const auto& [phi_bits, theta_bits] : std::vector<std::pair<int, int>>{{8, 8}, {6, 10}, {3, 5}, {9, 7}, {12, 12}}) {
        texture_options o;
        o.phi_bits = phi_bits;
        o.theta_bits = theta_bits;
        const encoded_texture t = encode_normal_map(one, o);
        const uint32_t phi_step = phi_bits > 8 ? 7 : 1, theta_step = theta_bits > 8 ? 5 : 1;  // about 2^16 codes each
        for (uint32_t phi = 0; phi < (1u << phi_bits); phi += phi_step)
            for (uint32_t theta = 0; theta < (1u << theta_bits); theta += theta_step) {
                const uint64_t raw = phi | (uint64_t{theta} << phi_bits);
                uint8_t bytes[8] = {};
                for (int i = 0; i < t.texel_bytes; ++i) bytes[i] = static_cast<uint8_t>(raw >> (8 * i));
                const polar got = decode_normal(t, bytes), want = t.encoding.decode({phi, theta});
                REQUIRE(got.phi == want.phi);
                REQUIRE(got.theta == want.theta);
            }
    }
}

TEST_CASE("modulate: a grey's one product is what each channel's own gives", "[module][shading]") {
    // The general form: every channel its own product, round(clamp(I * c / 255) * 255).
    const auto per_channel = [](const rgba8& color, double intensity) {
        rgba8 out = color;
        for (int c = 0; c < 3; ++c) out[c] = static_cast<uint8_t>(to_8bit(intensity * (color[c] / 255.0)));
        return out;
    };
    std::vector<double> intensities = {0.0, -0.0, -0.5, 1.0, 1.5, 1.0 / 255, 0.5 / 255, 254.5 / 255,
                                       std::nan(""), std::numeric_limits<double>::infinity()};
    for (int i = 0; i <= 4096; ++i) intensities.push_back(i / 4000.0);
    for (const double intensity : intensities) {
        for (int c = 0; c < 256; ++c) {
            const uint8_t g = static_cast<uint8_t>(c);
            const rgba8 grey{g, g, g, 77}, other{g, static_cast<uint8_t>(255 - c), static_cast<uint8_t>(c / 2), 9};
            REQUIRE(modulate(grey, intensity) == per_channel(grey, intensity));
            REQUIRE(modulate(other, intensity) == per_channel(other, intensity));
        }
    }
    CHECK(modulate({255, 255, 255, 255}, 0.5)[1] == 128);
}

TEST_CASE("texel cache: hits misses and LRU eviction", "[module][cache]") {
    texel_cache c({2 * 2 * 16, 16, 2});  // 2 sets x 2 ways x 16-byte lines
    CHECK_FALSE(c.lookup(0).hit);    // set 0
    CHECK(c.lookup(4).hit);          // same line
    CHECK_FALSE(c.lookup(32).hit);   // set 0, second way
    CHECK(c.lookup(0).hit);          // line 0 is now the most recent
    CHECK_FALSE(c.lookup(64).hit);   // set 0: evicts line 32 (least recent)
    CHECK(c.lookup(0).hit);
    CHECK_FALSE(c.lookup(32).hit);
    CHECK_FALSE(c.lookup(16).hit);   // set 1
    CHECK(c.hits() == 3);
    CHECK(c.misses() == 5);
    CHECK(cache_config{100, 16, 2}.check() != "");
    CHECK(cache_config{96, 12, 2}.check() != "");
}

TEST_CASE("texel layouts: every texel has its own address inside the map", "[module][layout]") {
    for (texel_layout layout : {texel_layout::linear, texel_layout::tiled, texel_layout::morton}) {
        const texel_addressing a(layout, 24, 16, 4);
        std::vector<bool> used(a.texel_count(), false);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 24; ++x) {
                const uint64_t i = a.index(x, y);
                REQUIRE(i < a.texel_count());
                CHECK_FALSE(used[i]);
                used[i] = true;
            }
    }
    CHECK(texel_addressing(texel_layout::morton, 4, 4, 1).index(1, 1) == 3);
    CHECK(texel_addressing(texel_layout::tiled, 8, 8, 4).index(4, 0) == 16);
}

TEST_CASE("texture sampling: the repeat by truncation (u in (0, 2^31)) names floor's texels and weights", "[module][layout]") {
    const int w = 7, h = 5;
    // floor's texel index and 8-bit weight along one axis of n texels (the definition)
    const auto expect = [](double u, int n, int& nearest, int& first, uint32_t& weight) {
        const double f = u - std::floor(u);
        nearest = std::min(n - 1, static_cast<int>(f * n));
        const double p = f * n - 0.5, p0 = std::floor(p);
        first = (static_cast<int>(p0) % n + n) % n;
        weight = static_cast<uint32_t>(std::floor((p - p0) * 256.0 + 0.5));
    };
    for (const double u : {5e-324, 1e-17, 0.5 / w, 1.0 / w, 0.999999999, std::nextafter(1.0, 0.0), 1.0, 1.5, 3.0, 1e9 + 0.25,
                           std::nextafter(2147483648.0, 0.0), 2147483648.0, 2147483648.5, 1e15 + 0.5, 0.0, -0.0, -1e-17,
                           -0.5, -3.25}) {
        INFO("u = v = " << u);
        int nx, ny, x0, y0;
        uint32_t wx, wy;
        expect(u, w, nx, x0, wx);
        expect(u, h, ny, y0, wy);
        const sample_taps nearest = taps_for(w, h, u, u, sampling_mode::nearest);
        CHECK(nearest.x[0] == nx);
        CHECK(nearest.y[0] == ny);
        const sample_taps bilinear = taps_for(w, h, u, u, sampling_mode::bilinear);
        CHECK(bilinear.x[0] == x0);
        CHECK(bilinear.y[0] == y0);
        CHECK(bilinear.weight[0] == (256 - wx) * (256 - wy));
        CHECK(bilinear.weight[3] == wx * wy);
    }
}

TEST_CASE("texture sampling: nearest reads the one texel taps_for names, as the filters would", "[module][layout]") {
    // A 6 x 5 map (not a power of two) with a different vector and color in every texel.
    normal_map normals{"n", 6, 5, {}};
    color_map colors{"c", 6, 5, {}};
    for (int i = 0; i < 30; ++i) {
        normals.texels.push_back({0.2 * i, 0.1 * (i % 29)});
        colors.texels.push_back({static_cast<uint8_t>(8 * i), static_cast<uint8_t>(255 - 8 * i), static_cast<uint8_t>(i), 200});
    }
    for (texel_format format : {texel_format::polar, texel_format::cartesian})
        for (texel_layout layout : {texel_layout::linear, texel_layout::tiled, texel_layout::morton}) {
            texture_options o;
            o.normal_format = format;
            o.layout = layout;
            const encoded_texture n = encode_normal_map(normals, o), c = encode_color_map(colors, o);
            for (const double u : {-1.7, -0.01, 0.0, 0.16, 0.5, 0.99, 3.4})
                for (const double v : {-0.3, 0.0, 0.21, 0.999, 7.25}) {
                    const sample_taps taps = taps_for(6, 5, u, v, sampling_mode::nearest);
                    REQUIRE(taps.count == 1);
                    const uint8_t* nt = &n.bytes[n.offset(taps.x[0], taps.y[0])];
                    const uint8_t* ct = &c.bytes[c.offset(taps.x[0], taps.y[0])];
                    const polar expect = filter_normal(n, &nt, taps);
                    const polar got = sample_normal(n, u, v, sampling_mode::nearest);
                    CHECK(got.phi == expect.phi);
                    CHECK(got.theta == expect.theta);
                    CHECK(sample_color(c, u, v, sampling_mode::nearest) == filter_color(&ct, taps));
                    // the texel itself: the one under (u, v) in the repeated map
                    const int x = static_cast<int>((u - std::floor(u)) * 6), y = static_cast<int>((v - std::floor(v)) * 5);
                    CHECK(sample_color(c, u, v, sampling_mode::nearest) == colors.texels[static_cast<size_t>(y) * 6 + x]);
                }
        }
}
