// The world map of Fig. 15: the Earth image Debian's xplanet-images package ships
// (/usr/share/xplanet/images/earth.jpg, 2048 x 1024 lat-long), resized to the map size, with a
// height derived from its colours (height_from_earth_colour: sea 0, land 0.2 + 0.8 luminance);
// a procedural stand-in (world_stand_in) when the file is absent.
#pragma once

#include "model/surface/procedural_textures.h"

#include <string>

namespace bumpsim {

constexpr const char* xplanet_earth_image = "/usr/share/xplanet/images/earth.jpg";

struct world_map {
    procedural_surface surface;  // colour RGBA8 and height, width x height
    std::string source;          // the image file used, or "procedural stand-in"
};

// `image_path` empty: the xplanet image, or the stand-in when it is not installed. A given path
// that does not exist, or an image that cannot be read, is a user_error (no silent stand-in).
world_map load_world_map(int width = 512, int height = 256, const std::string& image_path = "");

}  // namespace bumpsim
