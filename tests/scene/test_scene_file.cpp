// Scene files (testbench/scene/scene_file.h) and the scene builder (testbench/scene/scene_builder.h): what a
// small file gives, the frame-size and run-parameter rules, every kind of bad input, and every
// built-in scene.
#include "model/numeric/polar.h"
#include "model/render/texture.h"
#include "testbench/scene/image_files.h"
#include "testbench/pipeline_parameters.h"
#include "testbench/scene/scene.h"
#include "testbench/scene/scene_builder.h"
#include "testbench/scene/scene_catalog.h"
#include "testbench/scene/scene_file.h"
#include "model/errors.h"
#include "tests/scene/scene_test_support.h"

#undef CHECK
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>

using namespace bumpsim;
using bumpsim::test::scratch_dir;
using bumpsim::test::write_text;

namespace {

parameters run_parameters(const std::vector<std::string>& sets = {}) {
    parameters p;
    declare_pipeline_parameters(p);
    for (const std::string& s : sets) p.set(s);
    return p;
}

scene_data resolve(const std::string& arg, const std::vector<std::string>& sets = {}) {
    std::ostringstream warnings;
    return resolve_scene(arg, run_parameters(sets), warnings);
}

// The message of the user_error `f` throws ("" and a failed check when it throws none).
std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const user_error& e) {
        return e.what();
    }
    FAIL_CHECK("no user_error");
    return "";
}

const char* small_scene = R"(# two objects, two lights
name = "small"
background = [0.0, 0.0, 0.5]

[camera]
position = [0.0, 0.0, 5.0]
target = [0.0, 0.0, 0.0]
fov_y = 40.0
width = 80
height = 60

[[light]]
type = "directional"
direction = [0.0, 0.0, 1.0]

[[light]]
type = "point"
position = [0.0, 3.0, 3.0]

[[material]]
name = "shiny"
ka = 0.2
kd = 0.5
ks = 0.4
shininess = 32
color = [1.0, 0.5, 0.0]
bump_map = "heights.png"
bump_scale = 2.0

[[material]]
name = "matte"
ks = 0
color_texture = "tex.png"
color = [1.0, 1.0, 0.5]

[[object]]
type = "plane"
name = "floor"
material = "shiny"
size = [4.0, 2.0]
segments = [2, 1]
translate = [0.0, -1.0, 0.0]

[[object]]
type = "cube"
material = "matte"
size = 1.0
euler_deg = [10.0, 20.0, 0.0]
)";

// small_scene and its two images in `dir`; returns the scene file's path.
std::string write_small_scene(const scratch_dir& dir, const std::string& text = small_scene) {
    image8 ramp(16, 8, 1);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) ramp.at(x, y, 0) = uint8_t(16 * x);
    write_image_file(dir / "heights.png", ramp);
    write_image_file(dir / "tex.png", test::solid_rgb(4, 2, 200, 100, 50));
    write_text(dir / "scene.toml", text);
    return dir / "scene.toml";
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every vertex attribute finite and of unit length where it should be, the twist too except
// possibly on a pole (N along +-z).
void check_vertices(const scene_data& s) {
    for (size_t i = 0; i < s.vertices.size(); ++i) {
        const scene_vertex& v = s.vertices[i];
        INFO("vertex " << i);
        REQUIRE(std::isfinite(v.clip.x));
        REQUIRE(std::isfinite(v.clip.y));
        REQUIRE(std::isfinite(v.clip.z));
        REQUIRE(std::isfinite(v.clip.w));
        REQUIRE(std::isfinite(v.uv.x));
        REQUIRE(std::isfinite(v.uv.y));
        REQUIRE(finite(v.normal));
        REQUIRE(glm::length(v.normal) == Approx(1.0));
        for (int k = 0; k < s.light_count; ++k) {
            REQUIRE(finite(v.light[k]));
            REQUIRE(finite(v.half[k]));
            REQUIRE(glm::length(v.light[k]) == Approx(1.0));
            REQUIRE(glm::length(v.half[k]) == Approx(1.0));
        }
        // NaN marks an unknown twist (model/render/scene_data.h); only a pole may have one
        const bool pole = std::hypot(v.normal.x, v.normal.y) < 1e-9;
        REQUIRE((std::isfinite(v.twist) || (pole && std::isnan(v.twist))));
        REQUIRE(std::abs(v.handedness) == 1.0);
    }
}

}  // namespace

