// Work a scene does not need is skipped, and the skip changes no number it should not change:
// an object without a bump map is neither fetched nor rotated (the IU takes N.L and N.H from
// the unrotated angles, model/render/shading.h); a triangle wholly behind what a block holds is
// not depth-tested per sample (raster.hierarchical_depth), and nothing after the test changes;
// the ROM tables no unit reads are not built (tables/table_set.h), and the memories start with
// their contents without a fill before them; u, v and the twist are interpolated only where a
// map reads them or a fragment file takes them (raster_options::every_field); a triangle that
// covers no sample gets no attribute setup, and the fragments are those of the mesh without it.
#include "pipeline_stat.h"
#include "test_scenes.h"
#include "model/render/fragment_source.h"
#include "model/render/reference_loop.h"
#include "tlm/pipeline.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

using namespace bumpsim;

namespace {

using test::stat;

// The quad with a bump map all of whose texels are (0, 0): N' = N everywhere, the same surface
// as the quad without a map, but fetched and rotated.
scene_data flat_bumped_quad(const test::quad_options& o) {
    scene_data s = test::full_screen_quad(o);
    for (polar& t : s.bump_maps.at(0).texels) t = polar{};
    return s;
}

struct image_difference {
    int max_levels = 0;
    size_t pixels = 0;  // pixels that differ at all
};

image_difference difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    REQUIRE(a.size() == b.size());
    image_difference d;
    for (size_t i = 0; i < a.size(); i += 4) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(a[i + c] - b[i + c]));
        d.max_levels = std::max(d.max_levels, m);
        d.pixels += m > 0 ? 1 : 0;
    }
    return d;
}

const char* const op_kinds[] = {"multiplies", "adds", "divides", "square_roots", "table_accesses"};

}  // namespace

TEST_CASE("an object without a bump map is not rotated and the IU work is counted the same", "[frame][skip]") {
    const test::quad_options o{64, 64, false, false, 0.3, 2};
    const scene_data none = test::full_screen_quad(o), flat = flat_bumped_quad({64, 64, true, false, 0.3, 2});
    const pipeline_config c = test::small_config();
    auto p_none = std::make_unique<pipeline>("none", none, c);
    auto p_flat = std::make_unique<pipeline>("flat", flat, c);
    pipeline_config ahead = c;  // shaded ahead by host threads: the units only count
    ahead.threads = 2;
    auto p_ahead = std::make_unique<pipeline>("ahead", none, ahead);
    simulate();
    REQUIRE(p_none->finished());
    REQUIRE(p_flat->finished());
    const uint64_t f = 64 * 64;
    // nothing fetched, nothing rotated, every fragment passed by
    CHECK(stat(*p_none, "units.vru.fragments_unrotated") == f);
    CHECK(stat(*p_none, "units.vru.items") == 0);
    CHECK(stat(*p_none, "units.vru.light_rotations") == 0);
    CHECK(stat(*p_none, "units.vru.half_rotations") == 0);
    CHECK(stat(*p_none, "memory.bvf.bytes_read") == 0);
    for (const char* k : op_kinds) CHECK(stat(*p_none, std::string("ops.vru.") + k) == 0);
    // the flat map: every fragment fetched and rotated (2 lights x L and H)
    CHECK(stat(*p_flat, "units.vru.fragments_unrotated") == 0);
    CHECK(stat(*p_flat, "units.vru.items") == 4 * f);
    CHECK(stat(*p_flat, "memory.bvf.bytes_read") == 2 * f);
    // the IU does the same work either way: the same shade path per light, the same tables read
    for (const char* k : op_kinds)
        CHECK(stat(*p_none, std::string("ops.iu.") + k) == stat(*p_flat, std::string("ops.iu.") + k));
    CHECK(stat(*p_none, "tables.diffuse.accesses") == stat(*p_flat, "tables.diffuse.accesses"));
    CHECK(stat(*p_none, "tables.specular.accesses") == stat(*p_flat, "tables.specular.accesses"));
    CHECK(stat(*p_none, "tables.diffuse.accesses") == 2 * f);
    for (const char* s : {"fragments.generated", "fragments.shaded", "units.iu.fragments", "units.iu.pixels_written",
                          "memory.framebuffer.bytes_written", "memory.depth.bytes_read", "memory.depth.bytes_written"})
        CHECK(stat(*p_none, s) == stat(*p_flat, s));
    // the VRU was the bottleneck (4 rotations per fragment on 2 lanes): the frame is shorter
    CHECK(p_none->frame_cycles() < p_flat->frame_cycles());
    // the same pixels as the plain loop, and the same image and counts when shaded ahead
    CHECK(p_none->image() == render_reference(none, c.frame).rgba);
    REQUIRE(p_ahead->finished());
    CHECK(p_ahead->image() == p_none->image());
    for (const char* s : {"units.vru.fragments_unrotated", "units.vru.items", "units.vru.light_rotations"})
        CHECK(stat(*p_ahead, s) == stat(*p_none, s));
    for (const char* k : op_kinds) {
        CHECK(stat(*p_ahead, std::string("ops.vru.") + k) == stat(*p_none, std::string("ops.vru.") + k));
        CHECK(stat(*p_ahead, std::string("ops.iu.") + k) == stat(*p_none, std::string("ops.iu.") + k));
    }
    CHECK(p_ahead->frame_cycles() == p_none->frame_cycles());
}

