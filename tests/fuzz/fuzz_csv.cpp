// libFuzzer: the CSV reader of `rotate` and `shade` (testbench/unit/csv_reader.h) with their
// polar columns (testbench/unit/polar_csv.h): every record, every field as a number. Any bytes:
// values, or a user_error naming the place.
#include "fuzz_support.h"
#include "model/errors.h"
#include "testbench/unit/csv_reader.h"
#include "testbench/unit/polar_csv.h"

#include <cmath>
#include <cstdlib>
#include <optional>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = bumpsim::fuzz::write_input("input.csv", data, size);
    try {
        bumpsim::csv_reader in(path);
        const std::optional<bumpsim::polar_columns> a = bumpsim::find_polar(in, "a");
        while (in.next()) {
            for (size_t c = 0; c < in.header().size(); ++c) {
                try {
                    if (!std::isfinite(in.number(c))) std::abort();  // number() promises finite
                } catch (const bumpsim::user_error&) {
                }
            }
            if (a) {
                const bumpsim::polar p = bumpsim::read_polar(in, *a);  // wrapped and clamped
                if (!(p.phi >= 0.0 && p.phi < 2.0 * M_PI && p.theta >= 0.0 && p.theta <= M_PI))
                    std::abort();
            }
        }
    } catch (const bumpsim::user_error&) {
    }
    return 0;
}
