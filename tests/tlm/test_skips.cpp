// Work a scene does not need is skipped, and the skip changes no number it should not change:
// an object without a bump map is neither fetched nor rotated (the IU takes N.L and N.H from
// the unrotated angles, model/render/shading.h).
#include "pipeline_stat.h"
#include "test_scenes.h"
#include "model/render/reference_loop.h"
#include "tlm/pipeline.h"


#include <cstdlib>
#include <memory>
#include <string>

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
