#include "testbench/config/atomic_file.h"

#include "model/errors.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <array>
#include <atomic>
#include <random>
#include <sstream>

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

// The paths removed on an interrupt: fixed slots, so that the handler touches no allocator.
constexpr int interrupt_slots = 256;
struct interrupt_slot {
    std::atomic<int> state{0};  // 0 free, 1 being filled, 2 armed
    // Initialised too, so that the array is constant-initialised (zero pages, left untouched)
    // and not filled slot by slot at start-up.
    char path[PATH_MAX]{};
};
std::array<interrupt_slot, interrupt_slots> interrupt_paths;
// The child processes terminated on an interrupt (sweep workers); 0 = a free slot.
std::array<std::atomic<pid_t>, interrupt_slots> interrupt_children{};

void remove_interrupted(int sig) {
    for (auto& c : interrupt_children)
        if (const pid_t pid = c.load(); pid > 0) ::kill(pid, SIGTERM);
    for (auto& s : interrupt_paths)
        if (s.state.load() == 2) ::unlink(s.path);
    for (auto& s : interrupt_paths)
        if (s.state.load() == 2) ::rmdir(s.path);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

void install_interrupt_handlers() {
    static const bool installed = [] {
        for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction old {};
            if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
            struct sigaction act {};
            act.sa_handler = remove_interrupted;
            ::sigemptyset(&act.sa_mask);
            for (int other : {SIGINT, SIGTERM, SIGHUP}) ::sigaddset(&act.sa_mask, other);
            ::sigaction(sig, &act, nullptr);
        }
        return true;
    }();
    (void)installed;
}

bool written_directly(mode_t mode) { return S_ISCHR(mode) || S_ISBLK(mode) || S_ISFIFO(mode); }

}  // namespace

removed_on_interrupt::removed_on_interrupt(const std::string& path) {
    if (path.size() >= PATH_MAX) return;
    install_interrupt_handlers();
    for (int i = 0; i < interrupt_slots; ++i) {
        int expected = 0;
        if (!interrupt_paths[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(interrupt_paths[i].path, path.c_str(), path.size() + 1);
        interrupt_paths[i].state.store(2);
        slot_ = i;
        return;
    }
}

void removed_on_interrupt::release() {
    if (slot_ >= 0) interrupt_paths[slot_].state.store(0);
    slot_ = -1;
}

terminated_on_interrupt::terminated_on_interrupt(pid_t pid) {
    install_interrupt_handlers();
    for (int i = 0; i < interrupt_slots; ++i) {
        pid_t expected = 0;
        if (interrupt_children[i].compare_exchange_strong(expected, pid)) {
            slot_ = i;
            return;
        }
    }
}

void terminated_on_interrupt::release() {
    if (slot_ >= 0) interrupt_children[slot_].store(0);
    slot_ = -1;
}

void forget_interrupt_cleanup() {
    for (auto& s : interrupt_paths) s.state.store(0);
    for (auto& c : interrupt_children) c.store(0);
}

std::string input_file_problem(const std::string& path, const std::string& what, input_access access) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return path + ": no such file (" + std::string(std::strerror(errno)) + ")";
    if (S_ISREG(st.st_mode)) return "";
    if (S_ISDIR(st.st_mode)) return path + ": is a directory, not " + what;
    if (access == input_access::regular_file)
        return path + ": is a pipe, a device or a socket, not " + what + " (a regular file is needed)";
    if (!S_ISFIFO(st.st_mode) && !S_ISCHR(st.st_mode)) return path + ": is not a regular file (" + what + ")";
    return "";
}

void require_input_file(const std::string& path, const std::string& what, input_access access) {
    if (const std::string problem = input_file_problem(path, what, access); !problem.empty())
        throw user_error(problem);
}

std::string read_input_text(const std::string& path, const std::string& what) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw user_error(path + ": is a directory, not " + what);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw user_error(path + ": cannot open: " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw user_error(path + ": cannot read: " + std::strerror(errno));
    return text.str();
}

output_target resolve_output_target(const std::string& path) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return {path, false};
        throw user_error(path + ": cannot use as an output file: " + std::strerror(errno));
    }
    if (S_ISLNK(st.st_mode)) {
        char resolved[PATH_MAX];
        if (!::realpath(path.c_str(), resolved))
            throw user_error(path + ": a symbolic link to nothing (" + std::strerror(errno) +
                             "); refused as an output file");
        struct stat target {};
        if (::stat(resolved, &target) != 0)
            throw user_error(path + ": cannot use as an output file: " + std::strerror(errno));
        if (S_ISREG(target.st_mode)) return {resolved, false};
        if (written_directly(target.st_mode)) return {path, true};
        throw user_error(path + ": a symbolic link to a directory or socket; refused as an output file");
    }
    if (S_ISREG(st.st_mode)) return {path, false};
    if (written_directly(st.st_mode)) return {path, true};
    if (S_ISDIR(st.st_mode)) throw user_error(path + ": is a directory, not an output file");
    throw user_error(path + ": is a socket or another special file; refused as an output file");
}

