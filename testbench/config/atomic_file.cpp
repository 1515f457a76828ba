#include "testbench/config/atomic_file.h"

#include "model/errors.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

namespace bumpsim {

namespace {

// Reserves a fresh name beside `path` (O_EXCL, mode 0666 & ~umask like any new file).
std::string create_temp_beside(const std::string& path) {
    static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
    std::random_device entropy;  // only the temporary name is random, never the content
    std::mt19937 pick(entropy() ^ static_cast<unsigned>(::getpid()));
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = path + ".tmp.";
        for (int i = 0; i < 6; ++i) name += digits[pick() % 36];
        const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return name;
        }
        if (errno != EEXIST)
            throw user_error(path + ": cannot create output file: " + std::strerror(errno));
    }
    throw user_error(path + ": cannot create a temporary file beside it");
}

}  // namespace

atomic_output_file::atomic_output_file(std::string path)
    : path_(std::move(path)), temp_path_(create_temp_beside(path_)) {
    out_.open(temp_path_, std::ios::binary | std::ios::trunc);
    if (!out_) {
        std::remove(temp_path_.c_str());
        throw user_error(path_ + ": cannot open output file: " + std::strerror(errno));
    }
}

atomic_output_file::~atomic_output_file() {
    if (committed_) return;
    out_.close();
    std::remove(temp_path_.c_str());
}

void atomic_output_file::commit() {
    out_.flush();
    const bool written = static_cast<bool>(out_);
    out_.close();
    if (!written || out_.fail())
        throw user_error(path_ + ": write failed: " + std::strerror(errno));  // ~ removes temp
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0)
        throw user_error(path_ + ": cannot rename " + temp_path_ + " onto it: " +
                         std::strerror(errno));
    committed_ = true;
}

}  // namespace bumpsim
