// Progress of the frames being simulated, on a terminal: one line on stderr, rewritten in place,
// "run: 81,234 fragments, 52% of the blocks, 0.26 M fragments/s, ETA 0:04". It appears only
// once the simulation has taken more than a second, and never when stderr is not a terminal
// (isatty). A host thread reads the pipelines' atomic counters (fragments the IU has shaded,
// blocks the rasterizer has handed out) four times a second; the simulation is not touched.
#pragma once

#include "tlm/pipeline.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace bumpsim {

// The line's text (no "\r"): `fraction` in [0, 1] of the blocks done, `seconds` since the start.
// The rate and ETA are left out while they cannot be estimated (nothing done yet).
std::string progress_text(const std::string& label, uint64_t fragments, double fraction, double seconds);

class frame_progress {
public:
    // Starts watching `pipelines` (the line is labelled `label`) when stderr is a terminal.
    frame_progress(const std::string& label, std::vector<const pipeline*> pipelines);
    // Stops the thread and erases the line (the command's own output follows).
    ~frame_progress();
    frame_progress(const frame_progress&) = delete;
    frame_progress& operator=(const frame_progress&) = delete;

private:
    void watch();

    std::string label_;
    std::vector<const pipeline*> pipelines_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false;
    std::thread thread_;
};

}  // namespace bumpsim