void require_distinct_outputs(const std::vector<named_output>& outputs) {
    namespace fs = std::filesystem;
    auto canonical = [](const std::string& p) {
        std::error_code ec;
        const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
        return ec ? fs::absolute(p).lexically_normal() : c;
    };
    for (size_t i = 0; i < outputs.size(); ++i) {
        if (outputs[i].path.empty()) continue;
        const fs::path a = canonical(outputs[i].path);
        for (size_t j = i + 1; j < outputs.size(); ++j) {
            if (outputs[j].path.empty()) continue;
            const fs::path b = canonical(outputs[j].path);
            auto writes_into = [](const named_output& folder, const fs::path& f, const fs::path& file) {
                const std::string name = file.filename().string();
                const std::string& suffix = folder.folder_of_suffix;
                return !suffix.empty() && file.parent_path() == f && name.size() >= suffix.size() &&
                       name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
            };
            if (a == b || writes_into(outputs[i], a, b) || writes_into(outputs[j], b, a))
                throw user_error(outputs[i].option + " " + outputs[i].path + " and " + outputs[j].option + " " +
                                 outputs[j].path + " would write the same file: give each output its own path");
        }
    }
}

atomic_output_file::atomic_output_file(std::string path)
    : path_(std::move(path)), target_(resolve_output_target(path_)) {
    if (target_.write_through) {
        out_.open(target_.path, std::ios::binary);
        if (!out_) throw user_error(path_ + ": cannot open output file: " + std::strerror(errno));
        return;
    }
    {
        // No interrupt between making the file and arming its removal: SIGINT, SIGTERM and
        // SIGHUP wait (in this thread) until the path is armed, then remove it.
        sigset_t held, before;
        ::sigemptyset(&held);
        for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaddset(&held, sig);
        ::pthread_sigmask(SIG_BLOCK, &held, &before);
        try {
            temp_path_ = create_temp_beside(target_.path);
            temp_guard_ = std::make_unique<removed_on_interrupt>(temp_path_);
        } catch (...) {
            ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
            throw;
        }
        ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    }
    out_.open(temp_path_, std::ios::binary | std::ios::trunc);
    if (!out_) {
        std::remove(temp_path_.c_str());
        throw user_error(path_ + ": cannot open output file: " + std::strerror(errno));
    }
}

atomic_output_file::~atomic_output_file() {
    if (committed_) return;
    out_.close();
    if (!temp_path_.empty()) std::remove(temp_path_.c_str());
}

void atomic_output_file::commit() {
    out_.flush();
    const bool written = static_cast<bool>(out_);
    out_.close();
    if (!written || out_.fail())
        throw user_error(path_ + ": write failed: " + std::strerror(errno));  // ~ removes temp
    if (target_.write_through) {
        committed_ = true;
        return;
    }
    if (std::rename(temp_path_.c_str(), target_.path.c_str()) != 0)
        throw user_error(path_ + ": cannot rename " + temp_path_ + " onto it: " +
                         std::strerror(errno));
    temp_guard_->release();
    committed_ = true;
}

}  // namespace bumpsim
