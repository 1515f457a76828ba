#include "tests/scene/scene_test_support.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace bumpsim::test {

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        out += digits[n >> 18 & 63];
        out += digits[n >> 12 & 63];
        out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
}

void append_floats(std::vector<uint8_t>& out, const std::vector<float>& values) {
    for (float f : values) {
        uint8_t b[4];
        std::memcpy(b, &f, 4);
        out.insert(out.end(), b, b + 4);
    }
}

void append_u16(std::vector<uint8_t>& out, const std::vector<uint16_t>& values) {
    for (uint16_t v : values) {
        out.push_back(uint8_t(v & 0xff));
        out.push_back(uint8_t(v >> 8));
    }
}

image8 solid_rgb(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
    image8 img(w, h, 3);
    for (size_t i = 0; i < img.values.size(); i += 3) {
        img.values[i] = r;
        img.values[i + 1] = g;
        img.values[i + 2] = b;
    }
    return img;
}

}  // namespace bumpsim::test