TEST_CASE("the tables no unit reads are not built, and the frame is the same as with every table built", "[frame][skip]") {
    // ks = 0 and no bump map: the VRU rotates nothing and the IU reads no specular table
    const scene_data plain = test::full_screen_quad({64, 64, false, false, 0.0, 1});
    const scene_data bumped = test::full_screen_quad({64, 64, true, false, 0.3, 1});
    const pipeline_config c = test::small_config();
    auto p_plain = std::make_unique<pipeline>("plain", plain, c);
    auto p_bumped = std::make_unique<pipeline>("bumped", bumped, c);
    // the memories hold their images from the start: the cleared framebuffer, the maps, the
    // depth buffer's far plane
    CHECK(p_plain->memory.framebuffer.contents() == cleared_framebuffer(plain));
    CHECK(p_bumped->memory.framebuffer.contents() == cleared_framebuffer(bumped));
    CHECK(p_bumped->memory.bvf.contents().size() >= 16 * 16);
    CHECK(std::all_of(p_plain->memory.depth.contents().begin(), p_plain->memory.depth.contents().end(),
                      [](uint8_t b) { return b == 0xff; }));
    simulate();
    REQUIRE(p_plain->finished());
    REQUIRE(p_bumped->finished());
    const table_set& vru_plain = p_plain->vru.algorithm().tables();
    const table_set& vru_bumped = p_bumped->vru.algorithm().tables();
    const table_set& iu_plain = p_plain->iu.algorithms().material(0).tables();
    const table_set& iu_bumped = p_bumped->iu.algorithms().material(0).tables();
    for (int t = 0; t < table_count; ++t) {
        const table_id id = static_cast<table_id>(t);
        INFO(table_name(id));
        CHECK_FALSE(vru_plain.built(id));  // nothing rotated
        // a table is built exactly when the frame read it
        const uint64_t read = p_bumped->vru.algorithm().counts().table_reads[t];
        CHECK(vru_bumped.built(id) == (read > 0));
        CHECK(iu_plain.built(id) == (id == table_id::cos || id == table_id::diffuse));
        CHECK(iu_bumped.built(id) == (id == table_id::cos || id == table_id::diffuse || id == table_id::specular));
    }
    CHECK(vru_bumped.built(table_id::sin));
    // the same pixels as the plain loop, whose algorithms are built the same way; and the
    // report's tables (their accesses) read the counts, not the tables
    CHECK(p_plain->image() == render_reference(plain, c.frame).rgba);
    CHECK(p_bumped->image() == render_reference(bumped, c.frame).rgba);
    CHECK(stat(*p_plain, "tables.specular.accesses") == 0);
    CHECK(stat(*p_plain, "tables.sin.accesses") == 0);
    CHECK(stat(*p_plain, "tables.diffuse.accesses") == 64 * 64);
    CHECK(stat(*p_bumped, "tables.specular.accesses") == 64 * 64);
}

