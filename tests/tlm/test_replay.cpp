// Per-fragment CSV (the fragment tap), the fragment record and `bumpsim replay`: the CSV's
// values against the numeric core computed here directly; a replay against a full run, in one
// simulation and through the executable; files and keys a replay must refuse.
#include "model/render/fragment_source.h"
#include "model/render/reference_loop.h"
#include "test_scenes.h"
#include "traces/fragment_csv.h"
#include "traces/fragment_record.h"
#include "testbench/scene/image_files.h"
#include "testbench/report.h"
#include "tests/support/child_process.h"
#include "tests/support/scratch_files.h"
#include "tlm/pipeline.h"

#include <nlohmann/json.hpp>

#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace bumpsim;
namespace fs = std::filesystem;

namespace {

// A CSV as rows of columns by name; every value parsed with strtod (the writer's %.17g reads
// back exactly).
struct csv_table {
    std::vector<std::string> columns;
    std::vector<std::map<std::string, double>> rows;
};

csv_table read_csv(const std::string& path) {
    csv_table t;
    std::istringstream in(test::read_text(path));
    std::string line;
    do REQUIRE(std::getline(in, line));
    while (line.rfind("# ", 0) == 0);  // the scene and configuration
    std::stringstream header(line);
    for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::map<std::string, double> row;
        size_t i = 0;
        for (std::string v; std::getline(s, v, ','); ++i) {
            REQUIRE(i < t.columns.size());
            char* end = nullptr;
            row[t.columns[i]] = std::strtod(v.c_str(), &end);
            REQUIRE(*end == '\0');
        }
        REQUIRE(i == t.columns.size());
        t.rows.push_back(row);
    }
    return t;
}

// Every fragment of the frame from the raster core, shaded by the numeric core as the plain
// loop does it (model/render/reference_loop.cpp), by pixel.
std::map<std::pair<int, int>, fragment> shaded_by_core(const scene_data& s, const pipeline_config& c) {
    raster_core_source raster(s, c.frame.raster);
    const frame_textures maps = encode_textures(s, c.frame.texture);
    auto rotation = make_rotation(c.frame.shading.rotation, c.frame.shading.numeric);
    illumination_bank illumination(s, c.frame.shading);
    std::vector<uint32_t> depth(static_cast<size_t>(s.width) * s.height, depth_clear), words;
    std::map<std::pair<int, int>, fragment> out;
    int b = 0;
    raster_block blk;
    while (raster.next_block(b, blk)) {
        words.assign(static_cast<size_t>(blk.width) * blk.height, 0);
        for (int y = 0; y < blk.height; ++y)
            for (int x = 0; x < blk.width; ++x)
                words[y * blk.width + x] = depth[(blk.y0 + y) * s.width + blk.x0 + x];
        std::vector<fragment> fs;
        raster.process_block(b, words.data(), fs);
        for (int y = 0; y < blk.height; ++y)
            for (int x = 0; x < blk.width; ++x)
                depth[(blk.y0 + y) * s.width + blk.x0 + x] = words[y * blk.width + x];
        for (fragment& f : fs) {
            const scene_object& o = s.objects[f.object];
            f.unrotated = bypasses_rotation(o);
            if (o.bump_map >= 0)
                f.n_perturbed = bump_vector_in_reference_frame(
                    sample_normal(maps.bump_maps[o.bump_map], f.u, f.v, c.frame.texture.sampling), f,
                    c.frame.texture.twist_correction);
            f.base_color = o.color_texture >= 0
                               ? sample_color(maps.color_maps[o.color_texture], f.u, f.v, c.frame.texture.sampling)
                               : o.color;
            rotate_fragment(*rotation, f);
            illuminate_fragment(illumination.for_object(f.object), f);
            out[{f.x, f.y}] = f;
        }
    }
    return out;
}

// The test scene: two lights, a color texture, an occluder over the left half (object 1, no
// bump map), the specular term on.
scene_data two_light_scene() {
    test::quad_options o;
    o.width = 48;
    o.height = 32;
    o.lights = 2;
    o.color_texture = true;
    scene_data s = test::full_screen_quad(o);
    test::add_occluder(s);
    return s;
}

