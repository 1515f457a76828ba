// Fig. 15's world map: the xplanet Earth image, or the stand-in.
#include "model/errors.h"
#include "testbench/scene/world_map.h"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>

using namespace bumpsim;

TEST_CASE("world map: the xplanet Earth image when installed, else the stand-in") {
    const world_map w = load_world_map(512, 256);
    CHECK(w.surface.color.width == 512);
    CHECK(w.surface.height.height == 256);
    struct stat st {};
    if (::stat(xplanet_earth_image, &st) == 0) {
        CHECK(w.source == xplanet_earth_image);
        const double sea = double(std::count(w.surface.height.values.begin(), w.surface.height.values.end(), 0.0f)) /
                           w.surface.height.values.size();
        CHECK(sea > 0.4);  // most of the Earth is sea (box filter shrinks exact zeros a little)
        CHECK(sea < 0.8);
    } else {
        CHECK(w.source == "procedural stand-in");
    }
    CHECK_THROWS_AS(load_world_map(512, 256, "/nonexistent/earth.jpg"), user_error);
}
