#include "testbench/unit/polar_csv.h"

#include "model/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bumpsim {

namespace {

constexpr double angle_tolerance = 1e-9;  // radians
constexpr double phi_lo = -two_pi, phi_hi = 2.0 * two_pi;

}  // namespace

polar_columns require_polar(const csv_reader& in, const std::string& suffix) {
    polar_columns c;
    c.phi_name = "phi_" + suffix;
    c.theta_name = "theta_" + suffix;
    c.phi = in.require(c.phi_name);
    c.theta = in.require(c.theta_name);
    return c;
}

std::optional<polar_columns> find_polar(const csv_reader& in, const std::string& suffix) {
    const bool phi = in.find("phi_" + suffix).has_value();
    const bool theta = in.find("theta_" + suffix).has_value();
    if (!phi && !theta) return std::nullopt;
    return require_polar(in, suffix);  // names the one that is missing
}

polar read_polar(const csv_reader& in, const polar_columns& c) {
    const double phi = in.number(c.phi);
    const double theta = in.number(c.theta);
    if (theta < -angle_tolerance || theta > pi + angle_tolerance)
        throw user_error(in.where(c.theta) + ": " + in.text(c.theta) +
                         " is out of range: theta must be in [0, pi] radians");
    if (phi < phi_lo - angle_tolerance || phi > phi_hi + angle_tolerance)
        throw user_error(in.where(c.phi) + ": " + in.text(c.phi) +
                         " is out of range: phi must be in [-2 pi, 4 pi] radians");
    return {wrap_phi(phi), std::clamp(theta, 0.0, pi)};
}

csv_row_writer::csv_row_writer(std::ostream& out, std::vector<polar_columns> echoed,
                               const std::vector<std::string>& result_names)
    : out_(out), echoed_(std::move(echoed)) {
    std::string header;
    auto add = [&](const std::string& name) { header += (header.empty() ? "" : ",") + name; };
    for (const auto& c : echoed_) add(c.phi_name), add(c.theta_name);
    for (const auto& n : result_names) add(n);
    out_ << header << '\n';
}

void csv_row_writer::write(const csv_reader& in, const std::vector<double>& results) {
    std::string line;
    auto add = [&](double v) { line += (line.empty() ? "" : ",") + exact_text(v); };
    for (const auto& c : echoed_) add(in.number(c.phi)), add(in.number(c.theta));
    for (double v : results) add(v);
    out_ << line << '\n';
}

std::string exact_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

}  // namespace bumpsim