// Edits made to a record as it is written, for records that lie with a valid checksum.
struct record_tamper {
    std::function<void(fragment_record_header&)> header;
    std::function<void(std::vector<fragment>&)> block;  // each block's fragments (same count)
};

// The raster core's stream of `s` recorded to `path` with the plain loop (nothing simulated).
// Tile-shaped blocks of 8 x 8, so that every block starts from a cleared depth buffer.
void record_with_core(const scene_data& s, const raster_options& options, const std::string& path,
                      const record_tamper& tamper = {}) {
    REQUIRE(options.block_width == 8);
    REQUIRE(options.block_height == 8);
    fragment_record_header h;
    h.scene = "two lights";
    h.scene_hash = scene_fingerprint(s);
    h.width = s.width;
    h.height = s.height;
    h.block_width = h.block_height = 8;
    h.light_count = s.light_count;
    h.object_count = static_cast<uint32_t>(s.objects.size());
    h.block_count = ((s.width + 7) / 8) * ((s.height + 7) / 8);
    h.configuration = "# not used here\n";
    if (tamper.header) tamper.header(h);
    fragment_record_writer writer(path, h);
    raster_core_source source(s, options);
    std::vector<uint32_t> words(64);
    std::vector<fragment> fs;
    int b = 0;
    raster_block blk;
    while (source.next_block(b, blk)) {
        std::fill(words.begin(), words.end(), depth_clear);  // the blocks do not overlap
        fs.clear();
        const block_result r = source.process_block(b, words.data(), fs);
        if (tamper.block) tamper.block(fs);
        writer.write_block(b, r, fs.data(), fs.size());
    }
    writer.commit(source.counts());
}

nlohmann::json without_host(nlohmann::json j) {
    j.erase("host");
    j["legend"].erase("host.seconds");
    j["legend"].erase("host.elaboration_seconds");
    j["legend"].erase("host.fragments_per_second");
    return j;
}

nlohmann::json report_of(const std::string& dir) {
    return without_host(nlohmann::json::parse(test::read_text(dir + "/report.json")));
}

// `bumpsim ARGS` in `scratch`.
test::command_result run_bumpsim(const std::string& args, const test::scratch_dir& scratch) {
    return test::run_command_line(std::string(BUMPSIM_EXE) + " " + args, scratch.path());
}

const std::string small = " --scene sphere --set frame.width=64 --set frame.height=48 --set scene.map_size=64";

// A record of the small sphere and the run that wrote it (DIR/run).
std::string record_small(const test::scratch_dir& d, const std::string& extra = "") {
    const std::string record = d / "sphere.bfr";
    const test::command_result r =
        run_bumpsim("run" + small + extra + " --record-fragments " + record + " --out " + (d / "run"), d);
    INFO(r.err);
    REQUIRE(r.status == 0);
    REQUIRE(fs::file_size(record) > 0);
    return record;
}

void expect_rejected(const std::string& args, const std::vector<std::string>& message_parts,
                     const test::scratch_dir& d, const std::string& out) {
    const test::command_result r = run_bumpsim(args, d);
    INFO(args);
    INFO(r.err);
    CHECK(r.status == 2);
    for (const std::string& part : message_parts) CHECK(r.err.find(part) != std::string::npos);
    CHECK(!fs::exists(out));
}

}  // namespace

