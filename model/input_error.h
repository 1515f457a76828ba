// Bad data handed to the surface core (a mesh with NaN coordinates, an image of zero size, a
// normal map with too few channels). The core does not know where the data came from: the
// testbench loaders catch this, prefix the file name and rethrow it as a user_error (exit 2).
#pragma once

#include <stdexcept>

namespace bumpsim {

struct input_error : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

}  // namespace bumpsim
