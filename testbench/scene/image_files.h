// Image files through OpenImageIO: textures, height and normal maps in (PNG, JPEG, TIFF, EXR and
// whatever else the installed OIIO reads; 8-bit, 16-bit, half and float; any channel count), and
// 8-bit frames out. Every failure is a user_error naming the file (exit 2).
#pragma once

#include "model/surface/image.h"
#include "model/surface/material.h"
#include "testbench/scene/png_writer.h"

#include <string>

namespace bumpsim {

// The whole first subimage as floats: integer formats normalised to [0, 1] (8-bit v -> v / 255,
// 16-bit v -> v / 65535), float formats as stored. Throws user_error for a missing file, one OIIO
// cannot read (corrupt, unsupported format), or an image of zero size.
float_image read_image_file(const std::string& path);

// A texture a model refers to: its file, or its embedded bytes (the format from mime_type:
// image/png, image/jpeg, or the extension of `description`). Errors name t.description.
float_image read_texture(const texture_ref& t);

// An 8-bit file, channels as stored (for comparing frames). Same errors as read_image_file.
image8 read_image8_file(const std::string& path);

// Writes `image` (1..4 channels, 8-bit) to `path`, the format from its extension (png, tif,
// jpg, exr, ...). Written to a temporary file beside it and renamed, so that `path` is either
// complete or untouched. Throws user_error when it cannot.
void write_image_file(const std::string& path, const image8& image);
// The same for pixels in memory (a framebuffer's RGB without a copy when `path` is a PNG).
void write_image_file(const std::string& path, const image8_view& image);

}  // namespace bumpsim