TEST_CASE("the fragment CSV holds the numeric core's values for every fragment of its rectangle", "[replay]") {
    const scene_data s = two_light_scene();
    const pipeline_config c = test::small_config();
    test::scratch_dir d;
    const pixel_rect rect{20, 4, 27, 9};  // across the occluder's edge at x = 24
    fragment_csv csv(d / "f.csv", rect, s, c);
    auto p = std::make_unique<pipeline>("p", s, c);
    p->iu.tap = &csv;
    simulate();
    REQUIRE(p->finished());
    csv.commit();

    const csv_table t = read_csv(d / "f.csv");
    CHECK(t.columns == fragment_csv_columns(2));
    REQUIRE(t.rows.size() == 8 * 6);  // the quads cover every pixel
    const auto core = shaded_by_core(s, c);
    auto reference_rotation = make_rotation("reference", c.frame.shading.numeric);
    auto illumination = make_illumination(c.frame.shading.illumination, c.frame.shading.numeric, s.objects[0].phong);
    auto reference = make_illumination("reference", c.frame.shading.numeric, s.objects[0].phong);
    const normal_map& map = s.bump_maps[0];
    int previous = -1, occluded = 0;
    for (const auto& row : t.rows) {
        const int x = static_cast<int>(row.at("x")), y = static_cast<int>(row.at("y"));
        CHECK(y * 1000 + x > previous);  // ordered by y, then x
        previous = y * 1000 + x;
        CHECK(rect.contains(x, y));
        const fragment& f = core.at({x, y});
        INFO("pixel " << x << ", " << y);
        CHECK(row.at("object") == f.object);
        occluded += f.object == 1;
        CHECK(row.at("u") == f.u);
        CHECK(row.at("v") == f.v);
        CHECK(row.at("n_phi_deg") == degrees(f.n.phi));
        CHECK(row.at("n_theta_deg") == degrees(f.n.theta));
        CHECK(row.at("n_perturbed_phi_deg") == degrees(f.n_perturbed.phi));
        CHECK(row.at("n_perturbed_theta_deg") == degrees(f.n_perturbed.theta));
        // The exact N': the map's own texel (nearest; the quad's twist is 0, so no turn).
        polar n_exact;
        if (f.object == 0) {
            const sample_taps taps = taps_for(map.width, map.height, f.u, f.v, sampling_mode::nearest);
            n_exact = map.texels[taps.y[0] * map.width + taps.x[0]];
        }
        CHECK(row.at("ref_n_perturbed_phi_deg") == degrees(n_exact.phi));
        CHECK(row.at("ref_n_perturbed_theta_deg") == degrees(n_exact.theta));
        CHECK(row.at("err_n_perturbed_deg") == degrees(angle_between(f.n_perturbed, n_exact)));
        // 8 + 8-bit texels: within half a code step on either angle
        CHECK(row.at("err_n_perturbed_deg") < 1.0);
        double ref_intensity = 0.0;
        for (int k = 0; k < 2; ++k) {
            const std::string l = "l" + std::to_string(k), h = "h" + std::to_string(k);
            CHECK(row.at(l + "_theta_deg") == degrees(f.l[k].theta));
            CHECK(row.at(h + "_phi_deg") == degrees(f.h[k].phi));
            // the occluder has no bump map: not rotated, shaded from the interpolated L and H
            CHECK(f.unrotated == (f.object == 1));
            CHECK(row.at(l + "_rot_phi_deg") == degrees(shading_light(f, k).phi));
            CHECK(row.at(l + "_rot_theta_deg") == degrees(shading_light(f, k).theta));
            CHECK(row.at(h + "_rot_theta_deg") == degrees(shading_half(f, k).theta));
            const shade_result r = illumination->shade(shading_light(f, k), &shading_half(f, k), shading_normal(f));
            CHECK(row.at("n_dot_l" + std::to_string(k)) == r.n_dot_l);
            CHECK(row.at("n_dot_h" + std::to_string(k)) == r.n_dot_h);
            const polar l_exact = reference_rotation->rotate(f.l[k], f.n);
            const polar h_exact = reference_rotation->rotate(f.h[k], f.n);
            CHECK(row.at("ref_" + l + "_rot_phi_deg") == degrees(l_exact.phi));
            CHECK(row.at("ref_" + h + "_rot_theta_deg") == degrees(h_exact.theta));
            CHECK(row.at("err_" + l + "_rot_deg") == (f.unrotated ? 0.0 : degrees(angle_between(f.l_ref[k], l_exact))));
            CHECK(row.at("err_" + h + "_rot_deg") == (f.unrotated ? 0.0 : degrees(angle_between(f.h_ref[k], h_exact))));
            const shade_result e = reference->shade(l_exact, &h_exact, n_exact);
            CHECK(row.at("ref_n_dot_l" + std::to_string(k)) == e.n_dot_l);
            CHECK(row.at("ref_n_dot_h" + std::to_string(k)) == e.n_dot_h);
            ref_intensity = k == 0 ? e.intensity : reference->accumulate_light(ref_intensity, e.intensity);
        }
        CHECK(row.at("intensity") == f.intensity);
        CHECK(row.at("ref_intensity") == ref_intensity);
        CHECK(row.at("err_intensity") == f.intensity - ref_intensity);
        const rgba8 ref_pixel = modulate(f.base_color, ref_intensity);
        int pixel_error = 0;
        for (int ch = 0; ch < 3; ++ch) {
            CHECK(row.at(std::string("pixel_") + "rgb"[ch]) == f.pixel[ch]);
            CHECK(row.at(std::string("ref_pixel_") + "rgb"[ch]) == ref_pixel[ch]);
            pixel_error = std::max(pixel_error, std::abs(f.pixel[ch] - ref_pixel[ch]));
        }
        CHECK(row.at("err_pixel") == pixel_error);
    }
    CHECK(occluded == 4 * 6);
}

