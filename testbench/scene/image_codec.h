// OpenImageIO behind a small interface, in a shared module (libbumpsim_oiio.so) loaded with
// dlopen() on the first image read, write, comparison or resize. Debian's OpenImageIO pulls in
// about 266 shared libraries (OpenCV, ffmpeg, GDAL, ...) whose loading costs ~0.4 s; commands
// and runs that touch no image file never pay it (README.md, "Speed").
//
// The module is looked up beside the executable (/proc/self/exe), then in ../lib/bumpsim/
// relative to it, then at its build-tree path (so that test executables in subfolders find it).
// The interface reports failures as strings (no exception crosses the module boundary); the
// callers (image_files.cpp, image_compare.cpp, world_map.cpp) turn them into user_errors.
#pragma once

#include "model/surface/image.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace bumpsim {

// ImageBufAlgo::compare over R, G, B of two 8-bit images of equal size, in [0, 1] units.
struct codec_comparison {
    double rms_error = 0.0, mean_error = 0.0, max_error = 0.0;
    int max_x = 0, max_y = 0, max_channel = 0;
    uint64_t warnings = 0;  // pixels over the warning threshold
};

class image_codec {
public:
    virtual ~image_codec() = default;
    // Each returns "" on success, the reason otherwise (without the file's name).
    // The first subimage as floats ("cannot read image: ...", "image has zero size", ...).
    // `bytes`/`size`: an encoded image in memory, its format from `path`'s extension.
    virtual std::string read(const std::string& path, const void* bytes, std::size_t size,
                             float_image& out) const = 0;
    // An 8-bit file, the format from `path`'s extension.
    virtual std::string write(const std::string& path, const image8& image) const = 0;
    virtual std::string compare_rgb(const image8& a, const image8& b, float fail_threshold,
                                    float warn_threshold, codec_comparison& out) const = 0;
    // Box-filter resample of `in` onto `out` (already sized), single-threaded.
    virtual std::string resize_box(const float_image& in, float_image& out) const = 0;
};

// The module, loaded on first call (thread-safe). Throws user_error naming the paths tried when
// it cannot be loaded.
const image_codec& image_codec_module();
// Whether this process has loaded it (for tests and the start-up figures).
bool image_codec_loaded();

}  // namespace bumpsim

// The module's one exported symbol.
extern "C" const bumpsim::image_codec* bumpsim_image_codec_v1();
