#include "model/illumination.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bumpsim {

namespace {

struct polar_turns {
    double phi, theta;
};

polar_turns read_angles(const datapath& dp, const polar& p) {
    const fixed_format& f = dp.formats().angle;
    return {dp.input(radians_to_turns(wrap_phi(p.phi)), f),
            dp.input(radians_to_turns(std::clamp(p.theta, 0.0, pi)), f)};
}

// Common shell: two dot products (the second optional), the light tables, one final adder.
class table_illumination : public illumination_algorithm {
public:
    table_illumination(const numeric_config& c, const phong_params& p)
        : illumination_algorithm(c, p), ambient_(dark_entry(tables_)) {}
    double accumulate_light(double sum, double intensity) override {
        datapath dp(tables_, counts_);
        const fixed_format& v = dp.formats().value;
        return dp.add(sum, dp.sub(intensity, ambient_, v), v);
    }
    shade_result shade(const polar& l, const polar* h, const polar& n) override {
        datapath dp(tables_, counts_);
        const polar_turns nt = read_angles(dp, n);
        shade_result r;
        r.n_dot_l = dot(dp, read_angles(dp, l), nt);
        r.diffuse = dp.read(table_id::diffuse, r.n_dot_l);
        if (h) {
            r.n_dot_h = dot(dp, read_angles(dp, *h), nt);
            r.specular = dp.read(table_id::specular, r.n_dot_h);
            r.intensity = dp.add(r.diffuse, r.specular, dp.formats().value);
        } else {
            r.intensity = r.diffuse;
        }
        return r;
    }

protected:
    virtual double dot(datapath& dp, const polar_turns& a, const polar_turns& n) = 0;

private:
    // What the diffuse table gives a light that does not reach the surface: Ia ka as stored.
    static double dark_entry(const table_set& t) {
        const lookup_table& d = t[table_id::diffuse];
        return t.config().float_mode ? d.evaluate(-1.0) : d.entries()[d.index().address_of(-1.0)];
    }
    double ambient_;
};

// Eqs. 28/29 with erratum E8 corrected:
//   N'.A' = 1/2 [cos(a + b) + cos(a - b)] + 1/2 [cos(a - b) - cos(a + b)] cos(phi_A - phi_N')
// Per dot product: 3 cosine reads, 1 multiply, 6 adds; with the final adder, 13 adds for the
// unit (section 5.2's count; Table 1's 11 is not reproduced, see README).
class paper_illumination final : public table_illumination {
public:
    paper_illumination(const numeric_config& c, const phong_params& p, bool printed_sign)
        : table_illumination(c, p), printed_sign_(printed_sign) {}
    const char* name() const override { return "paper"; }

protected:
    double dot(datapath& dp, const polar_turns& a, const polar_turns& n) override {
        const auto& f = dp.formats();
        const double sum = dp.add(a.theta, n.theta, f.angle);
        const double diff = dp.sub(a.theta, n.theta, f.angle);
        const double dphi = dp.sub(a.phi, n.phi, f.angle);
        const double cos_sum = dp.read(table_id::cos, sum);
        const double cos_diff = dp.read(table_id::cos, diff);
        const double cos_dphi = dp.read(table_id::cos, dphi);
        const double even = dp.add(cos_sum, cos_diff, f.value);
        const double odd = printed_sign_ ? dp.sub(cos_sum, cos_diff, f.value)   // as printed
                                         : dp.sub(cos_diff, cos_sum, f.value);  // E8
        return datapath::half(dp.add(even, dp.mul(odd, cos_dphi, f.value), f.value));
    }

private:
    bool printed_sign_;
};

// Kim, Lee, Park 2001, eqs. 3/4 with erratum E2 corrected (cos(phi_h - phi_n') for N'.H'):
//   N'.A' = cos a cos b + sin a sin b cos(phi_A - phi_N')
// Per dot product: 5 table reads, 3 multiplies, 2 adds.
class kim_illumination final : public table_illumination {
public:
    using table_illumination::table_illumination;
    const char* name() const override { return "kim"; }

protected:
    double dot(datapath& dp, const polar_turns& a, const polar_turns& n) override {
        const auto& f = dp.formats();
        const double dphi = dp.sub(a.phi, n.phi, f.angle);
        const double cc = dp.mul(dp.read(table_id::cos, a.theta), dp.read(table_id::cos, n.theta), f.value);
        const double ss = dp.mul(dp.read(table_id::sin, a.theta), dp.read(table_id::sin, n.theta), f.value);
        return dp.add(cc, dp.mul(ss, dp.read(table_id::cos, dphi), f.value), f.value);
    }
};

// Cartesian dot products, as in an SGI / Peercy pipeline: the vectors arrive as Cartesian
// table-format words (the conversion from polar is outside the unit). 3 multiplies, 2 adds
// per dot product.
class cartesian_illumination final : public table_illumination {
public:
    using table_illumination::table_illumination;
    const char* name() const override { return "cartesian"; }

protected:
    double dot(datapath& dp, const polar_turns& a, const polar_turns& n) override {
        const fixed_format& v = dp.formats().value;
        const fixed_format component = fixed_format::for_range(tables_.config().entry_bits, 1.0, true);
        auto word = [&](const polar_turns& p) {
            const glm::dvec3 c = to_cartesian({turns_to_radians(p.phi), turns_to_radians(p.theta)});
            return glm::dvec3{dp.input(c.x, component), dp.input(c.y, component), dp.input(c.z, component)};
        };
        const glm::dvec3 x = word(a), y = word(n);
        return dp.add(dp.add(dp.mul(x.x, y.x, v), dp.mul(x.y, y.y, v), v), dp.mul(x.z, y.z, v), v);
    }
};

// Double precision, exact Phong: the ground truth. Counts nothing.
class reference_illumination final : public illumination_algorithm {
public:
    using illumination_algorithm::illumination_algorithm;
    const char* name() const override { return "reference"; }
    double accumulate_light(double sum, double intensity) override {
        return sum + (intensity - phong_.ambient_intensity * phong_.ka);
    }
    shade_result shade(const polar& l, const polar* h, const polar& n) override {
        const glm::dvec3 nv = to_cartesian(n);
        shade_result r;
        r.n_dot_l = glm::dot(to_cartesian(l), nv);
        r.diffuse = phong_.ambient_intensity * phong_.ka +
                    phong_.light_intensity * phong_.kd * std::max(0.0, r.n_dot_l);
        if (h) {
            r.n_dot_h = glm::dot(to_cartesian(*h), nv);
            r.specular = phong_.light_intensity * phong_.ks *
                         std::pow(std::max(0.0, r.n_dot_h), phong_.shininess);
        }
        r.intensity = r.diffuse + r.specular;
        return r;
    }
};

}  // namespace

const std::vector<std::string>& illumination_algorithm_names() {
    static const std::vector<std::string> names{"paper", "kim", "cartesian", "reference"};
    return names;
}

std::unique_ptr<illumination_algorithm> make_illumination(const std::string& name,
                                                          const numeric_config& config,
                                                          const phong_params& phong,
                                                          const illumination_options& options) {
    if (name == "paper")
        return std::make_unique<paper_illumination>(config, phong, options.printed_e8_sign);
    if (name == "kim") return std::make_unique<kim_illumination>(config, phong);
    if (name == "cartesian") return std::make_unique<cartesian_illumination>(config, phong);
    if (name == "reference") {
        numeric_config exact = config;
        exact.float_mode = true;
        return std::make_unique<reference_illumination>(exact, phong);
    }
    throw std::invalid_argument("unknown illumination algorithm '" + name +
                                "' (one of: paper, kim, cartesian, reference)");
}

int to_8bit(double intensity) {
    if (!(intensity > 0.0)) return 0;  // also NaN
    return static_cast<int>(std::floor(std::min(intensity, 1.0) * 255.0 + 0.5));
}

}  // namespace bumpsim