namespace {

// Every fragment the raster core yields for `s`, block by block (each block's depth cleared:
// the quad's blocks do not overlap).
std::vector<fragment> core_fragments(const scene_data& s, const raster_options& options) {
    raster_core_source source(s, options);
    std::vector<uint32_t> words(static_cast<size_t>(options.block_width) * options.block_height);
    std::vector<fragment> all;
    int b = 0;
    raster_block blk;
    while (source.next_block(b, blk)) {
        std::fill(words.begin(), words.end(), depth_clear);
        (void)source.process_block(b, words.data(), all);
    }
    return all;
}

// The full-screen quad cut into n x n quads (2 n^2 triangles), every vertex attribute
// interpolated bilinearly from the quad's four corners (unit vectors renormalised).
scene_data dense_quad(int n, const test::quad_options& o) {
    scene_data s = test::full_screen_quad(o);
    const std::vector<scene_vertex> c = s.vertices;  // corners (-1,-1), (1,-1), (1,1), (-1,1)
    const auto mix = [](const auto& a, const auto& b, double t) { return a + (b - a) * t; };
    const auto unit = [](const glm::dvec3& v) { return glm::normalize(v); };
    s.vertices.clear();
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double a = double(i) / n, b = double(j) / n;
            const auto at = [&](auto field) { return mix(mix(field(c[0]), field(c[1]), a), mix(field(c[3]), field(c[2]), a), b); };
            scene_vertex v = c[0];
            v.clip = at([](const scene_vertex& x) { return x.clip; });
            v.uv = at([](const scene_vertex& x) { return x.uv; });
            v.normal = unit(at([](const scene_vertex& x) { return x.normal; }));
            for (int k = 0; k < max_lights; ++k) {
                v.light[k] = unit(at([k](const scene_vertex& x) { return x.light[k]; }));
                v.half[k] = unit(at([k](const scene_vertex& x) { return x.half[k]; }));
            }
            s.vertices.push_back(v);
        }
    s.triangles.clear();
    const auto index = [n](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            s.triangles.push_back({{index(i, j), index(i + 1, j), index(i + 1, j + 1)}, 0});
            s.triangles.push_back({{index(i, j), index(i + 1, j + 1), index(i, j + 1)}, 0});
        }
    return s;
}

}  // namespace

TEST_CASE("a triangle that covers no sample gets no attributes, and the fragments are the same without it", "[frame][skip]") {
    // 48 x 48 quads on a 32 x 32 frame: a triangle is about a tenth of a pixel, most cover no sample.
    const scene_data dense = dense_quad(48, {32, 32, true, false, 0.3, 2});
    raster_options options = test::small_config().frame.raster;
    options.every_field = true;  // u, v and the twist compared too
    const raster_core core(dense, options);
    REQUIRE(core.triangles_set_up() == dense.triangles.size());
    // Which triangles cover a sample, found apart: each rasterized alone.
    scene_data covering = dense;
    covering.triangles.clear();
    for (const scene_triangle& t : dense.triangles) {
        scene_data alone = dense;
        alone.triangles = {t};
        if (!core_fragments(alone, options).empty()) covering.triangles.push_back(t);
    }
    CHECK(core.triangles_with_attributes() == covering.triangles.size());
    CHECK(covering.triangles.size() < dense.triangles.size() / 2);  // the skip is exercised
    CHECK(covering.triangles.size() > 0);
    const std::vector<fragment> all = core_fragments(dense, options), kept = core_fragments(covering, options);
    REQUIRE(all.size() == 32u * 32u);  // the mesh is watertight: every sample once
    REQUIRE(kept.size() == all.size());
    for (size_t i = 0; i < all.size(); ++i) {
        INFO("fragment " << i);
        CHECK(kept[i].x == all[i].x);
        CHECK(kept[i].y == all[i].y);
        CHECK(kept[i].depth == all[i].depth);
        CHECK(kept[i].u == all[i].u);
        CHECK(kept[i].v == all[i].v);
        CHECK(kept[i].twist == all[i].twist);
        CHECK(kept[i].n.phi == all[i].n.phi);
        CHECK(kept[i].n.theta == all[i].n.theta);
        for (int k = 0; k < 2; ++k) {
            CHECK(kept[i].l[k].phi == all[i].l[k].phi);
            CHECK(kept[i].l[k].theta == all[i].l[k].theta);
            CHECK(kept[i].h[k].phi == all[i].h[k].phi);
            CHECK(kept[i].h[k].theta == all[i].h[k].theta);
        }
    }
}

