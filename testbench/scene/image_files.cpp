#include "testbench/scene/image_files.h"

#include "testbench/scene/image_codec.h"
#include "testbench/scene/png_writer.h"
#include "model/errors.h"
#include "testbench/config/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace bumpsim {
namespace {

// A failure of the image module, as a user_error naming `what`.
void check(const std::string& error, const std::string& what) {
    if (!error.empty()) throw user_error(what + ": " + error);
}

std::string extension_of(const std::string& path) {
    const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    return path.substr(dot + 1);
}

bool has_png_extension(const std::string& path) {
    std::string ext = extension_of(path);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == "png";
}

// A fresh, empty file beside `path` that keeps its extension (OIIO picks the format by name).
std::string temp_name_beside(const std::string& path) {
    const std::string ext = extension_of(path);
    std::string pattern = path + ".tmp.XXXXXX" + (ext.empty() ? "" : "." + ext);
    std::unique_ptr<char[]> buf(new char[pattern.size() + 1]);
    std::memcpy(buf.get(), pattern.c_str(), pattern.size() + 1);
    const int fd = ::mkstemps(buf.get(), ext.empty() ? 0 : int(ext.size() + 1));
    if (fd < 0) throw user_error(path + ": cannot create output file: " + std::strerror(errno));
    ::close(fd);
    return buf.get();
}

}  // namespace

float_image read_image_file(const std::string& path) {
    require_input_file(path, "an image file");
    float_image out;
    check(image_codec_module().read(path, nullptr, 0, out), path);
    return out;
}

float_image read_texture(const texture_ref& t) {
    const std::string what = t.description.empty() ? t.path : t.description;
    if (!t.encoded.empty()) {
        std::string name = "embedded";
        if (t.mime_type == "image/png") name += ".png";
        else if (t.mime_type == "image/jpeg") name += ".jpg";
        else if (!extension_of(t.description).empty()) name += "." + extension_of(t.description);
        else throw user_error(what + ": embedded image of unknown type '" + t.mime_type + "'");
        float_image out;
        check(image_codec_module().read(name, t.encoded.data(), t.encoded.size(), out), what);
        return out;
    }
    if (t.path.empty()) throw user_error(what + ": no image given");
    try {
        require_input_file(t.path, "an image file");
    } catch (const user_error& e) {
        throw user_error(what + ": " + e.what());
    }
    float_image out;
    check(image_codec_module().read(t.path, nullptr, 0, out), what);
    return out;
}

image8 read_image8_file(const std::string& path) {
    const float_image f = read_image_file(path);
    image8 out(f.width, f.height, f.channels);
    for (size_t i = 0; i < f.values.size(); ++i) out.values[i] = to_unorm8(f.values[i]);
    return out;
}

void write_image_file(const std::string& path, const image8& image) {
    if (image.empty() || image.channels > 4 ||
        image.values.size() != size_t(image.width) * image.height * image.channels)
        throw user_error(path + ": nothing to write (empty or malformed image)");
    write_image_file(path, image8_view(image));
}

void write_image_file(const std::string& path, const image8_view& image) {
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0 || image.channels > 4 ||
        image.pixel_bytes < image.channels || !image.data)
        throw user_error(path + ": nothing to write (empty or malformed image)");
    const bool png = has_png_extension(path);
    const image_codec* codec = png ? nullptr : &image_codec_module();  // loaded before the temporary is made
    const std::string temp = temp_name_beside(path);
    const std::string why = png ? write_png(temp, image) : codec->write(temp, packed(image));
    if (!why.empty()) {
        std::remove(temp.c_str());
        throw user_error(path + ": cannot write image: " + why);
    }
    const mode_t mask = ::umask(0);  // a new file's usual mode, not mkstemps' 0600
    ::umask(mask);
    ::chmod(temp.c_str(), 0666 & ~mask);
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(temp.c_str());
        throw user_error(path + ": cannot rename " + temp + " onto it: " + why);
    }
}

}  // namespace bumpsim
