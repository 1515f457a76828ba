// Image files through OpenImageIO: formats, bit depths, channel counts, errors.
#include "testbench/scene/image_files.h"
#include "testbench/scene/surface_maps.h"
#include "model/errors.h"
#include "tests/scene/scene_test_support.h"

#include <catch2/catch.hpp>

#include <OpenImageIO/imagebuf.h>

#include <glm/geometric.hpp>

#include <sys/stat.h>

#include <cmath>

using namespace bumpsim;
using bumpsim::test::scratch_dir;

namespace {

// A file written straight through OIIO in the given pixel type (the tests' own writer).
void write_with_oiio(const std::string& path, const float_image& img, OIIO::TypeDesc type) {
    OIIO::ImageSpec spec(img.width, img.height, img.channels, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec, const_cast<float*>(img.values.data()));
    REQUIRE(buf.write(path, type));
}

float_image gradient(int w, int h, int channels) {
    float_image img(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) img.at(x, y, c) = float(x + 2 * y + c) / float(w + 2 * h + channels);
    return img;
}

}  // namespace

TEST_CASE("8-bit PNG round trip, every channel count, atomic write") {
    scratch_dir dir;
    for (int channels = 1; channels <= 4; ++channels) {
        image8 img(5, 3, channels);
        for (size_t i = 0; i < img.values.size(); ++i) img.values[i] = uint8_t(i * 7);
        const std::string path = dir.file("c" + std::to_string(channels) + ".png");
        write_image_file(path, img);
        const image8 back = read_image8_file(path);
        CHECK(back.channels == channels);
        CHECK(back.values == img.values);
        struct stat st {};
        REQUIRE(::stat(path.c_str(), &st) == 0);
        CHECK((st.st_mode & 0044) != 0);  // a normal file's mode, not mkstemps' 0600
    }
    CHECK_THROWS_AS(write_image_file(dir.file("nothing.png"), image8()), user_error);
    CHECK_THROWS_AS(write_image_file(dir.file("no_dir/x.png"), test::solid_rgb(2, 2, 0, 0, 0)), user_error);
}

TEST_CASE("16-bit PNG and TIFF, half and float EXR, JPEG: values normalised as documented") {
    scratch_dir dir;
    const float_image img = gradient(6, 4, 3);
    struct format {
        const char* name;
        OIIO::TypeDesc type;
        double tolerance;
    };
    const format formats[] = {{"g16.png", OIIO::TypeDesc::UINT16, 0.5 / 65535 + 1e-7},
                              {"g16.tif", OIIO::TypeDesc::UINT16, 0.5 / 65535 + 1e-7},
                              {"gf.tif", OIIO::TypeDesc::FLOAT, 0.0},
                              {"gf.exr", OIIO::TypeDesc::FLOAT, 0.0},
                              {"gh.exr", OIIO::TypeDesc::HALF, 1e-3},
                              {"g8.jpg", OIIO::TypeDesc::UINT8, 0.06}};
    for (const format& f : formats) {
        INFO(f.name);
        write_with_oiio(dir.file(f.name), img, f.type);
        const float_image back = read_image_file(dir.file(f.name));
        REQUIRE(back.width == 6);
        REQUIRE(back.channels == 3);
        for (size_t i = 0; i < img.values.size(); ++i) REQUIRE(std::abs(back.values[i] - img.values[i]) <= f.tolerance);
    }
}

TEST_CASE("float heights keep values beyond [0, 1]") {
    scratch_dir dir;
    float_image h(4, 4, 1);
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y) h.at(x, y) = float(3.0 * x - 2.0);
    write_with_oiio(dir.file("h.exr"), h, OIIO::TypeDesc::FLOAT);
    const float_image back = read_image_file(dir.file("h.exr"));
    CHECK(back.at(0, 0) == -2.0f);
    CHECK(back.at(3, 0) == 7.0f);
    // as a bump map: dh/du = 3 per texel in the interior, scale 1
    material m;
    m.bump = bump_kind::height;
    m.bump_map.path = dir.file("h.exr");
    bump_map_options o;
    o.encoding = {12, 12};
    const polar_bump_map map = load_bump_map(m, o);
    CHECK(std::abs(map.texel(1, 1).theta - std::atan(3.0)) <= map.encoding.theta_step());
}

TEST_CASE("missing, empty, corrupt and unsupported image files are user errors naming the file") {
    scratch_dir dir;
    CHECK_THROWS_WITH(read_image_file(dir.file("none.png")), Catch::Contains("none.png") && Catch::Contains("no such"));
    test::write_text(dir.file("empty.png"), "");
    CHECK_THROWS_WITH(read_image_file(dir.file("empty.png")), Catch::Contains("empty.png"));
    test::write_text(dir.file("corrupt.png"), "\x89PNG\r\n\x1a\n this is not a PNG body");
    CHECK_THROWS_WITH(read_image_file(dir.file("corrupt.png")), Catch::Contains("corrupt.png"));
    test::write_text(dir.file("text.xyz"), "hello");
    CHECK_THROWS_WITH(read_image_file(dir.file("text.xyz")), Catch::Contains("text.xyz"));
    CHECK_THROWS_AS(read_image_file(dir.path()), user_error);  // a folder
    texture_ref t;
    t.encoded = {1, 2, 3};
    t.mime_type = "image/png";
    t.description = "model.glb image 0";
    CHECK_THROWS_WITH(read_texture(t), Catch::Contains("model.glb image 0"));
}

TEST_CASE("a normal map needs three channels; a grey one is a user error") {
    scratch_dir dir;
    write_image_file(dir.file("grey.png"), image8(4, 4, 1, 128));
    material m;
    m.bump = bump_kind::normal;
    m.bump_map.path = dir.file("grey.png");
    m.bump_map.description = "grey.png";
    CHECK_THROWS_WITH(load_bump_map(m), Catch::Contains("grey.png") && Catch::Contains("needs RGB"));
}