TEST_CASE("the depth pass skips the triangle-block pairs that cover no sample: every block shape gives the same fragments", "[frame][skip]") {
    // 24 x 24 quads on a 32 x 32 frame: most triangle-block pairs of a block touched by a
    // triangle's bounding box cover no sample of it.
    const scene_data dense = dense_quad(24, {32, 32, true, false, 0.3, 2});
    const auto sorted_fragments = [&](int bw, int bh, bool hierarchical) {
        raster_options options = test::small_config().frame.raster;
        options.every_field = true;
        options.block_width = bw;
        options.block_height = bh;
        options.hierarchical_depth = hierarchical;
        std::vector<fragment> all = core_fragments(dense, options);
        std::sort(all.begin(), all.end(), [](const fragment& a, const fragment& b) { return std::tie(a.y, a.x) < std::tie(b.y, b.x); });
        return all;
    };
    const std::vector<fragment> one = sorted_fragments(1, 1, false);
    REQUIRE(one.size() == 32u * 32u);  // watertight: every sample once
    for (const auto& [bw, bh] : {std::pair{2, 2}, std::pair{8, 1}, std::pair{4, 4}, std::pair{16, 16}, std::pair{32, 32}})
        for (const bool hierarchical : {false, true}) {
            INFO(bw << " x " << bh << (hierarchical ? ", hierarchical depth" : ""));
            const std::vector<fragment> got = sorted_fragments(bw, bh, hierarchical);
            REQUIRE(got.size() == one.size());
            for (size_t i = 0; i < got.size(); ++i) {
                CHECK(got[i].x == one[i].x);
                CHECK(got[i].y == one[i].y);
                CHECK(got[i].depth == one[i].depth);
                CHECK(got[i].u == one[i].u);
                CHECK(got[i].v == one[i].v);
                CHECK(got[i].twist == one[i].twist);
                CHECK(got[i].n.phi == one[i].n.phi);
                CHECK(got[i].n.theta == one[i].n.theta);
                CHECK(got[i].l[1].phi == one[i].l[1].phi);
                CHECK(got[i].h[1].theta == one[i].h[1].theta);
            }
        }
}

