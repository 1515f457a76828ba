// PNG output through libpng, in this process: writing frame.png does not load OpenImageIO's
// shared libraries (testbench/scene/image_codec.h), which cost a `bumpsim run` most of its
// start-up. The bytes are those OpenImageIO 2.4 writes for the same image (8-bit gray, gray +
// alpha, RGB or RGBA, zlib level 6 with the default strategy, libpng's default filters, an oFFs
// chunk of 0, 0 pixels), so
// that an image is the same file whichever writer made it (tests/regression holds its hash).
#pragma once

#include "model/surface/image.h"

#include <string>

namespace bumpsim {

// "" on success, the reason otherwise (without the file's name).
std::string write_png(const std::string& path, const image8& image);

}  // namespace bumpsim
