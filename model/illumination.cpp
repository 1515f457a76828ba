#include "model/illumination.h"
#include "model/errors.h"

#include "model/rotation.h"
#include "model/rotation_angular.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bumpsim {

namespace {

// Common shell: two dot products (the second optional), the light tables, one final adder.
// `Unit` supplies the dot product (a template over the datapath, `dot_path` its counts).
template <class Unit>
class table_illumination : public illumination_algorithm {
public:
    // `dot_h_path`: the counts of dot_h when a unit computes N'.H' otherwise than N'.L'.
    table_illumination(const numeric_config& c, const phong_params& p, const op_counts& dot_path,
                       const op_counts* dot_h_path = nullptr,
                       light_table_range light_range = light_table_range::whole)
        : illumination_algorithm(c, p, light_range), ambient_(dark_entry(tables_)) {
        shade_path_ = dot_path;
        shade_path_ += make_op_counts(0, 0, {{table_id::diffuse, 1}});
        shade_path_with_h_ = shade_path_;
        shade_path_with_h_ += dot_h_path ? *dot_h_path : dot_path;
        shade_path_with_h_ += make_op_counts(0, 1, {{table_id::specular, 1}});
        accumulate_path_ = make_op_counts(0, 2, {});
    }

    // Whether Unit's dot products run on lane arrays (model/datapath.h): a unit that has that
    // form says so.
    static constexpr bool batched = false;

    // N'.H' (the specular table's address): the same dot product unless a unit says otherwise.
    template <class Dp, class V = typename Dp::value>
    [[gnu::always_inline]] V dot_h(Dp& dp, const polar_words<V>& a, const polar_words<V>& n) const {
        return static_cast<const Unit&>(*this).dot(dp, a, n);
    }

protected:
    double compute_accumulate(double sum, double intensity, op_counts* each) override {
        return with_datapath(tables_, each, [&](auto dp) {
            const fixed_format& v = dp.formats().value;
            return value_of(dp.add(dp.exactly(sum), dp.sub(dp.exactly(intensity), dp.exactly(ambient_), v), v));
        });
    }
    shade_result compute_shade(const polar& l, const polar* h, const polar& n, op_counts* each) override {
        return with_datapath(tables_, each, [&](auto dp) {
            shade_result r;
            shade(dp, l, h, n, [&](size_t, auto n_dot_l, auto diffuse) {
                r.n_dot_l = n_dot_l;
                r.diffuse = r.intensity = diffuse;
            }, [&](size_t, auto n_dot_h, auto specular, auto intensity) {
                r.n_dot_h = n_dot_h;
                r.specular = specular;
                r.intensity = intensity;
            });
            return r;
        });
    }
    // The lane arrays of the units whose dot products have that form (Unit::batched).
    void compute_shade_batch(const polar* l, const polar* h, const polar* n, shade_result* out, size_t count) override {
        if constexpr (!Unit::batched) {
            illumination_algorithm::compute_shade_batch(l, h, n, out, count);
        } else {
            with_lane_datapath<batch_lanes>(tables_, [&](auto dp) {
                std::array<polar, batch_lanes> ll, lh, ln;
                for (size_t first = 0; first < count; first += batch_lanes) {
                    // the lanes past the batch's end repeat its first fragment (not stored)
                    const size_t lanes = std::min(batch_lanes, count - first);
                    for (size_t i = 0; i < batch_lanes; ++i) {
                        const size_t k = first + (i < lanes ? i : 0);
                        ll[i] = l[k];
                        ln[i] = n[k];
                        if (h) lh[i] = h[k];
                    }
                    shade_result* r = out + first;
                    shade(dp, ll, h ? &lh : nullptr, ln, [&](size_t i, double n_dot_l, double diffuse) {
                        if (i >= lanes) return;
                        r[i] = {};
                        r[i].n_dot_l = n_dot_l;
                        r[i].diffuse = r[i].intensity = diffuse;
                    }, [&](size_t i, double n_dot_h, double specular, double intensity) {
                        if (i >= lanes) return;
                        r[i].n_dot_h = n_dot_h;
                        r[i].specular = specular;
                        r[i].intensity = intensity;
                    });
                }
            });
        }
    }

private:
    // The unit's text, for one fragment (P a polar) or a batch's lanes (an array of them):
    // diffuse(lane, N'.L', diffuse entry), then, with `h`, specular(lane, N'.H', specular entry,
    // intensity); without, the intensity is the diffuse entry.
    template <class Dp, class P, class Diffuse, class Specular>
    [[gnu::always_inline]] void shade(Dp& dp, const P& l, const P* h, const P& n, Diffuse diffuse_out,
                                      Specular specular_out) const {
        const Unit& unit = static_cast<const Unit&>(*this);
        const auto nt = input_angles(dp, n);
        const auto n_dot_l = unit.dot(dp, input_angles(dp, l), nt);
        const auto diffuse = dp.read(table_id::diffuse, n_dot_l);
        for_lanes(n_dot_l, [&](size_t i) { diffuse_out(i, value_of(lane(n_dot_l, i)), value_of(lane(diffuse, i))); });
        if (!h) return;
        const auto n_dot_h = unit.dot_h(dp, input_angles(dp, *h), nt);
        const auto specular = dp.read(table_id::specular, n_dot_h);
        const auto intensity = dp.add(diffuse, specular, dp.formats().value);
        for_lanes(n_dot_h, [&](size_t i) {
            specular_out(i, value_of(lane(n_dot_h, i)), value_of(lane(specular, i)), value_of(lane(intensity, i)));
        });
    }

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
class paper_illumination final : public table_illumination<paper_illumination> {
public:
    paper_illumination(const numeric_config& c, const phong_params& p, bool printed_sign)
        : table_illumination(c, p, make_op_counts(1, 6, {{table_id::cos, 3}})), printed_sign_(printed_sign) {}
    const char* name() const override { return "paper"; }
    static constexpr bool batched = true;