TEST_CASE("u, v and the twist are left out where nothing reads them, and the frame is the same", "[frame][skip]") {
    const scene_data none = test::full_screen_quad({64, 64, false, false, 0.3, 2});
    pipeline_config c = test::small_config();
    raster_options every = c.frame.raster, needed = c.frame.raster;
    every.every_field = true;
    needed.every_field = false;
    const std::vector<fragment> a = core_fragments(none, every), b = core_fragments(none, needed);
    REQUIRE(a.size() == 64u * 64u);
    REQUIRE(b.size() == a.size());
    size_t uv_nonzero = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        INFO("fragment " << i);
        // what the units read is the same
        CHECK(b[i].x == a[i].x);
        CHECK(b[i].y == a[i].y);
        CHECK(b[i].depth == a[i].depth);
        CHECK(b[i].n.phi == a[i].n.phi);
        CHECK(b[i].n.theta == a[i].n.theta);
        for (int k = 0; k < 2; ++k) {
            CHECK(b[i].l[k].phi == a[i].l[k].phi);
            CHECK(b[i].h[k].theta == a[i].h[k].theta);
        }
        // nothing reads u, v and the twist of an object without maps: left at 0
        CHECK(b[i].u == 0.0);
        CHECK(b[i].v == 0.0);
        CHECK(b[i].twist == 0.0);
        uv_nonzero += a[i].u != 0.0 || a[i].v != 0.0;
    }
    CHECK(uv_nonzero > a.size() / 2);  // the quad's texture coordinates vary over it
    // with a bump map they are interpolated either way
    const scene_data bumped = test::full_screen_quad({64, 64, true, false, 0.3, 2});
    const std::vector<fragment> ma = core_fragments(bumped, every), mb = core_fragments(bumped, needed);
    REQUIRE(ma.size() == mb.size());
    for (size_t i = 0; i < ma.size(); ++i) {
        CHECK(mb[i].u == ma[i].u);
        CHECK(mb[i].v == ma[i].v);
        CHECK(mb[i].twist == ma[i].twist);
    }
    // the same image and counts through the pipeline
    c.frame.raster.every_field = true;
    auto p_every = std::make_unique<pipeline>("every", none, c);
    c.frame.raster.every_field = false;
    auto p_needed = std::make_unique<pipeline>("needed", none, c);
    simulate();
    REQUIRE(p_every->finished());
    REQUIRE(p_needed->finished());
    CHECK(p_needed->image() == p_every->image());
    CHECK(p_needed->frame_cycles() == p_every->frame_cycles());
    for (const char* k : op_kinds) CHECK(stat(*p_needed, std::string("ops.") + k) == stat(*p_every, std::string("ops.") + k));
}

TEST_CASE("an object without a bump map looks as with a flat map where the rotation is exact", "[frame][skip]") {
    // Rotating by a zero bump is exact only where the rotation is: in double precision
    // (reference; exact-angular in float mode). Bit-accurate, the rotation's quantised tables
    // move some pixels by one level; the paper's rotation has its own error (README, the
    // paper's rotation), which the skip does not make.
    struct variant {
        const char* rotation;
        const char* illumination;
        bool float_mode;
    };
    const variant variants[] = {{"reference", "reference", true},
                                {"exact-angular", "paper", true},
                                {"exact-angular", "paper", false},
                                {"paper", "paper", false}};
    const scene_data none = test::full_screen_quad({64, 64, false, false, 0.3, 2});
    const scene_data flat = flat_bumped_quad({64, 64, true, false, 0.3, 2});
    std::vector<std::unique_ptr<pipeline>> unbumped, flat_bumped;
    for (const variant& v : variants) {
        pipeline_config c = test::small_config();
        c.frame.shading.rotation = v.rotation;
        c.frame.shading.illumination = v.illumination;
        c.frame.shading.numeric.float_mode = v.float_mode;
        const std::string n = std::to_string(unbumped.size());
        unbumped.push_back(std::make_unique<pipeline>(("none" + n).c_str(), none, c));
        flat_bumped.push_back(std::make_unique<pipeline>(("flat" + n).c_str(), flat, c));
    }
    simulate();
    CHECK(difference(unbumped[0]->image(), flat_bumped[0]->image()).pixels == 0);
    CHECK(difference(unbumped[1]->image(), flat_bumped[1]->image()).pixels == 0);
    const image_difference bits = difference(unbumped[2]->image(), flat_bumped[2]->image());
    CHECK(bits.max_levels <= 1);
    CHECK(bits.pixels < 64 * 64 / 10);
    // nothing rotated: the rotation algorithm makes no difference to the image
    CHECK(difference(unbumped[3]->image(), unbumped[2]->image()).pixels == 0);
    CHECK(difference(unbumped[3]->image(), flat_bumped[3]->image()).max_levels > 1);
}

// ---- the hierarchical depth test (raster.hierarchical_depth) ----