TEST_CASE("a small scene file gives the scene it describes") {
    scratch_dir dir;
    const scene_data s = resolve(write_small_scene(dir));
    CHECK(s.name == "small");
    CHECK(s.width == 80);
    CHECK(s.height == 60);
    CHECK(s.light_count == 2);
    CHECK(s.background == rgba8{0, 0, 128, 255});
    REQUIRE(s.objects.size() == 2);
    CHECK(s.triangles.size() == 4 + 12);  // a 2 x 1 plane, a cube
    CHECK(s.vertices.size() == 6 + 24);

    const scene_object& floor = s.objects[0];
    CHECK(floor.name == "floor");
    CHECK(floor.phong.ka == 0.2);
    CHECK(floor.phong.kd == 0.5);
    CHECK(floor.phong.ks == 0.4);
    CHECK(floor.phong.shininess == 32.0);
    CHECK(floor.color == rgba8{255, 128, 0, 255});
    CHECK(floor.color_texture == -1);
    REQUIRE(floor.bump_map == 0);
    CHECK(s.bump_maps[0].width == 16);
    CHECK(s.bump_maps[0].height == 8);
    // heights rise 16/255 per texel along u: N' = normalize(-2 * 16/255, 0, 1) in (T, B, N)
    const polar p = s.bump_maps[0].texels[8 * 16 / 2 + 5];  // an inner texel
    CHECK(p.theta == Approx(std::atan(2.0 * 16 / 255)));
    CHECK(p.phi == Approx(pi));

    const scene_object& cube = s.objects[1];
    CHECK(cube.name == "cube");
    CHECK(cube.phong.ks == 0.0);
    CHECK(cube.phong.ka == 0.1);  // the default
    CHECK(cube.bump_map == -1);
    REQUIRE(cube.color_texture == 0);
    REQUIRE(s.color_maps[0].texels.size() == 8);
    CHECK(s.color_maps[0].texels[0] == rgba8{200, 100, 25, 255});  // tinted by color
    for (const scene_triangle& t : s.triangles) CHECK(t.object == (t.v[0] < 6 ? 0 : 1));
    for (const scene_object& o : s.objects) {
        CHECK(o.phong.light_intensity == 1.0);
        CHECK(o.phong.ambient_intensity == 1.0);
    }

    // directional: L is the direction everywhere; point: toward the light from each vertex
    const scene_vertex& v = s.vertices[0];  // the floor's top-left corner (-2, 0, 0) in world space
    CHECK(v.light[0] == glm::dvec3(0, 0, 1));
    const glm::dvec3 to_light = glm::normalize(glm::dvec3(0, 3, 3) - glm::dvec3(-2, 0, 0));
    CHECK(glm::length(v.light[1] - to_light) < 1e-12);
    check_vertices(s);
}

TEST_CASE("the frame is the camera's resolution unless frame.width or frame.height is set") {
    scratch_dir dir;
    const std::string file = write_small_scene(dir);
    const scene_data own = resolve(file);
    CHECK(own.width == 80);
    CHECK(own.height == 60);
    const scene_data both = resolve(file, {"frame.width=32", "frame.height=24"});
    CHECK(both.width == 32);
    CHECK(both.height == 24);
    const scene_data one = resolve(file, {"frame.width=512"});  // set to the default: still set
    CHECK(one.width == 512);
    CHECK(one.height == 60);
    write_text(dir / "cfg.toml", "[frame]\nheight = 20\n");
    parameters p = run_parameters();
    p.load_file(dir / "cfg.toml");
    std::ostringstream warnings;
    const scene_data from_file = resolve_scene(file, p, warnings);
    CHECK(from_file.width == 80);
    CHECK(from_file.height == 20);
}