    template <class Dp, class V = typename Dp::value>
    [[gnu::always_inline]] V dot(Dp& dp, const polar_words<V>& a, const polar_words<V>& n) const {
        const auto& f = dp.formats();
        const V sum = dp.add(a.theta, n.theta, f.angle);
        const V diff = dp.sub(a.theta, n.theta, f.angle);
        const V dphi = dp.sub(a.phi, n.phi, f.angle);
        const V cos_sum = dp.read(table_id::cos, sum);
        const V cos_diff = dp.read(table_id::cos, diff);
        const V cos_dphi = dp.read(table_id::cos, dphi);
        const V even = dp.add(cos_sum, cos_diff, f.value);
        const V odd = printed_sign_ ? dp.sub(cos_sum, cos_diff, f.value)   // as printed
                                    : dp.sub(cos_diff, cos_sum, f.value);  // E8
        return half(dp.add(even, dp.mul(odd, cos_dphi, f.value), f.value));
    }

private:
    bool printed_sign_;
};

// Kim, Lee, Park 2001, eqs. 3/4 with erratum E2 corrected (cos(phi_h - phi_n') for N'.H'):
//   N'.A' = cos a cos b + sin a sin b cos(phi_A - phi_N')
// Per dot product: 5 table reads, 3 multiplies, 2 adds.
class kim_illumination final : public table_illumination<kim_illumination> {
public:
    kim_illumination(const numeric_config& c, const phong_params& p)
        : table_illumination(c, p, make_op_counts(3, 2, {{table_id::cos, 3}, {table_id::sin, 2}})) {}
    const char* name() const override { return "kim"; }
    static constexpr bool batched = true;