namespace {

// Whatever the hierarchical depth test must not change: the image, the depth words written, and
// every count after the depth test.
const char* const downstream_stats[] = {
    "fragments.shaded", "fragments.depth_updates", "fragments.bump_fetched", "fragments.l_interpolated",
    "fragments.h_interpolated", "units.bvf.items", "units.vru.items", "units.iu.fragments",
    "units.iu.pixels_written", "units.raster.batches", "memory.bvf.bytes_read", "memory.depth.bytes_read",
    "memory.depth.bytes_written", "memory.framebuffer.bytes_written", "tables.diffuse.accesses",
    "tables.specular.accesses"};

void check_same_downstream(const pipeline& with, const pipeline& without) {
    CHECK(with.image() == without.image());
    for (const char* s : downstream_stats) {
        INFO(s);
        CHECK(stat(with, s) == stat(without, s));
    }
    for (const char* k : op_kinds) {
        CHECK(stat(with, std::string("ops.vru.") + k) == stat(without, std::string("ops.vru.") + k));
        CHECK(stat(with, std::string("ops.iu.") + k) == stat(without, std::string("ops.iu.") + k));
    }
}

// The samples the test skipped are the ones missing from the per-sample work, no more, no fewer.
void check_culled_samples_accounted(const pipeline& with, const pipeline& without) {
    const uint64_t culled = stat(with, "units.raster.fragments_culled");
    CHECK(stat(without, "fragments.generated") + stat(without, "fragments.depth_clipped") ==
          stat(with, "fragments.generated") + stat(with, "fragments.depth_clipped") + culled);
    CHECK(stat(without, "units.raster.items") == stat(with, "units.raster.items") + culled -
                                                      (stat(without, "fragments.depth_clipped") -
                                                       stat(with, "fragments.depth_clipped")));
    CHECK(with.frame_cycles() <= without.frame_cycles());
}

pipeline_config hierarchical(pipeline_config c) {
    c.frame.raster.hierarchical_depth = true;
    return c;
}

// Move the last `n` triangles (an occluder added last) to the front: drawn first.
void draw_last_first(scene_data& s, size_t n) {
    std::rotate(s.triangles.begin(), s.triangles.end() - static_cast<std::ptrdiff_t>(n), s.triangles.end());
}

}  // namespace

TEST_CASE("the hierarchical depth test skips a quad's blocks behind a nearer quad drawn first", "[frame][skip][hiz]") {
    // The occluder (depth 0.25) covers the left half, x < 32, and is drawn first; both triangles
    // of the full-screen quad behind it (depth 0.5) are binned to every block.
    scene_data s = test::full_screen_quad({64, 64, true, false, 0.3, 2});
    test::add_occluder(s);
    draw_last_first(s, 2);
    const pipeline_config c = test::small_config();
    auto off = std::make_unique<pipeline>("off", s, c);
    auto on = std::make_unique<pipeline>("on", s, hierarchical(c));
    pipeline_config ahead = hierarchical(c);  // rasterized and shaded ahead by host threads
    ahead.threads = 2;
    auto on_ahead = std::make_unique<pipeline>("on_ahead", s, ahead);
    simulate();
    REQUIRE(off->finished());
    REQUIRE(on->finished());
    REQUIRE(on_ahead->finished());
    // the 16 x 32 quads of the left half, each skipping both triangles behind, whose samples
    // there are the left half's 32 x 64 (besides, parts that cover no sample of a quad which an
    // equally deep neighbour fills may go: they save nothing)
    CHECK(stat(*on, "units.raster.tiles_culled") >= 2 * 16 * 32);
    CHECK(stat(*on, "units.raster.fragments_culled") == 32 * 64);
    CHECK(stat(*off, "fragments.generated") == 64 * 64 + 32 * 64);
    CHECK(stat(*on, "fragments.generated") == 64 * 64);
    CHECK(stat(*on, "units.raster.items") == 64 * 64);
    check_same_downstream(*on, *off);
    check_culled_samples_accounted(*on, *off);
    // shaded ahead: the same counts
    for (const char* k : {"units.raster.tiles_culled", "units.raster.fragments_culled", "fragments.generated"})
        CHECK(stat(*on_ahead, k) == stat(*on, k));
    CHECK(on_ahead->image() == on->image());
    CHECK(on_ahead->frame_cycles() == on->frame_cycles());
}

