// The other kind of failure (STYLE.md 11): not the user's mistake but the model's, e.g. an
// algorithm returning NaN. Thrown so that destructors remove half-written output; main
// reports it loudly and exits with exit_model_bug.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace bumpsim {

struct model_bug : std::logic_error {
    using std::logic_error::logic_error;
};

constexpr int exit_model_bug = 70;  // EX_SOFTWARE

// Throws model_bug with `what` unless every value is finite.
template <typename... T>
void require_finite(const std::string& what, T... values) {
    if (!(std::isfinite(static_cast<double>(values)) && ...))
        throw model_bug(what + " is not finite");
}

}  // namespace bumpsim