    template <class Dp, class V = typename Dp::value>
    [[gnu::always_inline]] V dot(Dp& dp, const polar_words<V>& a, const polar_words<V>& n) const {
        const auto& f = dp.formats();
        const V dphi = dp.sub(a.phi, n.phi, f.angle);
        const auto [cos_a, sin_a] = dp.read_pair(table_id::cos, table_id::sin, a.theta);
        const auto [cos_n, sin_n] = dp.read_pair(table_id::cos, table_id::sin, n.theta);
        const V cc = dp.mul(cos_a, cos_n, f.value);
        const V ss = dp.mul(sin_a, sin_n, f.value);
        return dp.add(cc, dp.mul(ss, dp.read(table_id::cos, dphi), f.value), f.value);
    }
};

// A Cartesian dot product: the vectors arrive as Cartesian table-format words (the conversion
// from polar is outside the unit). 3 multiplies, 2 adds.
template <class Dp, class V = typename Dp::value>
[[gnu::always_inline]] inline V cartesian_dot(Dp& dp, const polar_words<V>& a, const polar_words<V>& n, int entry_bits) {
    const fixed_format& v = dp.formats().value;
    const fixed_format component = fixed_format::for_range(entry_bits, 1.0, true);
    struct vec {
        V x, y, z;
    };
    auto word = [&](const polar_words<V>& p) {
        const glm::dvec3 c = to_cartesian({turns_to_radians(value_of(p.phi)), turns_to_radians(value_of(p.theta))});
        return vec{dp.input(c.x, component), dp.input(c.y, component), dp.input(c.z, component)};
    };
    const vec x = word(a), y = word(n);
    return dp.add(dp.add(dp.mul(x.x, y.x, v), dp.mul(x.y, y.y, v), v), dp.mul(x.z, y.z, v), v);
}

// Cartesian dot products, as in an SGI / Peercy pipeline, and the light tables; as
// `cartesian-positive` the light tables cover N'.A' in [0, 1] only (light_table_range::positive).
class cartesian_illumination final : public table_illumination<cartesian_illumination> {
public:
    cartesian_illumination(const numeric_config& c, const phong_params& p,
                           light_table_range light_range = light_table_range::whole)
        : table_illumination(c, p, make_op_counts(3, 2, {}), nullptr, light_range), light_range_(light_range) {}
    const char* name() const override {
        return light_range_ == light_table_range::positive ? "cartesian-positive" : "cartesian";
    }