TEST_CASE("the hierarchical depth test skips no sample when the far quad is drawn first", "[frame][skip][hiz]") {
    // add_occluder's order: the far quad first, then the nearer one over it: every test needed.
    // (Parts that cover no sample of a quad which the other triangle of their quad, as deep,
    // fills may still be culled.)
    scene_data s = test::full_screen_quad({64, 64, true, false, 0.3, 2});
    test::add_occluder(s);
    const pipeline_config c = test::small_config();
    auto off = std::make_unique<pipeline>("off", s, c);
    auto on = std::make_unique<pipeline>("on", s, hierarchical(c));
    simulate();
    REQUIRE(on->finished());
    CHECK(stat(*on, "units.raster.fragments_culled") == 0);
    CHECK(stat(*on, "fragments.generated") == stat(*off, "fragments.generated"));
    CHECK(stat(*on, "units.raster.items") == stat(*off, "units.raster.items"));
    check_same_downstream(*on, *off);
    CHECK(on->frame_cycles() == off->frame_cycles());
}

TEST_CASE("the hierarchical depth test is conservative on slanted and crossing surfaces", "[frame][skip][hiz]") {
    // A near quad slanted in depth (0.15 .. 0.45) drawn first; behind it a triangle with edges at
    // odd angles (depth 0.7), wholly hidden; and a triangle that pierces the quad (depth 0.05 ..
    // 0.95), partly in front. Only wholly hidden parts may go; the image may not change.
    scene_data s = test::full_screen_quad({64, 64, true, false, 0.3, 1});
    for (scene_vertex& v : s.vertices) v.clip.z = -0.4 + 0.2 * v.clip.x + 0.1 * v.clip.y;
    auto add_triangle = [&s](const std::array<glm::dvec3, 3>& p) {
        const uint32_t base = static_cast<uint32_t>(s.vertices.size());
        for (const glm::dvec3& q : p) {
            scene_vertex v = s.vertices[0];
            v.clip = {q.x, q.y, q.z, 1.0};
            s.vertices.push_back(v);
        }
        s.triangles.push_back({{base, base + 1, base + 2}, 0});
    };
    add_triangle({glm::dvec3{-0.93, -0.71, 0.4}, {0.81, -0.97, 0.4}, {0.12, 0.88, 0.4}});
    add_triangle({glm::dvec3{-0.77, 0.93, -0.9}, {-0.85, -0.66, 0.0}, {0.97, 0.31, 0.9}});
    const pipeline_config c = test::small_config();  // 2 x 2 quads
    pipeline_config tiles = c;  // and 8 x 8 tiles
    tiles.frame.raster.block_width = tiles.frame.raster.block_height = 8;
    auto off = std::make_unique<pipeline>("off", s, c);
    auto on = std::make_unique<pipeline>("on", s, hierarchical(c));
    auto off8 = std::make_unique<pipeline>("off8", s, tiles);
    auto on8 = std::make_unique<pipeline>("on8", s, hierarchical(tiles));
    simulate();
    REQUIRE(on->finished());
    REQUIRE(on8->finished());
    for (const auto& [with, without] : {std::pair{on.get(), off.get()}, std::pair{on8.get(), off8.get()}}) {
        CHECK(stat(*with, "units.raster.tiles_culled") > 0);
        CHECK(stat(*with, "units.raster.fragments_culled") > 0);
        CHECK(stat(*with, "fragments.generated") < stat(*without, "fragments.generated"));
        check_same_downstream(*with, *without);
        check_culled_samples_accounted(*with, *without);
    }
    // the piercing triangle is in front somewhere: what it shows is not culled
    CHECK(stat(*on, "fragments.shaded") == 64 * 64);
    CHECK(stat(*on, "fragments.depth_updates") > 64 * 64);
}
