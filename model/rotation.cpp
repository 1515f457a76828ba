#include "model/rotation.h"
#include "model/errors.h"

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

// Blinn 1978 in the VRU's place (docs/numeric_core.md, "Blinn"): Blinn perturbs N in object
// space, N' = N + Bu (N x Pv) - Bv (N x Pu), and takes the dot products there. With the surface
// derivatives along the frame (Pu = T, Pv = B, unit) the same dot products come from A taken
// into the frame T, B, N without a normalisation (A is unit and the frame orthonormal): 9
// multiplies and 6 adds per vector, the perturbation arithmetic itself living in the bump map.
class blinn_rotation final : public rotation_algorithm {
public:
    explicit blinn_rotation(const numeric_config& config) : rotation_algorithm(config) {
        path_counts_ = make_op_counts(9, 6, {});
    }
    const char* name() const override { return "blinn"; }

protected:
    polar compute(const polar& a, const polar& n, const polar* tangent, op_counts* each) override {
        return with_datapath(tables_, each, [&](auto dp) {
            const fixed_format& v = dp.formats().value;
            const fixed_format component = fixed_format::for_range(tables_.config().entry_bits, 1.0, true);
            const reference_frame fr = frame_of(n, tangent);
            const glm::dvec3 av = to_cartesian(a);
            auto row = [&](const glm::dvec3& r) {
                auto in = [&](double x) { return dp.input(x, component); };
                return value_of(dp.add(dp.add(dp.mul(in(r.x), in(av.x), v), dp.mul(in(r.y), in(av.y), v), v),
                                       dp.mul(in(r.z), in(av.z), v), v));
            };
            return to_polar({row(fr.t), row(fr.b), row(fr.n)});  // conversion outside the unit
        });
    }
};

// Texram (Schilling, Knittel, Strasser 1996): an orthonormal local frame per pixel from the
// interpolated N and a constant polar axis h = +z (docs/numeric_core.md, "Texram"): N
// normalised (3 mul, 2 add, 1 sqrt, 3 div), e1 = h x N = (-Ny, Nx, 0) (wiring for h = +z),
// normalised (2 mul, 1 add, 1 sqrt, 2 div), e2 = N x e1 (6 mul, 3 add), then A into the frame
// (9 mul, 6 add): 20 mul, 12 add, 5 div, 2 sqrt per vector. The frame is the paper's spherical
// one (e1 = e_phi, e2 = -e_theta), so the reference axes are x' = -e2, y' = e1; a given tangent
// is not used. At N = +-z, e1 = 0: the divider saturates (the design's pole).
class texram_rotation final : public rotation_algorithm {
public:
    explicit texram_rotation(const numeric_config& config) : rotation_algorithm(config) {
        path_counts_ = make_op_counts(20, 12, {}, 5, 2);
    }
    const char* name() const override { return "texram"; }

protected:
    polar compute(const polar& a, const polar& n, const polar*, op_counts* each) override {
        return with_datapath(tables_, each, [&](auto dp) { return run(dp, a, n); });
    }

private:
    template <class Dp>
    polar run(Dp& dp, const polar& a, const polar& n) const {
        using value = typename Dp::value;
        const fixed_format& v = dp.formats().value;
        const fixed_format component = fixed_format::for_range(tables_.config().entry_bits, 1.0, true);
        struct vec {
            value x, y, z;
        };
        auto word = [&](const glm::dvec3& x) {
            return vec{dp.input(x.x, component), dp.input(x.y, component), dp.input(x.z, component)};
        };
        auto dot = [&](const vec& p, const vec& q) {
            return dp.add(dp.add(dp.mul(p.x, q.x, v), dp.mul(p.y, q.y, v), v), dp.mul(p.z, q.z, v), v);
        };
        const vec n_in = word(to_cartesian(n)), av = word(to_cartesian(a));
        const value n_len = dp.sqrt(dot(n_in, n_in), v);
        const vec nn{dp.div(n_in.x, n_len, v), dp.div(n_in.y, n_len, v), dp.div(n_in.z, n_len, v)};
        const value zero = dp.constant(0.0, v);
        const value e1_len = dp.sqrt(dp.add(dp.mul(nn.x, nn.x, v), dp.mul(nn.y, nn.y, v), v), v);
        const vec e1{dp.div(negate_if(true, nn.y), e1_len, v), dp.div(nn.x, e1_len, v), zero};
        const vec e2{dp.sub(dp.mul(nn.y, e1.z, v), dp.mul(nn.z, e1.y, v), v),
                     dp.sub(dp.mul(nn.z, e1.x, v), dp.mul(nn.x, e1.z, v), v),
                     dp.sub(dp.mul(nn.x, e1.y, v), dp.mul(nn.y, e1.x, v), v)};
        const double x = -value_of(dot(e2, av)), y = value_of(dot(e1, av)), z = value_of(dot(nn, av));
        return to_polar({x, y, z});  // conversion outside the unit (the negation is wiring)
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
    static const std::vector<std::string> names{"paper", "exact-angular", "cartesian", "blinn",
                                                "texram", "angular-xyz", "reference"};
    return names;
}

std::unique_ptr<rotation_algorithm> make_rotation(const std::string& name,
                                                  const numeric_config& config,
                                                  const rotation_options& options) {
    if (name == "paper") return std::make_unique<paper_rotation>(config, options.printed_e1_halves);
    if (name == "exact-angular") return std::make_unique<exact_angular_rotation>(config);
    if (name == "cartesian") return std::make_unique<cartesian_rotation>(config);
    if (name == "blinn") return std::make_unique<blinn_rotation>(config);
    if (name == "texram") return std::make_unique<texram_rotation>(config);
    if (name == "angular-xyz") return std::make_unique<angular_xyz_rotation>(config);
    if (name == "reference") {
        numeric_config exact = config;
        exact.float_mode = true;
        return std::make_unique<reference_rotation>(exact);
    }
    throw model_bug("unknown rotation algorithm '" + name +
                                "' (one of: paper, exact-angular, cartesian, blinn, texram, angular-xyz, reference)");
}

}  // namespace bumpsim
