#include "testbench/scene/world_map.h"

#include "model/errors.h"
#include "testbench/scene/image_files.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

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
    OIIO::ImageSpec spec(in.width, in.height, in.channels, OIIO::TypeDesc::FLOAT);
    const OIIO::ImageBuf src(spec, const_cast<float*>(in.values.data()));
    float_image out(width, height, in.channels);
    OIIO::ImageSpec out_spec(width, height, in.channels, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf dst(out_spec, out.values.data());
    if (!OIIO::ImageBufAlgo::resize(dst, src, "box", 0.0f, OIIO::ROI::All(), /*nthreads=*/1))
        throw user_error("cannot resize the Earth image: " + dst.geterror());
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
