// The progress line of run, compare and replay (testbench/frame_progress.h): its text, and no
// thread, no output when stderr is not a terminal (the terminal path is tested end to end with
// `script` in tests/cli/cli_tests.sh, progress_terminal_only).
#include "testbench/frame_progress.h"

#undef CHECK
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace bumpsim;

TEST_CASE("progress text: fragments with separators, blocks, rate and ETA", "[progress]") {
    CHECK(progress_text("run", 1234567, 0.5, 2.0) ==
          "run: 1,234,567 fragments, 50% of the blocks, 0.62 M fragments/s, ETA 0:02");
    CHECK(progress_text("compare", 999, 0.25, 90.0) ==
          "compare: 999 fragments, 25% of the blocks, 0.00 M fragments/s, ETA 4:30");
    CHECK(progress_text("replay", 1000, 0.999, 1.0) ==
          "replay: 1,000 fragments, 99% of the blocks, 0.00 M fragments/s, ETA 0:00");
    // Nothing done yet: no rate, no ETA (never inf or NaN).
    CHECK(progress_text("run", 0, 0.0, 1.5) == "run: 0 fragments, 0% of the blocks");
    CHECK(progress_text("run", 0, 0.0 / 0.0, 0.0) == "run: 0 fragments, 0% of the blocks");
    CHECK(progress_text("run", 12, 7.0, 1.0).find("100% of the blocks") != std::string::npos);
}

TEST_CASE("no progress output when stderr is not a terminal", "[progress]") {
    // stderr into a file (not a terminal) while a frame_progress lives for over a second.
    char name[] = "/tmp/bumpsim_progress_XXXXXX";
    const int fd = ::mkstemp(name);
    REQUIRE(fd >= 0);
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO);
    REQUIRE(::dup2(fd, STDERR_FILENO) >= 0);
    REQUIRE_FALSE(::isatty(STDERR_FILENO));
    {
        const frame_progress progress("run", {});
        ::usleep(1600 * 1000);  // past the one-second threshold
    }
    std::fflush(stderr);
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
    ::close(fd);
    std::ifstream in(name);
    std::stringstream text;
    text << in.rdbuf();
    std::remove(name);
    CHECK(text.str().empty());
}
