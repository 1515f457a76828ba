// Golden images of the built-in scenes: each rendered by the bumpsim executable at the reduced
// size of golden.toml and compared with tests/golden/<scene>.png through OpenImageIO
// (testbench/scene/image_compare.h), within psnr_bound_db.
//
// Why 40 dB: PSNR = 20 log10(255 / rms). Runs are deterministic, so an unchanged model gives
// identical images; the bound only says how much change is tolerated without regenerating.
// 40 dB is an rms error of 2.55 levels. Measured at 96 x 96 (bumpsim compare): ROMs of 9 or 12
// address bits instead of 10 give 45-57 dB (pass); the exact rotation instead of the paper's
// gives 18.5-19 dB (fail, checked below); one pixel in 10^4 entirely wrong is exactly 40 dB.
#define CATCH_CONFIG_RUNNER
#include "testbench/scene/image_compare.h"
#include "testbench/scene/image_files.h"
#include "testbench/scene/scene_catalog.h"
#include "tests/support/child_process.h"
#include "tests/support/scratch_files.h"

#undef CHECK
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <string>

using namespace bumpsim;
namespace fs = std::filesystem;

namespace {

constexpr double psnr_bound_db = 40.0;

const std::string golden_dir = GOLDEN_DIR;

std::string golden_image(const std::string& scene) { return golden_dir + "/" + scene + ".png"; }

// `bumpsim run` of the scene at the golden size, plus `extra` options; the frame as read back.
image8 render(const std::string& scene, const test::scratch_dir& dir, const std::string& extra = "") {
    const std::string out = dir / "out";
    const test::command_result r = test::run_command_line(
        std::string(BUMPSIM_EXE) + " run --scene " + scene + " --config " + golden_dir + "/golden.toml " + extra +
            " --out " + out, dir.path());
    INFO(r.err);
    REQUIRE(r.status == 0);
    return read_image8_file(out + "/frame.png");
}

void check_golden(const std::string& scene) {
    INFO("scene " << scene << ": golden image " << golden_image(scene));
    {
        INFO("no golden image for this built-in scene: run tests/golden/update.sh (docs/compare.md)");
        REQUIRE(fs::is_regular_file(golden_image(scene)));
    }
    const test::scratch_dir dir;
    const image8 frame = render(scene, dir);
    const image_comparison c = compare_rgb8(frame, read_image8_file(golden_image(scene)), "frame", "golden");
    INFO(summary(c) << " (bound " << psnr_bound_db << " dB)");
    CHECK((c.identical() || *c.psnr_db >= psnr_bound_db));
}

// A test case per built-in scene, named after it, from the list the executable was built with.
struct golden_case : Catch::ITestInvoker {
    explicit golden_case(std::string s) : scene(std::move(s)) {}
    void invoke() const override { check_golden(scene); }
    std::string scene;
};

}  // namespace

TEST_CASE("every golden image belongs to a built-in scene", "[golden]") {
    const std::set<std::string> names(scene_names().begin(), scene_names().end());
    for (const auto& entry : fs::directory_iterator(golden_dir)) {
        if (entry.path().extension() != ".png") continue;
        INFO(entry.path().string() << ": no built-in scene of that name; remove it or run update.sh");
        CHECK(names.count(entry.path().stem().string()) == 1);
    }
}

TEST_CASE("the golden bound rejects a different rotation algorithm", "[golden]") {
    const std::string scene = scene_names().front();
    REQUIRE(fs::is_regular_file(golden_image(scene)));
    const test::scratch_dir dir;
    const image8 frame = render(scene, dir, "--set vru.algorithm=exact-angular");
    const image_comparison c = compare_rgb8(frame, read_image8_file(golden_image(scene)), "frame", "golden");
    INFO(summary(c));
    REQUIRE_FALSE(c.identical());
    CHECK(*c.psnr_db < psnr_bound_db);
}

int main(int argc, char** argv) {
    for (const std::string& scene : scene_names())
        Catch::AutoReg(new golden_case(scene), CATCH_INTERNAL_LINEINFO, Catch::StringRef(),
                       Catch::NameAndTags("scene " + scene + " matches its golden image", "[golden]"));
    return Catch::Session().run(argc, argv);
}
