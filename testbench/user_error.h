// A user's mistake (bad file, bad value, unknown key): reported as a clear message naming the
// file, line and column (or the option or key), exit status 2. A bug in the model is an
// assertion or SC_REPORT_FATAL instead (STYLE.md 11).
#pragma once

#include <stdexcept>
#include <string>

namespace bumpsim {

struct user_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

constexpr int exit_user_error = 2;

}  // namespace bumpsim
