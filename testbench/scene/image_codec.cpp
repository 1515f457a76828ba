#include "testbench/scene/image_codec.h"

#include "model/errors.h"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <string>
#include <vector>

namespace bumpsim {
namespace {

const char module_name[] = "libbumpsim_oiio.so";
std::atomic<bool> loaded{false};

std::string executable_dir() {
    char path[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
    if (n <= 0) return "";
    const std::string exe(path, static_cast<std::size_t>(n));
    const std::size_t slash = exe.find_last_of('/');
    return slash == std::string::npos ? "" : exe.substr(0, slash);
}

const image_codec* load_module() {
    std::vector<std::string> candidates;
    const std::string dir = executable_dir();
    if (!dir.empty()) {
        candidates.push_back(dir + "/" + module_name);
        candidates.push_back(dir + "/../lib/bumpsim/" + module_name);
    }
    candidates.push_back(BUMPSIM_IMAGE_MODULE_BUILD_PATH);
    std::string tried;
    for (const std::string& path : candidates) {
        if (::access(path.c_str(), R_OK) != 0) {
            tried += "\n  " + path + ": not found";
            continue;
        }
        void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            tried += "\n  " + path + ": " + ::dlerror();
            continue;
        }
        using entry = const image_codec* (*)();
        const auto get = reinterpret_cast<entry>(::dlsym(handle, "bumpsim_image_codec_v1"));
        if (!get) {
            tried += "\n  " + path + ": no bumpsim_image_codec_v1 in it";
            continue;
        }
        loaded = true;
        return get();  // the handle stays open for the life of the process
    }
    throw user_error(std::string("cannot load the image module ") + module_name +
                     " (images are read and written through it); tried:" + tried);
}

}  // namespace

const image_codec& image_codec_module() {
    static const image_codec* codec = load_module();
    return *codec;
}

bool image_codec_loaded() { return loaded; }

}  // namespace bumpsim
