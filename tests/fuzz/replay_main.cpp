// A main for a harness outside libFuzzer (tests/fuzz/README.md): every file named on the
// command line (or every file in a folder named) through LLVMFuzzerTestOneInput once. The
// normal and sanitizer builds run the seed corpus and the saved findings this way (CTest
// fuzz.replay.*); a finding that still fails aborts, as under libFuzzer.
#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
void run_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "%s: cannot open\n", path.c_str());
        std::exit(2);
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("%s (%zu bytes)\n", path.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}
}  // namespace

int main(int argc, char** argv) {
    int files = 0;
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path arg(argv[i]);
        if (std::filesystem::is_directory(arg)) {
            std::vector<std::filesystem::path> inside;
            for (const auto& entry : std::filesystem::directory_iterator(arg))
                if (entry.is_regular_file()) inside.push_back(entry.path());
            std::sort(inside.begin(), inside.end());
            for (const auto& p : inside) run_file(p), ++files;
        } else {
            run_file(arg), ++files;
        }
    }
    std::printf("%d inputs, no failure\n", files);
    return files > 0 ? 0 : 2;  // no input at all is a mistake in the test's arguments
}
