#include "model/rotation.h"

#include "model/rotation_angular.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>
#include <stdexcept>

namespace bumpsim {

reference_frame frame_of(const polar& n, const polar* tangent) {
    reference_frame f;
    const double st = std::sin(n.theta), ct = std::cos(n.theta);
    const double sp = std::sin(n.phi), cp = std::cos(n.phi);
    f.n = {st * cp, st * sp, ct};
    f.t = {ct * cp, ct * sp, -st};  // e_theta: where the paper's two turns send +x
    f.b = {-sp, cp, 0.0};           // e_phi: where they send +y
    if (tangent) {
        const glm::dvec3 t = to_cartesian(*tangent);
        const glm::dvec3 ortho = t - glm::dot(t, f.n) * f.n;
        const double len = glm::length(ortho);
        if (len > 1e-9) {  // a tangent along N gives no frame: keep N's spherical one
            f.t = ortho / len;
            f.b = glm::cross(f.n, f.t);
        }
    }
    return f;
}

namespace {

// SGI / Peercy et al. 1997: L and H go through the 3x3 matrix whose rows are T, B, N, and are
// normalised. Per call: 9 multiplies and 6 adds for the transform; 3 multiplies, 2 adds, one
// square root and 3 divides for the normalisation. In bit-accurate mode the matrix and the
// vector arrive as table-format words (as interpolated Cartesian vectors would), the sums and
// products are datapath words.
class cartesian_rotation final : public rotation_algorithm {
public:
    explicit cartesian_rotation(const numeric_config& config) : rotation_algorithm(config) {
        path_counts_ = make_op_counts(12, 8, {}, 3, 1);
    }
    const char* name() const override { return "cartesian"; }

protected:
    polar compute(const polar& a, const polar& n, const polar* tangent, op_counts* each) override {
        return with_datapath(tables_, each, [&](auto dp) { return run(dp, a, n, tangent); });
    }

private:
    template <class Dp>
    polar run(Dp& dp, const polar& a, const polar& n, const polar* tangent) const {
        using value = typename Dp::value;
        const fixed_format& v = dp.formats().value;
        const fixed_format component =
            fixed_format::for_range(tables_.config().entry_bits, 1.0, true);
        const reference_frame fr = frame_of(n, tangent);
        struct vec {
            value x, y, z;
        };
        auto word = [&](const glm::dvec3& x) {
            return vec{dp.input(x.x, component), dp.input(x.y, component), dp.input(x.z, component)};
        };
        const vec rows[3] = {word(fr.t), word(fr.b), word(fr.n)};
        const vec aw = word(to_cartesian(a));
        value r[3];
        for (int i = 0; i < 3; ++i) {
            const value p0 = dp.mul(rows[i].x, aw.x, v);
            const value p1 = dp.mul(rows[i].y, aw.y, v);
            const value p2 = dp.mul(rows[i].z, aw.z, v);
            r[i] = dp.add(dp.add(p0, p1, v), p2, v);
        }
        const value ss = dp.add(dp.add(dp.mul(r[0], r[0], v), dp.mul(r[1], r[1], v), v),
                                dp.mul(r[2], r[2], v), v);
        const value len = dp.sqrt(ss, v);
        const glm::dvec3 unit{value_of(dp.div(r[0], len, v)), value_of(dp.div(r[1], len, v)),
                              value_of(dp.div(r[2], len, v))};
        return to_polar(unit);  // conversion for comparison, outside the unit
    }
};

// Double precision with GLM: the ground truth. Counts nothing but the call.
class reference_rotation final : public rotation_algorithm {
public:
    using rotation_algorithm::rotation_algorithm;
    const char* name() const override { return "reference"; }

protected:
    polar compute(const polar& a, const polar& n, const polar* tangent, op_counts*) override {
        const reference_frame fr = frame_of(n, tangent);
        const glm::dmat3 to_reference = glm::transpose(glm::dmat3(fr.t, fr.b, fr.n));
        return to_polar(to_reference * to_cartesian(a));
    }
};

}  // namespace

const std::vector<std::string>& rotation_algorithm_names() {
    static const std::vector<std::string> names{"paper", "exact-angular", "cartesian",
                                                "reference"};
    return names;
}

std::unique_ptr<rotation_algorithm> make_rotation(const std::string& name,
                                                  const numeric_config& config,
                                                  const rotation_options& options) {
    if (name == "paper") return std::make_unique<paper_rotation>(config, options.printed_e1_halves);
    if (name == "exact-angular") return std::make_unique<exact_angular_rotation>(config);
    if (name == "cartesian") return std::make_unique<cartesian_rotation>(config);
    if (name == "reference") {
        numeric_config exact = config;
        exact.float_mode = true;
        return std::make_unique<reference_rotation>(exact);
    }
    throw std::invalid_argument("unknown rotation algorithm '" + name +
                                "' (one of: paper, exact-angular, cartesian, reference)");
}

}  // namespace bumpsim
