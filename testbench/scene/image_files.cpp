#include "testbench/scene/image_files.h"

#include "model/errors.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace bumpsim {
namespace {

float_image from_buffer(OIIO::ImageBuf& buf, const std::string& what) {
    if (!buf.read(0, 0, /*force=*/true, OIIO::TypeDesc::FLOAT)) {
        std::string why = buf.geterror();
        if (why.empty()) why = "unreadable or unsupported image";
        throw user_error(what + ": cannot read image: " + why);
    }
    const OIIO::ImageSpec& spec = buf.spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw user_error(what + ": image has zero size");
    float_image out(spec.width, spec.height, spec.nchannels);
    OIIO::ROI roi = buf.roi();
    roi.zend = roi.zbegin + 1;  // a volume image: its first slice
    if (!buf.get_pixels(roi, OIIO::TypeDesc::FLOAT, out.values.data()))
        throw user_error(what + ": cannot read pixels: " + buf.geterror());
    return out;
}

// Alpha as the file stores it (unassociated in PNG, TIFF): OIIO would premultiply by default.
OIIO::ImageSpec read_config() {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

bool is_regular_file(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string extension_of(const std::string& path) {
    const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    return path.substr(dot + 1);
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
    if (!is_regular_file(path)) throw user_error(path + ": no such image file");
    const OIIO::ImageSpec config = read_config();
    OIIO::ImageBuf buf(path, 0, 0, nullptr, &config);
    return from_buffer(buf, path);
}

float_image read_texture(const texture_ref& t) {
    const std::string what = t.description.empty() ? t.path : t.description;
    if (!t.encoded.empty()) {
        std::string name = "embedded";
        if (t.mime_type == "image/png") name += ".png";
        else if (t.mime_type == "image/jpeg") name += ".jpg";
        else if (!extension_of(t.description).empty()) name += "." + extension_of(t.description);
        else throw user_error(what + ": embedded image of unknown type '" + t.mime_type + "'");
        OIIO::Filesystem::IOMemReader reader(t.encoded.data(), t.encoded.size());
        const OIIO::ImageSpec config = read_config();
        OIIO::ImageBuf buf(name, 0, 0, nullptr, &config, &reader);
        return from_buffer(buf, what);
    }
    if (t.path.empty()) throw user_error(what + ": no image given");
    if (!is_regular_file(t.path)) throw user_error(what + ": no such image file " + t.path);
    const OIIO::ImageSpec config = read_config();
    OIIO::ImageBuf buf(t.path, 0, 0, nullptr, &config);
    return from_buffer(buf, what);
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
    const std::string temp = temp_name_beside(path);
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    if (image.channels == 4) spec.alpha_channel = 3;
    spec.attribute("oiio:UnassociatedAlpha", 1);  // the bytes as given, not divided by alpha
    OIIO::ImageBuf buf(spec, const_cast<uint8_t*>(image.values.data()));
    if (!buf.write(temp, OIIO::TypeDesc::UINT8)) {
        const std::string why = buf.geterror();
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