TEST_CASE("run parameters replace the scene's own values only when set, intensities always") {
    scratch_dir dir;
    const std::string file = write_small_scene(dir);
    const scene_data s = resolve(file, {"material.ks=0", "material.shininess=4", "light.intensity=0.5",
                                        "light.ambient=0.25", "scene.bump_scale=0"});
    for (const scene_object& o : s.objects) {
        CHECK(o.phong.ks == 0.0);
        CHECK(o.phong.shininess == 4.0);
        CHECK(o.phong.light_intensity == 0.5);
        CHECK(o.phong.ambient_intensity == 0.25);
    }
    CHECK(s.objects[0].phong.kd == 0.5);  // not set: the file's
    REQUIRE(s.bump_maps.size() == 1);
    for (const polar& t : s.bump_maps[0].texels) CHECK(t.theta == 0.0);  // bump scale 0: flat

    const scene_data flat = resolve(file, {"scene.bump_map=false"});
    CHECK(flat.bump_maps.empty());
    CHECK(flat.objects[0].bump_map == -1);

    const scene_data grid = resolve("fig11b", {"scene.map_size=64", "scene.grid_cells=4", "frame.width=64"});
    REQUIRE(grid.bump_maps.size() == 1);
    CHECK(grid.bump_maps[0].width == 64);
    CHECK(grid.width == 64);
    CHECK(grid.height == 512);
    CHECK(resolve("fig11b").bump_maps[0].width == 512);  // the figure's own size
}

TEST_CASE("transforms: euler angles and an axis rotation agree, translate and scale move vertices") {
    const auto scene_with = [](const std::string& object) {
        return parse_scene(std::string("[[light]]\ntype = \"directional\"\ndirection = [0, 0, 1]\n[[object]]\n") +
                               "type = \"cube\"\n" + object,
                           "t.toml", "");
    };
    const scene_run_settings settings;
    const scene_data euler = build_scene(scene_with("euler_deg = [0, 30, 0]\n"), settings);
    const scene_data axis = build_scene(scene_with("rotate_deg = 30\naxis = [0, 2, 0]\n"), settings);
    REQUIRE(euler.vertices.size() == axis.vertices.size());
    for (size_t i = 0; i < euler.vertices.size(); ++i) {
        CHECK(glm::length(euler.vertices[i].clip - axis.vertices[i].clip) < 1e-12);
        CHECK(glm::length(euler.vertices[i].normal - axis.vertices[i].normal) < 1e-12);
    }
    // the camera looks from (0, 0, 3) at the origin: moved away and shrunk, the cube covers less
    const scene_data plain = build_scene(scene_with(""), settings);
    const scene_data moved = build_scene(scene_with("translate = [0, 0, -5]\nscale = 0.5\n"), settings);
    double plain_extent = 0, moved_extent = 0;
    for (size_t i = 0; i < plain.vertices.size(); ++i) {
        plain_extent = std::max(plain_extent, std::abs(plain.vertices[i].clip.x / plain.vertices[i].clip.w));
        moved_extent = std::max(moved_extent, std::abs(moved.vertices[i].clip.x / moved.vertices[i].clip.w));
    }
    CHECK(moved_extent < 0.25 * plain_extent);
}

TEST_CASE("uv_rotation_deg turns the tangent frame: the twist changes by the angle") {
    const auto plane_with = [](double degrees) {
        std::ostringstream t;
        t << "[[light]]\ntype = \"directional\"\ndirection = [0, 0, 1]\n"
          << "[[object]]\ntype = \"plane\"\nuv_rotation_deg = " << degrees << "\n";
        return build_scene(parse_scene(t.str(), "p.toml", ""), {});
    };
    const scene_data a = plane_with(0.0), b = plane_with(30.0);
    REQUIRE(a.vertices.size() == b.vertices.size());
    for (size_t i = 0; i < a.vertices.size(); ++i) {
        const double d = wrap_phi(b.vertices[i].twist - a.vertices[i].twist);
        CHECK(std::min(d, two_pi - d) == Approx(radians(30.0)).margin(1e-9));
    }
    // and on the cube and the sphere, where the tangents are made anew
    for (const char* type : {"cube", "sphere"}) {
        INFO(type);
        const std::string text = std::string("[[light]]\ntype = \"directional\"\ndirection = [0, 0, 1]\n") +
                                 "[[object]]\ntype = \"" + type + "\"\nuv_repeat = 2\nuv_rotation_deg = 45\n";
        check_vertices(build_scene(parse_scene(text, "r.toml", ""), {}));
    }
}