TEST_CASE("a replayed fragment stream gives the full run's image and report, in one simulation", "[replay]") {
    const scene_data s = two_light_scene();
    pipeline_config recorded = test::small_config();
    recorded.frame.raster.block_width = recorded.frame.raster.block_height = 8;  // tiles
    test::scratch_dir d;
    record_with_core(s, recorded.frame.raster, d / "r.bfr");
    // Later stages changed: fewer VRU lanes, a slower bump-map memory, another rotation.
    pipeline_config changed = recorded;
    changed.vru.lanes = 1;
    changed.bvf_memory.latency = 57;
    changed.frame.shading.rotation = "exact-angular";
    auto source = std::make_unique<recorded_source>(d / "r.bfr");
    CHECK(source->fragment_count() == 48 * 32);
    auto full = std::make_unique<pipeline>("full", s, changed);
    auto replay = std::make_unique<pipeline>("replay", s, changed, std::move(source));
    simulate();
    REQUIRE(full->finished());
    REQUIRE(replay->finished());
    CHECK(replay->image() == full->image());
    CHECK(replay->frame_cycles() == full->frame_cycles());
    CHECK(report_json(replay->stats(), "s", {}) == report_json(full->stats(), "s", {}));
    CHECK(replay->memory.depth.contents() == full->memory.depth.contents());
}

TEST_CASE("bumpsim replay of the unchanged configuration reproduces the run's report, image and CSV", "[replay][cli]") {
    test::scratch_dir d;
    const std::string record = record_small(d, " --fragments-csv " + (d / "run.csv"));
    const test::command_result r =
        run_bumpsim("replay " + record + " --fragments-csv " + (d / "replay.csv") + " --out " + (d / "replay"), d);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("frame.cycles") != std::string::npos);
    CHECK(report_of(d / "replay") == report_of(d / "run"));
    CHECK(test::read_text(d / "replay/frame.png") == test::read_text(d / "run/frame.png"));
    // The CSV: the central 16 x 16 pixels by default; the replay's tap sees the same fragments.
    const csv_table t = read_csv(d / "run.csv");
    REQUIRE(!t.rows.empty());
    CHECK(t.rows.size() <= 16 * 16);
    for (const auto& row : t.rows) CHECK(central_rect(64, 48).contains(int(row.at("x")), int(row.at("y"))));
    CHECK(test::read_text(d / "replay.csv") == test::read_text(d / "run.csv"));
    const nlohmann::json j = report_of(d / "run");
    const uint64_t fragments = j["fragments"]["shaded"];
    REQUIRE(fragments > 1000);
    // header + per block 20 bytes + per fragment 55 bytes + 16 per light vector pair
    CHECK(fs::file_size(record) < fragments * 120 + 16384);
    // Recording again from the replay writes the same bytes (nothing host-dependent in the file).
    const test::command_result again =
        run_bumpsim("replay " + record + " --record-fragments " + (d / "again.bfr") + " --out " + (d / "again"), d);
    INFO(again.err);
    REQUIRE(again.status == 0);
    CHECK(test::read_text(d / "again.bfr") == test::read_text(record));
}

