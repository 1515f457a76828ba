// Helpers for tests/scene: a scratch folder per test, small files, base64 for embedded glTF data.
#pragma once

#include "model/surface/image.h"
#include "tests/support/scratch_files.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim::test {


void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes);
std::vector<uint8_t> read_bytes(const std::string& path);
std::string base64(const std::vector<uint8_t>& bytes);

// Little-endian bytes of floats / 16-bit indices, appended.
void append_floats(std::vector<uint8_t>& out, const std::vector<float>& values);
void append_u16(std::vector<uint8_t>& out, const std::vector<uint16_t>& values);

// A w x h RGB image of one colour.
image8 solid_rgb(int w, int h, uint8_t r, uint8_t g, uint8_t b);

}  // namespace bumpsim::test
