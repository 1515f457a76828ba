// libFuzzer: the fragment record reader (traces/fragment_record.h): the whole-file check, then
// every block read back as a replay reads it, into a depth buffer the size of the block. Any
// bytes: the blocks, or a user_error.
#include "fuzz_support.h"
#include "model/errors.h"
#include "traces/fragment_record.h"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = bumpsim::fuzz::write_input("frames.bumpfrag", data, size);
    try {
        bumpsim::recorded_source source(path);
        int index = 0;
        bumpsim::raster_block region;
        std::vector<bumpsim::fragment> fragments;
        std::vector<uint32_t> depth;
        while (source.next_block(index, region)) {
            depth.assign(static_cast<size_t>(region.width) * static_cast<size_t>(region.height), 0);
            fragments.clear();
            (void)source.process_block(index, depth.data(), fragments);
        }
    } catch (const bumpsim::user_error&) {
    }
    return 0;
}