TEST_CASE("bumpsim replay with other later-stage parameters equals a full run with them", "[replay][cli]") {
    test::scratch_dir d;
    const std::string record = record_small(d);
    const std::string sets =
        " --set vru.lanes=1 --set memory.bvf.latency=45 --set bvf.sampling=bilinear --set cache.size=4096"
        " --set iu.algorithm=cartesian --set material.kd=0.5";
    test::command_result r = run_bumpsim("run" + small + sets + " --out " + (d / "full"), d);
    INFO(r.err);
    REQUIRE(r.status == 0);
    r = run_bumpsim("replay " + record + sets + " --out " + (d / "replay"), d);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(report_of(d / "replay") == report_of(d / "full"));
    CHECK(test::read_text(d / "replay/frame.png") == test::read_text(d / "full/frame.png"));
    CHECK(report_of(d / "replay")["frame"]["cycles"] != report_of(d / "run")["frame"]["cycles"]);
}

TEST_CASE("a truncated, corrupted, foreign or wrong-version fragment record is refused, naming the file", "[replay]") {
    const scene_data s = two_light_scene();
    pipeline_config c = test::small_config();
    c.frame.raster.block_width = c.frame.raster.block_height = 8;
    test::scratch_dir d;
    record_with_core(s, c.frame.raster, d / "good.bfr");
    const std::string bytes = test::read_text(d / "good.bfr");
    REQUIRE(bytes.size() > 48 * 32 * 55);
    CHECK_NOTHROW(recorded_source(d / "good.bfr"));
    auto refused = [&](const std::string& name, const std::string& contents, const std::string& why) {
        test::write_text(d / name, contents);
        INFO(name);
        CHECK_THROWS_WITH(recorded_source(d / name),
                          Catch::Contains(d / name) && Catch::Contains(why) && !Catch::Contains("INTERNAL"));
    };
    refused("half.bfr", bytes.substr(0, bytes.size() / 2), "truncated");
    refused("no_checksum.bfr", bytes.substr(0, bytes.size() - 8), "truncated");
    refused("header_only.bfr", bytes.substr(0, 30), "truncated");
    for (size_t at : {bytes.size() / 4, bytes.size() / 2 + 3, bytes.size() - 20, bytes.size() - 1}) {
        std::string flipped = bytes;
        flipped[at] ^= 0x10;
        refused("flipped.bfr", flipped, "corrupted");
    }
    refused("longer.bfr", bytes + "x", "corrupted");
    refused("foreign.bfr", "P6\n2 2\n255\n0123456789ab", "not a bumpsim fragment record");
    refused("empty.bfr", "", "not a bumpsim fragment record");
    std::string version = bytes;
    version[12] = 7;  // the format version follows the magic and the byte-order marker
    refused("version.bfr", version, "format version 7; this bumpsim reads version 1");
    std::string swapped = bytes;
    std::swap(swapped[8], swapped[11]);
    std::swap(swapped[9], swapped[10]);
    refused("swapped.bfr", swapped, "other byte order");
    CHECK_THROWS_WITH(recorded_source(d / "missing.bfr"), Catch::Contains("missing.bfr") && Catch::Contains("no such file"));
}

TEST_CASE("bumpsim replay of a bad file exits with status 2 and writes nothing", "[replay][cli]") {
    test::scratch_dir d;
    test::write_text(d / "cut.bfr", "BUMPFRAG\x04\x03\x02\x01");
    expect_rejected("replay " + (d / "cut.bfr") + " --out " + (d / "out"), {"cut.bfr", "truncated"}, d, d / "out");
}