TEST_CASE("a mesh object: the file's own materials, or the scene's in their place") {
    scratch_dir dir;
    write_text(dir / "two.obj",
               "mtllib two.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
               "usemtl red\nf 1/1/1 2/2/1 3/3/1\nusemtl blue\nf 1/1/1 3/3/1 4/4/1\n");
    write_text(dir / "two.mtl", "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 20\nnewmtl blue\nKd 0 0 1\n");
    const std::string lights = "[[light]]\ntype = \"directional\"\ndirection = [0, 0, 1]\n";
    write_text(dir / "own.toml", lights + "[[object]]\ntype = \"mesh\"\nname = \"quad\"\nfile = \"two.obj\"\n");
    const scene_data own = resolve(dir / "own.toml");
    REQUIRE(own.objects.size() == 2);
    CHECK(own.objects[0].name == "quad/red");
    CHECK(own.objects[0].color == rgba8{255, 0, 0, 255});
    CHECK(own.objects[0].phong.ks == 0.5);
    CHECK(own.objects[0].phong.shininess == 20.0);
    CHECK(own.objects[1].color == rgba8{0, 0, 255, 255});
    REQUIRE(own.triangles.size() == 2);
    CHECK(own.triangles[0].object == 0);
    CHECK(own.triangles[1].object == 1);

    write_text(dir / "override.toml", lights +
                                          "[[material]]\nname = \"bumpy\"\nbump_map = \"procedural:grid\"\n"
                                          "[[object]]\ntype = \"mesh\"\nfile = \"two.obj\"\nmaterial = \"bumpy\"\n"
                                          "scale = [2, 2, 1]\n");
    const scene_data over = resolve(dir / "override.toml");
    REQUIRE(over.objects.size() == 1);
    CHECK(over.objects[0].bump_map == 0);
    CHECK(over.bump_maps[0].width == 256);
    CHECK(over.triangles.size() == 2);
    check_vertices(over);
}