    template <class Dp, class V = typename Dp::value>
    [[gnu::always_inline]] V dot(Dp& dp, const polar_words<V>& a, const polar_words<V>& n) const {
        return cartesian_dot(dp, a, n, tables_.config().entry_bits);
    }

private:
    light_table_range light_range_;
};

// Ernst et al. 1998 ("Gouraud bump mapping"): Phong computed straightforwardly, Cartesian.
// N'.L' and N'.H' as `cartesian` (3 multiplies, 2 adds each); the diffuse term by a multiplier,
// Ia ka + (Ii kd) max(0, N'.L') (1 multiply, 1 add; max(0, x) is a sign-bit select); the
// specular term from one power table, Ii ks max(0, N'.H')^n (the specular light table); D + S
// (1 add). With the specular path: 7 multiplies, 6 adds, 1 table (Table 1: 7, 5, 1; the
// ambient adder is the difference, docs/cost_model.md).
class ernst_illumination final : public illumination_algorithm {
public:
    ernst_illumination(const numeric_config& c, const phong_params& p) : illumination_algorithm(c, p) {
        shade_path_ = make_op_counts(4, 3, {});
        shade_path_with_h_ = make_op_counts(7, 6, {{table_id::specular, 1}});
        accumulate_path_ = make_op_counts(0, 2, {});
    }
    const char* name() const override { return "ernst"; }

protected:
    double compute_accumulate(double sum, double intensity, op_counts* each) override {
        return with_datapath(tables_, each, [&](auto dp) {
            const fixed_format& v = dp.formats().value;
            const auto ambient = dp.constant(phong_.ambient_intensity * phong_.ka, v);
            return value_of(dp.add(dp.exactly(sum), dp.sub(dp.exactly(intensity), ambient, v), v));
        });
    }
    shade_result compute_shade(const polar& l, const polar* h, const polar& n, op_counts* each) override {
        return with_datapath(tables_, each, [&](auto dp) {
            const fixed_format& v = dp.formats().value;
            const int entry_bits = tables_.config().entry_bits;
            const auto nt = input_angles(dp, n);
            shade_result r;
            const auto n_dot_l = cartesian_dot(dp, input_angles(dp, l), nt, entry_bits);
            const auto lit = is_negative(n_dot_l) ? dp.constant(0.0, v) : n_dot_l;  // sign-bit select
            const auto diffuse = dp.add(dp.constant(phong_.ambient_intensity * phong_.ka, v),
                                        dp.mul(dp.constant(phong_.light_intensity * phong_.kd, v), lit, v), v);
            r.n_dot_l = value_of(n_dot_l);
            r.diffuse = value_of(diffuse);
            r.intensity = r.diffuse;
            if (h) {
                const auto n_dot_h = cartesian_dot(dp, input_angles(dp, *h), nt, entry_bits);
                const auto specular = dp.read(table_id::specular, n_dot_h);
                r.n_dot_h = value_of(n_dot_h);
                r.specular = value_of(specular);
                r.intensity = value_of(dp.add(diffuse, specular, v));
            }
            return r;
        });
    }
};

// Wiring: a shift left by one.
inline double twice(double x) { return 2.0 * x; }
inline fixed_word twice(fixed_word x) { return {x.raw, x.frac - 1}; }

// Truga001 (Ikedo and Ma 1998), as the paper's section 2 describes it: Phong "as it is" in
// angular parameters, the reflection angle alpha by linear interpolation of the angles.
// Assumptions (docs/numeric_core.md, "Truga001"): N'.L' by the angular identity
//   N'.L' = cos(thL - thN') - sin thL sin thN' (1 - cos(phiL - phiN'))   (exact; 2 mul, 4 add,
//   4 reads), and alpha, the angle between N' and H', from the angles taken as linear (plane)
// coordinates about the pole, (theta cos phi, theta sin phi): alpha^2 = dx^2 + dy^2, exact on a
// meridian and at the pole, growing in error with theta; the specular table is addressed by
// 1 - alpha^2 / 2 (cos alpha to second order), alpha^2 / 2 limited to 2. Per alpha: 7 mul, 5 add
// (one a comparator), 4 reads.
class truga001_illumination final : public table_illumination<truga001_illumination> {
public:
    truga001_illumination(const numeric_config& c, const phong_params& p)
        : table_illumination(c, p, make_op_counts(2, 4, {{table_id::cos, 2}, {table_id::sin, 2}}), &alpha_path()) {}
    const char* name() const override { return "truga001"; }

