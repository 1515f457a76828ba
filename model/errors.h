// The two kinds of failure (STYLE.md 11), for every layer of the model.
//
// - user_error: the user's mistake (a bad file, value, option or key). The message names the
//   input (file, line and column, option or key); the executable exits with exit_user_error (2)
//   and leaves no half-written output.
// - model_bug: a bug in the model (an algorithm producing NaN, a broken invariant). The message
//   says what and where; the executable stops at once with exit_model_bug (70, EX_SOFTWARE).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace bumpsim {

struct user_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct model_bug : std::logic_error {
    using std::logic_error::logic_error;
};

constexpr int exit_user_error = 2;
constexpr int exit_model_bug = 70;  // EX_SOFTWARE

// Throws model_bug with `what` unless every value is finite.
template <typename... T>
void require_finite(const std::string& what, T... values) {
    if (!(std::isfinite(static_cast<double>(values)) && ...))
        throw model_bug(what + " is not finite");
}

}  // namespace bumpsim
