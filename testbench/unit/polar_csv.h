// Polar vectors in the CSV files of `rotate` and `shade`: a vector is a pair of columns
// phi_X, theta_X (radians). theta must lie in [0, pi] and phi in [-2 pi, 4 pi] (each with a
// tolerance of 1e-9 rad for rounding in whatever wrote the file); phi is wrapped into
// [0, 2 pi), theta clamped into [0, pi]. Anything else is a user_error naming file, line and
// column. Output rows are written with %.17g, so that every value reads back exactly.
#pragma once

#include "model/numeric/polar.h"
#include "testbench/unit/csv_reader.h"

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace bumpsim {

struct polar_columns {
    std::size_t phi = 0, theta = 0;  // positions in the input header
    std::string phi_name, theta_name;
};

// The columns phi_<suffix> and theta_<suffix>; throws user_error if either is missing.
polar_columns require_polar(const csv_reader& in, const std::string& suffix);
// Both columns or neither; throws user_error if only one of the pair is present.
std::optional<polar_columns> find_polar(const csv_reader& in, const std::string& suffix);

// The current record's vector in `c`, validated, phi wrapped and theta clamped.
polar read_polar(const csv_reader& in, const polar_columns& c);

// Writes output rows: the used input columns repeated (as numbers), then the results.
class csv_row_writer {
public:
    csv_row_writer(std::ostream& out, std::vector<polar_columns> echoed,
                   const std::vector<std::string>& result_names);
    void write(const csv_reader& in, const std::vector<double>& results);

private:
    std::ostream& out_;
    std::vector<polar_columns> echoed_;
};

// %.17g: the shortest printf form that always reads back as the same double.
std::string exact_text(double v);

}  // namespace bumpsim
