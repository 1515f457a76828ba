#include "testbench/frame_progress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace bumpsim {
namespace {

std::string with_separators(uint64_t n) {
    std::string digits = std::to_string(n), out;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

}  // namespace

std::string progress_text(const std::string& label, uint64_t fragments, double fraction, double seconds) {
    if (!(fraction >= 0.0)) fraction = 0.0;  // also NaN
    if (fraction > 1.0) fraction = 1.0;
    std::string text = label + ": " + with_separators(fragments) + " fragments, " +
                       std::to_string(static_cast<int>(fraction * 100.0)) + "% of the blocks";
    if (seconds > 0.0 && fragments > 0) {
        char rate[48];
        std::snprintf(rate, sizeof rate, ", %.2f M fragments/s", static_cast<double>(fragments) / seconds / 1e6);
        text += rate;
    }
    if (seconds > 0.0 && fraction > 0.0) {
        const double left = seconds * (1.0 - fraction) / fraction;
        const long s = static_cast<long>(left + 0.5);
        char eta[48];
        std::snprintf(eta, sizeof eta, ", ETA %ld:%02ld", s / 60, s % 60);
        text += eta;
    }
    return text;
}

frame_progress::frame_progress(const std::string& label, std::vector<const pipeline*> pipelines)
    : label_(label), pipelines_(std::move(pipelines)) {
    if (::isatty(STDERR_FILENO)) thread_ = std::thread([this] { watch(); });
}

frame_progress::~frame_progress() {
    if (!thread_.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void frame_progress::watch() {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    bool shown = false;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stop_; });
        if (stop_) break;
        const double seconds = std::chrono::duration<double>(clock::now() - start).count();
        if (seconds < 1.0) continue;  // short frames show nothing
        uint64_t fragments = 0, blocks = 0, total = 0;
        for (const pipeline* p : pipelines_) {
            fragments += p->iu.fragments_done();
            blocks += p->raster.blocks_done();
            total += p->raster.block_total();
        }
        const double fraction = total ? static_cast<double>(blocks) / static_cast<double>(total) : 0.0;
        std::fprintf(stderr, "\r%s\x1b[K", progress_text(label_, fragments, fraction, seconds).c_str());
        std::fflush(stderr);
        shown = true;
    }
    if (shown) {
        std::fputs("\r\x1b[K", stderr);  // erased: the command's own output follows
        std::fflush(stderr);
    }
}

}  // namespace bumpsim