    template <class Dp, class V = typename Dp::value>
    [[gnu::always_inline]] V dot(Dp& dp, const polar_words<V>& a, const polar_words<V>& n) const {
        const auto& f = dp.formats();
        const V dtheta = dp.sub(a.theta, n.theta, f.angle);
        const V dphi = dp.sub(a.phi, n.phi, f.angle);
        const V cos_dtheta = dp.read(table_id::cos, dtheta);
        const V sin_sin = dp.mul(dp.read(table_id::sin, a.theta), dp.read(table_id::sin, n.theta), f.value);
        const V one_minus = dp.sub(dp.constant(1.0, f.value), dp.read(table_id::cos, dphi), f.value);
        return dp.sub(cos_dtheta, dp.mul(sin_sin, one_minus, f.value), f.value);
    }
    template <class Dp, class V = typename Dp::value>
    [[gnu::always_inline]] V dot_h(Dp& dp, const polar_words<V>& a, const polar_words<V>& n) const {
        const fixed_format& v = dp.formats().value;
        auto plane_x = [&](const polar_words<V>& p) { return dp.mul(p.theta, dp.read(table_id::cos, p.phi), v); };
        auto plane_y = [&](const polar_words<V>& p) { return dp.mul(p.theta, dp.read(table_id::sin, p.phi), v); };
        const V dx2 = twice(dp.sub(plane_x(a), plane_x(n), v));  // 2 dx, 2 dy (turns)
        const V dy2 = twice(dp.sub(plane_y(a), plane_y(n), v));
        const V four_alpha2 = dp.add(dp.mul(dx2, dx2, v), dp.mul(dy2, dy2, v), v);
        // alpha^2 / 2 in radians = (2 pi)^2 / 2 * alpha^2 in turns = pi^2 / 2 * 4 alpha^2, limited
        // to 2 (a comparator and a select) so that the table's address stays in [-1, 1]
        const V half_alpha2 = dp.mul(dp.constant(pi * pi / 2.0, v), four_alpha2, v);
        const V two = dp.constant(2.0, v);
        const V limited = is_negative(dp.sub(two, half_alpha2, v)) ? two : half_alpha2;
        return dp.sub(dp.constant(1.0, v), limited, v);
    }

private:
    static const op_counts& alpha_path() {
        static const op_counts c = make_op_counts(7, 5, {{table_id::cos, 2}, {table_id::sin, 2}});
        return c;
    }
};

// A vector-indexed light map (IMEM's, Visa+'s): 2^bits x 2^bits entries addressed by the
// direction (phi, theta) of N' about the light (or half) vector; an entry holds the light
// table's function at the cell's centre, rounded to the table's entry format. Phong's content
// depends on theta only; the map has the phi address all the same (IMEM's maps are general).
// Float mode: the exact function of cos theta.
// Entry (row, column) = row x 2^bits + column: the row from theta, the column from phi.
constexpr double light_map_cells = static_cast<double>(1 << light_map_address_bits);
double light_map_row(double theta) { return std::min(std::floor(theta / pi * light_map_cells), light_map_cells - 1.0); }
uint32_t light_map_entry(const polar& about_a) {
    const auto row = static_cast<uint32_t>(std::max(0.0, light_map_row(about_a.theta)));
    const auto column = static_cast<uint32_t>(
        std::min(std::floor(wrap_phi(about_a.phi) / two_pi * light_map_cells), light_map_cells - 1.0));
    return row << light_map_address_bits | column;
}
// The word an entry of `row` holds.
fixed_word light_map_word(const lookup_table& light, double row) {
    return to_word(light.evaluate(std::cos((row + 0.5) / light_map_cells * pi)), light.entry_format());
}
double read_light_map(const lookup_table& light, const polar& about_a, bool float_mode) {
    const double c = std::cos(std::clamp(about_a.theta, 0.0, pi));
    if (float_mode) return light.exact(c);
    return value_of(light_map_word(light, light_map_row(about_a.theta)));
}

// The shell of the map designs: the map reads (diffuse map, specular map), D + S, and the
// ambient that accumulate_light takes back (Ia ka, the map's dark entry). `address` returns N'
// about A, counting its operations into the counts given.
class light_map_illumination : public illumination_algorithm {
public:
    light_map_illumination(const numeric_config& c, const phong_params& p, const op_counts& address_path)
        : illumination_algorithm(c, p) {
        shade_path_ = address_path;
        shade_path_ += make_op_counts(0, 0, {{table_id::diffuse, 1}});
        shade_path_with_h_ = shade_path_;
        shade_path_with_h_ += address_path;
        shade_path_with_h_ += make_op_counts(0, 1, {{table_id::specular, 1}});
        accumulate_path_ = make_op_counts(0, 2, {});
        const lookup_table& d = tables_[table_id::diffuse];
        ambient_ = tables_.config().float_mode ? d.exact(-1.0) : value_of(to_word(d.evaluate(-1.0), d.entry_format()));
    }

    int light_maps() const override { return 2; }
    int light_map_reads(const polar& l, const polar* h, const polar& n, uint32_t entries[2]) const override {
        op_counts uncounted;
        entries[0] = light_map_entry(address(l, n, uncounted));
        if (!h) return 1;
        entries[1] = light_map_entry(address(*h, n, uncounted));
        return 2;
    }
    uint64_t light_map_code(int map, uint32_t entry) const override {
        const lookup_table& light = tables_[map == 0 ? table_id::diffuse : table_id::specular];
        const fixed_word w = light_map_word(light, static_cast<double>(entry >> light_map_address_bits));
        return to_bits(w.raw, light.entry_format());
    }

protected:
    virtual polar address(const polar& a, const polar& n, op_counts& counts) const = 0;

