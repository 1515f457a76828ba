#include "testbench/scene/world_map.h"

#include "testbench/scene/image_codec.h"
#include "testbench/scene/image_files.h"
#include "model/errors.h"
#include "testbench/scene/image_files.h"


#include <sys/stat.h>

namespace bumpsim {
namespace {

bool exists(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
}

// Resamples to width x height with a box filter (area average; single-threaded, deterministic).
float_image resized(const float_image& in, int width, int height) {
    if (in.width == width && in.height == height) return in;
    float_image out(width, height, in.channels);
    const std::string why = image_codec_module().resize_box(in, out);
    if (!why.empty()) throw user_error("cannot resize the Earth image: " + why);
    return out;
}

}  // namespace

world_map load_world_map(int width, int height, const std::string& image_path) {
    if (width < 8 || height < 8) throw user_error("world map: size must be at least 8 x 8");
    const std::string path = image_path.empty() ? xplanet_earth_image : image_path;
    if (image_path.empty() && !exists(path)) return {world_stand_in(width, height), "procedural stand-in"};
    const float_image earth = read_image_file(path);
    if (earth.channels < 3) throw user_error(path + ": the Earth image needs RGB channels");
    world_map w;
    w.surface.color = to_rgba8(resized(earth, width, height));
    try {
        w.surface.height = height_from_earth_colour(w.surface.color);
    } catch (const user_error& e) {
        throw user_error(path + ": " + e.what());
    }
    w.source = path;
    return w;
}

}  // namespace bumpsim
