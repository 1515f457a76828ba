// The light-map designs (iu.algorithm = imem, visa): their diffuse and specular maps live in
// memory.light_maps and every map read of the algorithm is a read of that memory, timed and
// counted in the bandwidth; the table designs have no such memory.
#include "pipeline_stat.h"
#include "test_scenes.h"
#include "model/errors.h"
#include "tlm/pipeline.h"


#include <memory>
#include <string>

using namespace bumpsim;

namespace {

using test::stat;

pipeline_config with_illumination(const std::string& illumination) {
    pipeline_config c = test::small_config();
    c.frame.shading.rotation = "exact-angular";
    c.frame.shading.illumination = illumination;
    return c;
}

}  // namespace

TEST_CASE("imem: every map read is a read of memory.light_maps, in the bandwidth; the image is unchanged",
          "[frame][light_maps]") {
    scene_data two_lights = test::full_screen_quad({64, 64, true, true, 0.3, 2});
    test::add_occluder(two_lights);
    two_lights.objects[1].phong.ks = 0.0;  // a matte occluder: a second material, no specular map read
    const pipeline_config c = with_illumination("imem");
    pipeline_config slow = c;
    slow.light_maps.latency = 400;
    auto p = std::make_unique<pipeline>("imem", two_lights, c);
    auto q = std::make_unique<pipeline>("imem_slow", two_lights, slow);
    auto paper = std::make_unique<pipeline>("paper", two_lights, test::small_config());
    simulate();
    REQUIRE(p->finished());
    REQUIRE(p->memory.light_maps);
    CHECK_FALSE(paper->memory.light_maps);
    CHECK_FALSE(paper->iu.map_mem);

    // one read per diffuse and per specular table access the algorithm counts, 2 bytes each
    const op_counts ops = p->iu.algorithms().counts();
    const uint64_t map_reads = ops.table_reads[static_cast<int>(table_id::diffuse)] +
                               ops.table_reads[static_cast<int>(table_id::specular)];
    CHECK(map_reads > 0);
    CHECK(stat(*p, "units.iu.light_map_reads") == map_reads);
    CHECK(stat(*p, "memory.light_maps.reads") == map_reads);
    const uint32_t entry_bytes = p->iu.algorithms().material(0).light_map_entry_bytes();
    CHECK(entry_bytes == 2);
    CHECK(stat(*p, "memory.light_maps.bytes_read") == map_reads * entry_bytes);
    uint64_t others = 0;
    for (const bumpsim::memory* m : {&p->memory.bvf, &p->memory.texture, &p->memory.framebuffer, &p->memory.depth})
        others += m->bytes_read() + m->bytes_written();
    CHECK(stat(*p, "bandwidth.total_bytes") == others + map_reads * entry_bytes);
    // two materials, two maps each, 2^20 entries of 2 bytes
    CHECK(p->memory.light_maps->contents().size() == 2u * 2u * light_map_entries * entry_bytes);

    // the maps' latency delays the frame, the image stays the plain loop's
    CHECK(q->frame_cycles() > p->frame_cycles());
    const reference_result ref = render_reference(two_lights, c.frame);
    CHECK(p->image() == ref.rgba);
    CHECK(q->image() == ref.rgba);
}

TEST_CASE("imem: the memory holds the codes the algorithm reads", "[light_maps]") {
    const pipeline_config c = with_illumination("imem");
    const scene_data quad = test::full_screen_quad();
    auto p = std::make_unique<pipeline>("imem", quad, c);
    const illumination_algorithm& a = p->iu.algorithms().material(0);
    const std::vector<uint8_t> image = p->iu.light_map_image();
    // shade a vector whose map entries are known, and read the entries' bytes back
    const polar n{0.4, 0.7}, l{1.1, 0.5}, h{0.9, 0.3};
    uint32_t entries[2];
    REQUIRE(a.light_map_reads(l, &h, n, entries) == 2);
    const auto ill = make_illumination("imem", c.frame.shading.numeric, quad.objects[0].phong);
    const shade_result r = ill->shade(l, &h, n);
    const table_set& t = a.tables();
    const uint64_t map_bytes = uint64_t{light_map_entries} * 2;
    for (int map = 0; map < 2; ++map) {
        const uint64_t at = map * map_bytes + uint64_t{entries[map]} * 2;
        const uint64_t code = image[at] | uint64_t{image[at + 1]} << 8;
        CHECK(code == a.light_map_code(map, entries[map]));
        const fixed_format& f = t[map == 0 ? table_id::diffuse : table_id::specular].entry_format();
        const double value = static_cast<double>(code) * f.lsb();  // unsigned entry codes
        CHECK(value == (map == 0 ? r.diffuse : r.specular));
    }
    CHECK(entries[0] != entries[1]);
}

TEST_CASE("a light-map design refuses the cycle-stepped reference, naming the keys", "[light_maps]") {
    pipeline_config c = with_illumination("imem");
    c.cycle_timing = true;
    const scene_data quad = test::full_screen_quad();
    try {
        pipeline p("imem", quad, c);
        FAIL("no error");
    } catch (const user_error& e) {
        const std::string m = e.what();
        CHECK(m.find("sim.timing") != std::string::npos);
        CHECK(m.find("imem") != std::string::npos);
    }
}
