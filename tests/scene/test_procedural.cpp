// The paper's procedural textures and the world map.
#include "model/surface/procedural_textures.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace bumpsim;

namespace {

void check_range(const float_image& h) {
    for (float v : h.values) {
        REQUIRE(v >= 0.0f);
        REQUIRE(v <= 1.0f);
    }
}

double fraction_below(const float_image& h, float level) {
    return double(std::count_if(h.values.begin(), h.values.end(), [&](float v) { return v < level; })) / h.values.size();
}

}  // namespace

TEST_CASE("grid bump maps: raised lines on the cell edges, flat cells, tiling") {
    for (int size : {256, 512}) {
        const float_image h = grid_height_map(size);
        REQUIRE(h.width == size);
        check_range(h);
        const int pitch = size / 8;
        CHECK(h.at(pitch / 2, pitch / 2) == 0.0f);               // cell centre
        CHECK(h.at(pitch, pitch / 2) == 1.0f);                   // on a line's centre
        CHECK(h.at(pitch / 2, 2 * pitch) == 1.0f);
        CHECK(h.at(1, 37) == h.at(size - 1, 37));                // the line at 0 is symmetric across the wrap
        CHECK(fraction_below(h, 0.01f) > 0.7);
    }
    CHECK(grid_height_map(256).values == grid_height_map(256).values);  // deterministic
}

TEST_CASE("wooden fence and bricks: deterministic, heights in range, features present") {
    const procedural_surface f1 = wooden_fence(256), f2 = wooden_fence(256);
    CHECK(f1.color.values == f2.color.values);
    CHECK(f1.height.values == f2.height.values);
    check_range(f1.height);
    CHECK(f1.height.at(0, 128) < 0.05f);                     // the gap between planks
    CHECK(f1.height.at(21, 128) == Approx(0.7).margin(0.05));  // a plank
    CHECK(f1.height.at(21, 60) == Approx(1.0).margin(0.05));   // a rail
    const procedural_surface b = brick_wall(512);
    check_range(b.height);
    CHECK(b.color.channels == 4);
    CHECK(b.height.at(0, 10) == Approx(0.1).margin(0.02));    // mortar on the tile's edge
    CHECK(b.height.at(32, 16) > 0.9f);                        // middle of a brick
    CHECK(fraction_below(b.height, 0.5f) > 0.05);
    CHECK(fraction_below(b.height, 0.5f) < 0.45);
}

TEST_CASE("world map stand-in: land and sea, polar ice") {
    const procedural_surface w = world_stand_in(512, 256);
    REQUIRE(w.height.width == 512);
    REQUIRE(w.height.height == 256);
    check_range(w.height);
    const double sea = double(std::count(w.height.values.begin(), w.height.values.end(), 0.0f)) / w.height.values.size();
    CHECK(sea == Approx(0.65).margin(0.001));
    CHECK(w.color.at(100, 2, 2) > 230);  // ice
}

TEST_CASE("Earth heights from colour: sea is 0, land 0.2 + 0.8 luminance, box-filtered") {
    image8 sea(4, 4, 3);
    for (size_t i = 0; i < sea.values.size(); i += 3) sea.values[i + 2] = 120;
    const float_image hs = height_from_earth_colour(sea);
    for (float v : hs.values) CHECK(v == 0.0f);
    const image8 grey(4, 4, 3, 100);
    const float_image hg = height_from_earth_colour(grey);
    for (float v : hg.values) CHECK(v == Approx(0.2 + 0.8 * 100.0 / 255.0).epsilon(1e-6));
    CHECK_THROWS(height_from_earth_colour(image8(4, 4, 1)));
}
