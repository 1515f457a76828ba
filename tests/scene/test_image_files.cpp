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
#include <fstream>
#include <iterator>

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

namespace {

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Rows that make each of libpng's five filters the best somewhere: noise (None), horizontal and
// vertical ramps (Sub, Up), a smooth 2-D ramp (Average, Paeth), flat runs and ties.
image8 filter_test_image(int w, int h, int channels, uint32_t seed) {
    image8 img(w, h, channels);
    uint32_t z = seed;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) {
                z = z * 1664525u + 1013904223u;
                const int band = (y / 3 + c) % 6;
                uint8_t v = 0;
                switch (band) {
                    case 0: v = uint8_t(z >> 24); break;               // noise
                    case 1: v = uint8_t(5 * x + c); break;             // along the row
                    case 2: v = uint8_t(7 * y + c); break;             // down the columns
                    case 3: v = uint8_t(3 * x + 2 * y + (z >> 30)); break;  // both, a little noise
                    case 4: v = uint8_t(x * y / 3); break;
                    default: v = uint8_t(200 + c); break;              // flat
                }
                img.at(x, y, c) = v;
            }
    return img;
}

}  // namespace

TEST_CASE("PNG bytes equal OpenImageIO's for the same pixels, whatever filter each row takes") {
    // write_png chooses each row's filter itself (testbench/scene/png_writer.cpp) and must
    // choose as libpng does inside OpenImageIO's writer: the files are compared byte for byte.
    scratch_dir dir;
    struct shape {
        int w, h;
    };
    const shape shapes[] = {{1, 1}, {1, 9}, {9, 1}, {2, 2}, {17, 13}, {64, 48}, {257, 31}};
    int case_number = 0;
    for (const shape& s : shapes)
        for (int channels = 1; channels <= 4; ++channels) {
            const image8 img = filter_test_image(s.w, s.h, channels, 12345u + case_number);
            INFO(s.w << " x " << s.h << ", " << channels << " channel(s)");
            const std::string ours = dir.file("ours" + std::to_string(case_number) + ".png");
            const std::string theirs = dir.file("oiio" + std::to_string(case_number) + ".png");
            ++case_number;
            write_image_file(ours, img);
            OIIO::ImageSpec spec(img.width, img.height, img.channels, OIIO::TypeDesc::UINT8);
            spec.attribute("oiio:UnassociatedAlpha", 1);  // alpha as stored, as write_png keeps it
            OIIO::ImageBuf buf(spec, const_cast<uint8_t*>(img.values.data()));
            REQUIRE(buf.write(theirs));
            CHECK(file_bytes(ours) == file_bytes(theirs));
            CHECK(read_image8_file(ours).values == img.values);
        }
}

TEST_CASE("a PNG from a view of wider pixels: the RGB of RGBA words, the same file as the packed image") {
    scratch_dir dir;
    const image8 rgba = filter_test_image(40, 30, 4, 777u);
    image8 rgb(40, 30, 3);
    for (size_t p = 0; p < size_t(40 * 30); ++p)
        for (int c = 0; c < 3; ++c) rgb.values[p * 3 + c] = rgba.values[p * 4 + c];
    write_image_file(dir.file("view.png"), image8_view(40, 30, 3, 4, rgba.values.data()));
    write_image_file(dir.file("packed.png"), rgb);
    CHECK(file_bytes(dir.file("view.png")) == file_bytes(dir.file("packed.png")));
    CHECK(read_image8_file(dir.file("view.png")).values == rgb.values);
    write_image_file(dir.file("view.tif"), image8_view(40, 30, 3, 4, rgba.values.data()));  // another format
    CHECK(read_image8_file(dir.file("view.tif")).values == rgb.values);
    CHECK_THROWS_AS(write_image_file(dir.file("bad.png"), image8_view(40, 30, 4, 3, rgba.values.data())), user_error);
}