TEST_CASE("bad scene files: user_error naming the file, line and key") {
    scratch_dir dir;
    write_small_scene(dir);  // the images
    const std::string head = "[[light]]\ntype = \"directional\"\ndirection = [0, 0, 1]\n";
    const std::string plane = "[[object]]\ntype = \"plane\"\n";
    struct bad_case {
        std::string text;
        std::vector<std::string> expected;  // each must be in the message
    };
    const bad_case cases[] = {
        {head + plane + "uv_repat = 2\n", {"bad.toml:6:1: object[1].uv_repat: unknown key", "uv_repeat"}},
        {"[camera]\nfov_y = \"wide\"\n" + head + plane, {"bad.toml:2:9: camera.fov_y: expected a number"}},
        {"[camera]\nwidth = 0\n" + head + plane, {"bad.toml:2", "camera.width: 0 is out of range [1, 4096]"}},
        {"[camera]\nposition = [0, 0, 1]\ntarget = [0, 0, 1]\n" + head + plane, {"camera.target: must differ"}},
        {"[camera]\nposition = [0, 0, 1]\nup = [0, 0, 2]\n" + head + plane, {"camera.up: must not be parallel"}},
        {"[camera]\nnear = 2\nfar = 1\n" + head + plane, {"camera.far: must be greater than near"}},
        {"[camera]\nposition = [0, nan, 1]\n" + head + plane, {"camera.position: must be a finite number"}},
        {head + plane + "size = [1, 2, 3]\n", {"object[1].size: expected an array of 2 numbers"}},
        {head + plane + "segments = [1.5, 2]\n", {"object[1].segments: expected two integers"}},
        {head + "[[object]]\ntype = \"torus\"\n", {"bad.toml:5", "object[1].type: expected one of plane, sphere"}},
        {head + "[[object]]\nname = \"x\"\n", {"object[1].type: missing"}},
        {head + "[[object]]\ntype = \"sphere\"\nrings = 1\n", {"object[1].rings: 1 is out of range [2, 512]"}},
        {head + "[[object]]\ntype = \"cube\"\nradius = 1\n", {"object[1].radius: unknown key"}},
        {head + plane + "scale = 0\n", {"object[1].scale: must not be 0"}},
        {head + plane + "euler_deg = [1, 2, 3]\nrotate_deg = 4\n", {"object[1].euler_deg: give euler_deg or"}},
        {head + plane + "axis = [1, 0, 0]\n", {"object[1].axis: needs rotate_deg"}},
        {head + plane + "material = \"gold\"\n", {"object[1].material: no [[material]] named \"gold\""}},
        {head + "[[object]]\ntype = \"mesh\"\n", {"object[1].file: missing"}},
        {head, {"bad.toml", "the scene has no [[object]]"}},
        {plane, {"bad.toml", "the scene has no [[light]]"}},
        {head + head + head + head + head + plane, {"light[5].type: 5 lights; the pipeline has at most 4"}},
        {"[[light]]\ntype = \"spot\"\n" + plane, {"light[1].type: expected one of directional, point"}},
        {"[[light]]\ntype = \"directional\"\n" + plane, {"light[1].direction: missing"}},
        {"[[light]]\ntype = \"directional\"\ndirection = [0, 0, 0]\n" + plane, {"light[1].direction: must not be the zero"}},
        {"[[light]]\ntype = \"point\"\n" + plane, {"light[1].position: missing"}},
        {"[light]\ntype = \"point\"\n" + plane, {"light: expected [[light]] tables"}},
        {"[camera]\nwidth = 10\n[camera]\nheight = 3\n", {"bad.toml:3:"}},  // TOML syntax: a redefined table
        {head + plane + "[[material]]\nname = \"m\"\nks = 2\n", {"material[1].ks: 2 is out of range [0, 1]"}},
        {head + plane + "[[material]]\nname = \"m\"\n[[material]]\nname = \"m\"\n", {"material[2].name: a material named"}},
        {head + plane + "[[material]]\nks = 0\n", {"material[1].name: missing"}},
        {head + plane + "[[material]]\nname = \"m\"\nbump_map = \"a.png\"\nnormal_map = \"b.png\"\n",
         {"material[1].normal_map: give bump_map or normal_map"}},
        {head + plane + "[[material]]\nname = \"m\"\nnormal_map = \"procedural:grid\"\n",
         {"material[1].normal_map: procedural patterns are height maps"}},
        {head + plane + "[[material]]\nname = \"m\"\nbump_map = \"procedural:stone\"\n",
         {"material[1].bump_map: unknown procedural pattern \"stone\""}},
        {head + plane + "[[material]]\nname = \"m\"\nbump_map = { procedural = \"grid\", size = 4 }\n",
         {"material[1].bump_map.size: 4 is out of range [8, 4096]"}},
        {head + plane + "[[material]]\nname = \"m\"\nbump_map = { procedural = \"brick\", cells = 4 }\n",
         {"material[1].bump_map.cells: unknown key"}},
        {head + plane + "[[material]]\nname = \"m\"\ncolor = [1, 2, 0]\n", {"material[1].color: 2 is out of range"}},
        {"lights = 1\n" + head + plane, {"bad.toml:1:1: lights: unknown key"}},
    };
    for (const bad_case& c : cases) {
        write_text(dir / "bad.toml", c.text);
        const std::string message = error_of([&] { resolve(dir / "bad.toml"); });
        INFO(c.text << "\n-> " << message);
        CHECK(message.rfind(dir / "bad.toml", 0) == 0);  // the message starts with the file
        for (const std::string& e : c.expected) CHECK(message.find(e) != std::string::npos);
    }
}