TEST_CASE("bumpsim replay refuses a change that needs rasterizing again, naming the key", "[replay][cli]") {
    test::scratch_dir d;
    const std::string record = record_small(d);
    const std::string out = d / "out";
    for (const std::string set : {"frame.width=32", "raster.interpolation=cartesian", "scene.bump_scale=2"}) {
        const std::string key = set.substr(0, set.find('='));
        expect_rejected("replay " + record + " --set " + set + " --out " + out, {key, "bumpsim run --record-fragments"},
                        d, out);
    }
    expect_rejected("replay " + record + " --set material.ks=0 --out " + out, {"material.ks", "specular path off"}, d,
                    out);
    // and the run's options are checked before anything is written
    expect_rejected("run" + small + " --fragments-csv " + (d / "f.csv") + " --fragments-rect 0,0,64,10 --out " + out,
                    {"--fragments-rect", "0,0,64,10"}, d, out);
    CHECK(!fs::exists(d / "f.csv"));
}

TEST_CASE("a fragment record that lies with a valid checksum is refused, naming the file", "[replay]") {
    const scene_data s = two_light_scene();
    pipeline_config c = test::small_config();
    c.frame.raster.block_width = c.frame.raster.block_height = 8;
    test::scratch_dir d;
    auto refused_reading = [&](const std::string& name, const record_tamper& t, const std::string& why) {
        record_with_core(s, c.frame.raster, d / name, t);
        INFO(name);
        CHECK_THROWS_WITH(recorded_source(d / name), Catch::Contains(d / name) && Catch::Contains(why));
    };
    auto first_fragment = [](std::function<void(fragment&)> edit) {
        return record_tamper{nullptr, [edit](std::vector<fragment>& fs) {
                                 if (!fs.empty()) edit(fs.front());
                             }};
    };
    refused_reading("theta.bfr", first_fragment([](fragment& f) { f.n.theta = 7.0; }), "angle outside");
    refused_reading("phi.bfr", first_fragment([](fragment& f) { f.l[0].phi = -1e300; }), "angle outside");
    refused_reading("uv.bfr", first_fragment([](fragment& f) { f.u = 1e300; }), "texture coordinate");
    refused_reading("twist.bfr", first_fragment([](fragment& f) { f.twist = 1e300; }), "twist");
    refused_reading("twice.bfr", record_tamper{nullptr, [](std::vector<fragment>& fs) {
                                                   if (fs.size() > 1) fs[1].x = fs[0].x, fs[1].y = fs[0].y;
                                               }},
                    "two fragments of pixel");
    refused_reading("object.bfr", first_fragment([](fragment& f) { f.object = 9; }), "object the scene does not have");

    // Readable, but not the scene's: refused when held against the scene a replay rebuilds.
    auto refused_for_scene = [&](const std::string& name, const record_tamper& t, const std::string& why) {
        record_with_core(s, c.frame.raster, d / name, t);
        INFO(name);
        const recorded_source r(d / name);
        CHECK_THROWS_WITH(r.check_scene(s, name), Catch::Contains(name) && Catch::Contains(why));
    };
    record_with_core(s, c.frame.raster, d / "good.bfr");
    CHECK_NOTHROW(recorded_source(d / "good.bfr").check_scene(s, "good.bfr"));
    refused_for_scene("height.bfr",
                      record_tamper{[](fragment_record_header& h) { h.height = 40, h.block_count = 30; }, nullptr},
                      "a frame of 48 x 40 recorded, 48 x 32 now");
    refused_for_scene("objects.bfr", record_tamper{[](fragment_record_header& h) { h.object_count = 5; }, nullptr},
                      "5 objects recorded, 2 now");
    scene_data one_light = s;
    one_light.light_count = 1;
    CHECK_THROWS_WITH(recorded_source(d / "good.bfr").check_scene(one_light, "good.bfr"),
                      Catch::Contains("2 lights recorded, 1 now"));
    scene_data no_specular = s;
    for (scene_object& o : no_specular.objects) o.phong.ks = 0.0;
    CHECK_THROWS_WITH(recorded_source(d / "good.bfr").check_scene(no_specular, "good.bfr"),
                      Catch::Contains("specular term"));
}