    double compute_accumulate(double sum, double intensity, op_counts* each) override {
        return with_datapath(tables_, each, [&](auto dp) {
            const fixed_format& v = dp.formats().value;
            return value_of(dp.add(dp.exactly(sum), dp.sub(dp.exactly(intensity), dp.exactly(ambient_), v), v));
        });
    }
    shade_result compute_shade(const polar& l, const polar* h, const polar& n, op_counts* each) override {
        op_counts scratch;
        op_counts& c = each ? *each : scratch;
        const bool float_mode = tables_.config().float_mode;
        shade_result r;
        const polar about_l = address(l, n, c);
        r.n_dot_l = std::cos(about_l.theta);  // for comparison: the map has no dot product
        r.diffuse = read_light_map(tables_[table_id::diffuse], about_l, float_mode);
        ++c.table_reads[static_cast<int>(table_id::diffuse)];
        r.intensity = r.diffuse;
        if (h) {
            const polar about_h = address(*h, n, c);
            r.n_dot_h = std::cos(about_h.theta);
            r.specular = read_light_map(tables_[table_id::specular], about_h, float_mode);
            ++c.table_reads[static_cast<int>(table_id::specular)];
            r.intensity = with_datapath(tables_, each, [&](auto dp) {
                return value_of(dp.add(dp.exactly(r.diffuse), dp.exactly(r.specular), dp.formats().value));
            });
        }
        return r;
    }

private:
    double ambient_ = 0.0;
};

// IMEM (Kugler 1998) as the paper's sections 2 and 5.2 describe it: the normal in polar form,
// the diffuse and specular light maps addressed by a vector. Assumption (docs/numeric_core.md,
// "IMEM"): the map address is N' rotated into the frame of A (L or H) by the exact angular
// rotation (model/rotation_angular.cpp, its 15 reads per vector), standing in for IMEM's
// address-generation tables, which the sources found do not detail.
class imem_illumination final : public light_map_illumination {
public:
    imem_illumination(const numeric_config& c, const phong_params& p)
        : imem_illumination(c, p, make_rotation("exact-angular", c)) {}
    const char* name() const override { return "imem"; }

protected:
    polar address(const polar& a, const polar& n, op_counts& counts) const override {
        return rotation_->rotate_counting_each_op(n, a, nullptr, counts);
    }

private:
    imem_illumination(const numeric_config& c, const phong_params& p, std::unique_ptr<rotation_algorithm> r)
        : light_map_illumination(c, p, r->path_counts()), rotation_(std::move(r)) {}
    std::unique_ptr<rotation_algorithm> rotation_;
};

// Visa+ (Bennebroek, Ernst, Russeler, Wittig 1997), float mode only: the light maps addressed
// by N' about A through a divide and an atan (the paper's section 2). Assumption
// (docs/numeric_core.md, "Visa+"): N' goes through A's frame (e_theta(A), e_phi(A), A: 9 mul,
// 6 add, the per-pixel matrix given, as SGI's), phi = atan(y / x) (1 divide, 1 atan read), the
// map's second address is z = cos theta itself. Always float mode (as `reference`).
class visa_illumination final : public light_map_illumination {
public:
    visa_illumination(const numeric_config& c, const phong_params& p)
        : light_map_illumination(c, p, make_op_counts(9, 6, {{table_id::atan, 1}}, 1)) {}
    const char* name() const override { return "visa"; }

protected:
    polar address(const polar& a, const polar& n, op_counts& counts) const override {
        return with_datapath(tables_, &counts, [&](auto dp) {
            const fixed_format& v = dp.formats().value;
            const reference_frame fr = frame_of(a, nullptr);
            const glm::dvec3 nv = to_cartesian(n);
            auto row = [&](const glm::dvec3& r) {
                return dp.add(dp.add(dp.mul(dp.input(r.x, v), dp.input(nv.x, v), v), dp.mul(dp.input(r.y, v), dp.input(nv.y, v), v), v),
                              dp.mul(dp.input(r.z, v), dp.input(nv.z, v), v), v);
            };
            const auto x = row(fr.t), y = row(fr.b), z = row(fr.n);
            const auto ratio = dp.div(y, x, dp.formats().ratio);
            const auto atan_turns = dp.read(table_id::atan, ratio);
            const double phi = turns_to_radians(value_of(quadrant_phi(atan_turns, is_negative(y), is_negative(x))));
            return polar{wrap_phi(phi), std::acos(std::clamp(value_of(z), -1.0, 1.0))};
        });
    }
};

// Double precision, exact Phong: the ground truth. Counts nothing.
class reference_illumination final : public illumination_algorithm {
public:
    using illumination_algorithm::illumination_algorithm;
    const char* name() const override { return "reference"; }

protected:
    double compute_accumulate(double sum, double intensity, op_counts*) override {
        return sum + (intensity - phong_.ambient_intensity * phong_.ka);
    }
    shade_result compute_shade(const polar& l, const polar* h, const polar& n, op_counts*) override {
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

uint32_t illumination_algorithm::light_map_entry_bytes() const {
    const int bits = std::max(tables_[table_id::diffuse].entry_format().bits, tables_[table_id::specular].entry_format().bits);
    return static_cast<uint32_t>(bits + 7) / 8;
}
int illumination_algorithm::light_map_reads(const polar&, const polar*, const polar&, uint32_t[2]) const { return 0; }
uint64_t illumination_algorithm::light_map_code(int, uint32_t) const {
    throw model_bug(std::string("illumination '") + name() + "' has no light maps");
}

bool reads_light_maps(const std::string& name) {
    return make_illumination(name, numeric_config{}, phong_params{})->light_maps() > 0;
}

const std::vector<std::string>& illumination_algorithm_names() {
    static const std::vector<std::string> names{"paper",    "kim",  "cartesian", "ernst",
                                                "truga001", "imem", "visa",      "cartesian-positive",
                                                "reference"};
    return names;
}

namespace {

std::unique_ptr<illumination_algorithm> make_algorithm(const std::string& name, const numeric_config& config,
                                                       const phong_params& phong,
                                                       const illumination_options& options) {
    if (name == "paper")
        return std::make_unique<paper_illumination>(config, phong, options.printed_e8_sign);
    if (name == "kim") return std::make_unique<kim_illumination>(config, phong);
    if (name == "cartesian") return std::make_unique<cartesian_illumination>(config, phong);
    if (name == "cartesian-positive")
        return std::make_unique<cartesian_illumination>(config, phong, light_table_range::positive);
    if (name == "ernst") return std::make_unique<ernst_illumination>(config, phong);
    if (name == "truga001") return std::make_unique<truga001_illumination>(config, phong);
    if (name == "imem") return std::make_unique<imem_illumination>(config, phong);
    if (name == "visa") {  // float mode only (docs/numeric_core.md, "Visa+")
        numeric_config exact = config;
        exact.float_mode = true;
        return std::make_unique<visa_illumination>(exact, phong);
    }
    if (name == "reference") {
        numeric_config exact = config;
        exact.float_mode = true;
        return std::make_unique<reference_illumination>(exact, phong);
    }
    throw model_bug("unknown illumination algorithm '" + name +
                                "' (one of: paper, kim, cartesian, ernst, truga001, imem, visa, cartesian-positive, reference)");
}

}  // namespace

std::unique_ptr<illumination_algorithm> make_illumination(const std::string& name,
                                                          const numeric_config& config,
                                                          const phong_params& phong,
                                                          const illumination_options& options) {
    std::unique_ptr<illumination_algorithm> a = make_algorithm(name, config, phong, options);
    a->set_specular_gate(options.specular_gate);
    return a;
}

}  // namespace bumpsim