TEST_CASE("bad files a scene refers to: user_error naming the scene, the key and the file") {
    scratch_dir dir;
    write_small_scene(dir);
    write_text(dir / "corrupt.png", "this is not a PNG file");
    write_text(dir / "empty.png", "");
    write_text(dir / "nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
    write_text(dir / "degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n");
    write_text(dir / "no_uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write_text(dir / "model.ply", "ply\n");
    write_image_file(dir / "grey.png", test::solid_rgb(4, 4, 9, 9, 9));
    image8 two_channel(4, 4, 2, 128);
    write_image_file(dir / "two.png", two_channel);
    const std::string head = "[[light]]\ntype = \"directional\"\ndirection = [0, 0, 1]\n";
    const auto with_material = [&](const std::string& m) {
        return head + "[[material]]\nname = \"m\"\n" + m + "[[object]]\ntype = \"plane\"\nmaterial = \"m\"\n";
    };
    const auto with_mesh = [&](const std::string& file, const std::string& extra = "") {
        return head + extra + "[[object]]\ntype = \"mesh\"\nfile = \"" + file + "\"\n";
    };
    const std::pair<std::string, std::vector<std::string>> cases[] = {
        {with_material("bump_map = \"missing.png\"\n"), {"bad.toml:6: material 'm' bump_map", "missing.png"}},
        {with_material("color_texture = \"corrupt.png\"\n"), {"material 'm' color_texture", "corrupt.png"}},
        {with_material("bump_map = \"empty.png\"\n"), {"material 'm' bump_map", "empty.png"}},
        {with_material("normal_map = \"two.png\"\n"), {"material 'm' normal_map", "two.png"}},
        {with_mesh("missing.obj"), {"bad.toml:4: object[1] 'mesh'", "missing.obj"}},
        {with_mesh("model.ply"), {"object[1]", "model.ply", "unsupported"}},
        {with_mesh("nan.obj"), {"object[1]", "nan.obj:3"}},
        {with_mesh("degenerate.obj"), {"object[1]", "degenerate"}},
        {with_mesh("no_uv.obj", "[[material]]\nname = \"m\"\nbump_map = \"grey.png\"\n") + "material = \"m\"\n",
         {"object[1]", "no_uv.obj has no texture coordinates", "'m'"}},
        {head + "[[light]]\ntype = \"point\"\nposition = [1, 1, 0]\n[[object]]\ntype = \"plane\"\n",
         {"object[1] 'plane'", "lies on point light 2"}},
        {head + "[[object]]\ntype = \"mesh\"\nfile = \"" + std::string("grey.png") + "\"\n", {"grey.png"}},
    };
    for (const auto& [text, expected] : cases) {
        write_text(dir / "bad.toml", text);
        const std::string message = error_of([&] { resolve(dir / "bad.toml"); });
        INFO(text << "\n-> " << message);
        CHECK(message.rfind(dir / "bad.toml", 0) == 0);
        for (const std::string& e : expected) CHECK(message.find(e) != std::string::npos);
    }
    // degenerate = "drop": dropped with a warning
    write_text(dir / "drop.toml", with_mesh("degenerate.obj") + "degenerate = \"drop\"\n");
    std::ostringstream warnings;
    const scene_data s = resolve_scene(dir / "drop.toml", run_parameters(), warnings);
    CHECK(s.triangles.size() == 1);
    CHECK(warnings.str().find("bumpsim: warning: ") != std::string::npos);
    CHECK(warnings.str().find("degenerate") != std::string::npos);
}

TEST_CASE("resolve_scene: a built-in name, else a file, else an error listing the names") {
    const std::string message = error_of([] { resolve("fig99"); });
    CHECK(message.find("--scene fig99") != std::string::npos);
    for (const char* name : {"fig11a", "fig15", "plane", "sphere"}) CHECK(message.find(name) != std::string::npos);
    scratch_dir dir;
    CHECK(error_of([&] { resolve(dir.path()); }).find("is a directory") != std::string::npos);
}

TEST_CASE("every built-in scene builds, with finite vertex attributes and the paper's sizes") {
    for (const std::string& name : builtin_scene_names()) {
        INFO(name);
        const scene_data s = resolve(name);
        CHECK(s.name == name);
        CHECK(s.width == 512);
        CHECK(s.height == 512);
        CHECK(s.light_count == 1);
        REQUIRE(s.objects.size() == 1);
        REQUIRE(s.bump_maps.size() == 1);
        CHECK(s.objects[0].bump_map == 0);
        CHECK(s.triangles.size() >= 12);
        CHECK(s.vertices.size() >= 24);
        for (const scene_triangle& t : s.triangles)
            for (uint32_t v : t.v) REQUIRE(v < s.vertices.size());
        check_vertices(s);
        const bool textured = name == "fig13" || name == "fig14" || name == "fig15";
        CHECK(s.color_maps.size() == (textured ? 1u : 0u));
        // the paper's sizes
        const int map = name == "fig11b" || name == "fig12b" || name == "fig13" || name == "fig14" || name == "fig15"
                            ? 512 : 256;
        CHECK(s.bump_maps[0].width == map);
        CHECK(s.bump_maps[0].height == (name == "fig15" ? 256 : map));
    }
}

TEST_CASE("plane and sphere are fig11a and fig12a") {
    for (const auto& [alias, figure] : {std::pair<const char*, const char*>{"plane", "fig11a"}, {"sphere", "fig12a"}}) {
        INFO(alias);
        const scene_data a = resolve(alias), f = resolve(figure);
        REQUIRE(a.vertices.size() == f.vertices.size());
        for (size_t i = 0; i < a.vertices.size(); ++i) REQUIRE(a.vertices[i].clip == f.vertices[i].clip);
        CHECK(a.bump_maps[0].texels.size() == f.bump_maps[0].texels.size());
    }
}

TEST_CASE("the sphere's poles and seam: no NaN, one pole vertex per segment, the seam repeats column 0") {
    const scene_data s = resolve("fig12a");
    check_vertices(s);
    size_t poles = 0, seam = 0;
    for (const scene_vertex& v : s.vertices) {
        if (std::hypot(v.normal.x, v.normal.y) == 0.0) ++poles;
        if (v.uv.x == 1.0) ++seam;
    }
    CHECK(poles == 2 * 96);     // one vertex per segment at each pole
    CHECK(seam == 48 - 1);      // u = 1 on every ring between the poles
    CHECK(s.triangles.size() == 2 * 96 + 2 * 96 * (48 - 2));
}

TEST_CASE("the example scene files in scenes/ build") {
    for (const char* file : {"two_lights.toml", "mesh_example.toml"}) {
        INFO(file);
        const scene_data s = resolve(std::string(SCENES_DIR) + "/" + file);
        CHECK(s.triangles.size() > 0);
        check_vertices(s);
    }
}

TEST_CASE("a bump map's polar texels and memory codes are each texel's own, in runs of equal texels too", "[scene]") {
    // runs of equal normals (what a flat map region gives), a zero whose sign differs, and single texels
    const glm::dvec3 flat{0.0, 0.0, 1.0}, tilted = glm::normalize(glm::dvec3(0.3, -0.2, 1.0));
    const glm::dvec3 negative_y = glm::normalize(glm::dvec3(0.4, -0.0, 1.0)), positive_y = glm::normalize(glm::dvec3(0.4, 0.0, 1.0));
    const std::vector<glm::dvec3> normals = {flat, flat, flat, tilted, tilted, flat, negative_y, positive_y,
                                             positive_y, negative_y, tilted, flat};
    const normal_map map = tangent_space_map("runs", 4, 3, normals);
    REQUIRE(map.texels.size() == normals.size());
    texture_options o;
    o.phi_bits = 9;
    o.theta_bits = 7;
    const encoded_texture t = encode_normal_map(map, o);
    for (size_t i = 0; i < normals.size(); ++i) {
        INFO("texel " << i);
        const polar own = to_polar(normals[i]);
        CHECK(std::memcmp(&map.texels[i], &own, sizeof own) == 0);  // the same bits
        const polar_encoding::code c = t.encoding.encode(own);
        const uint8_t* bytes = &t.bytes[t.offset(static_cast<int>(i % 4), static_cast<int>(i / 4))];
        CHECK(static_cast<uint32_t>(bytes[0] | bytes[1] << 8) == (c.phi | c.theta << 9));
    }
    CHECK(std::signbit(map.texels[6].phi) != std::signbit(map.texels[7].phi));  // -0 and +0 kept apart
}
