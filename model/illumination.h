// Illumination in reference space: N'.L', N'.H', then Phong (eq. 2) through the diffuse and
// specular light tables. One interface, several implementations.
#pragma once

#include "model/datapath.h"
#include "model/numeric/polar.h"
#include "tables/table_set.h"

#include <memory>
#include <string>
#include <vector>

namespace bumpsim {

struct shade_result {
    double n_dot_l = 0.0;
    double n_dot_h = 0.0;   // 0 when the specular path is skipped
    double diffuse = 0.0;   // diffuse light table: Ia ka + Ii kd max(0, N'.L') (ambient folded in)
    double specular = 0.0;  // specular light table: Ii ks max(0, N'.H')^n
    double intensity = 0.0; // diffuse + specular
};

struct illumination_options {
    // Reproduce eqs. 28/29 as printed (erratum E8: the sin-sin term's sign flipped), for study.
    bool printed_e8_sign = false;
    // Drop the specular term where N'.L' <= 0 (the light is behind the perturbed surface): a
    // sign-bit select after the dot products, no operation counted. The paper keeps it (eq. 2).
    bool specular_gate = false;
};

class illumination_algorithm {
public:
    illumination_algorithm(const numeric_config& config, const phong_params& phong,
                           light_table_range light_range = light_table_range::whole)
        : tables_(config, phong, light_range), phong_(phong) {}
    // iu.specular_gate (illumination_options::specular_gate), set once after construction.
    void set_specular_gate(bool on) { specular_gate_ = on; }
    bool specular_gate() const { return specular_gate_; }
    virtual ~illumination_algorithm() = default;
    illumination_algorithm(const illumination_algorithm&) = delete;
    illumination_algorithm& operator=(const illumination_algorithm&) = delete;

    virtual const char* name() const = 0;
    // l, h and n_perturbed in reference space. `h` null skips the specular path entirely
    // (ks = 0: nothing is read or computed for it). Adds shade_path_counts(h) to counts().
    shade_result shade(const polar& l, const polar* h, const polar& n_perturbed) {
        const shade_result r = gated(compute_shade(l, h, n_perturbed, nullptr));
        tally_.add(h ? with_h_path : shade_path);
        return r;
    }
    // A batch: out[i] = shade(l[i], h ? &h[i] : nullptr, n[i]) for i < count, the same results
    // and counts, computed as lane arrays (model/datapath.h, "Batch arithmetic") where an
    // algorithm has that form.
    void shade_batch(const polar* l, const polar* h, const polar* n, shade_result* out, size_t count) {
        compute_shade_batch(l, h, n, out, count);
        for (size_t i = 0; i < count; ++i) out[i] = gated(out[i]);
        tally_.add(h ? with_h_path : shade_path, count);
    }
    // Several lights (all of intensity Ii): the intensity of light k > 0, from shade(), added
    // to the sum of the lights before it without its ambient term (the diffuse table folds
    // Ia ka into every light): sum + (intensity - Ia ka), two adders.
    double accumulate_light(double sum, double intensity) {
        const double r = compute_accumulate(sum, intensity, nullptr);
        tally_.add(accumulate_path);
        return r;
    }
    // Counts calls that were computed elsewhere on this one's behalf (by the threads that shade
    // ahead, model/render/block_shading.h): `shades` shade() calls with or without H and
    // `accumulates` accumulate_light() calls.
    void count_calls(bool with_h, uint64_t shades, uint64_t accumulates) {
        tally_.add(with_h ? with_h_path : shade_path, shades);
        tally_.add(accumulate_path, accumulates);
    }
    // The same results, counting each operation as it is performed into `each` (counts() is
    // left alone): what the path tables are checked against (tests/core/test_counts.cpp).
    shade_result shade_counting_each_op(const polar& l, const polar* h, const polar& n, op_counts& each) {
        return gated(compute_shade(l, h, n, &each));
    }
    double accumulate_light_counting_each_op(double sum, double intensity, op_counts& each) {
        return compute_accumulate(sum, intensity, &each);
    }
    // The operations of one call (one path per call, the same for every input).
    const op_counts& shade_path_counts(bool with_h) const { return with_h ? shade_path_with_h_ : shade_path_; }
    const op_counts& accumulate_path_counts() const { return accumulate_path_; }

    const op_counts& counts() const {
        fold_calls();
        return counts_;
    }
    void reset_counts() {
        tally_.clear();
        counts_ = {};
        tables_.reset_accesses();
    }
    // The tables, their access counters up to date.
    const table_set& tables() const {
        fold_calls();
        return tables_;
    }
    const phong_params& phong() const { return phong_; }

    // The vector-indexed light maps of the map designs (imem, visa; none for the table designs):
    // map 0 the diffuse map, map 1 the specular one, each light_map_entries() entries of
    // `entry_bytes` bytes (the light table's entry code, little-endian).
    virtual int light_maps() const { return 0; }
    uint32_t light_map_entry_bytes() const;
    // The entries one shade(l, h, n) reads, diffuse then specular (h null: diffuse only), into
    // `entries`; returns how many (0 for the table designs). Counts nothing.
    virtual int light_map_reads(const polar& l, const polar* h, const polar& n, uint32_t entries[2]) const;
    // The code stored at `entry` of map `map`: what shade() reads there in bit-accurate mode.
    virtual uint64_t light_map_code(int map, uint32_t entry) const;

protected:
    // The algorithm itself; `each` non-null counts every operation into it.
    virtual shade_result compute_shade(const polar& l, const polar* h, const polar& n, op_counts* each) = 0;
    virtual double compute_accumulate(double sum, double intensity, op_counts* each) = 0;
    // shade_batch's computation (neither gated nor counted here): compute_shade per fragment
    // unless an algorithm computes lane arrays.
    virtual void compute_shade_batch(const polar* l, const polar* h, const polar* n, shade_result* out, size_t count) {
        for (size_t i = 0; i < count; ++i) out[i] = compute_shade(l[i], h ? &h[i] : nullptr, n[i], nullptr);
    }

    table_set tables_;
    phong_params phong_;
    op_counts shade_path_, shade_path_with_h_, accumulate_path_;  // set by the implementations

private:
    // The specular gate: where N'.L' <= 0 the intensity is the diffuse table's value alone (the
    // value the path without H gives), the specular term 0.
    shade_result gated(shade_result r) const {
        if (specular_gate_ && r.n_dot_l <= 0.0) {
            r.specular = 0.0;
            r.intensity = r.diffuse;
        }
        return r;
    }
    bool specular_gate_ = false;

    // The calls of each path not yet in counts_ and the tables' counters.
    enum : size_t { shade_path, with_h_path, accumulate_path };
    void fold_calls() const {
        tally_.fold({&shade_path_, &shade_path_with_h_, &accumulate_path_}, counts_, tables_);
    }
    mutable path_tally<3> tally_;
    mutable op_counts counts_;
};

const std::vector<std::string>& illumination_algorithm_names();
// Throws model_bug for an unknown name (the callers take names from the lists above).
std::unique_ptr<illumination_algorithm> make_illumination(const std::string& name,
                                                          const numeric_config& config,
                                                          const phong_params& phong,
                                                          const illumination_options& options = {});

// Whether the illumination `name` (a make_illumination name) reads light maps (light_maps() > 0).
bool reads_light_maps(const std::string& name);

// The address width of each angle of the vector-indexed light maps of the `imem` and `visa`
// illuminations: 2^20 entries (section 5.2: "2^20 x 16 bits and more").
constexpr int light_map_address_bits = 10;
constexpr uint32_t light_map_entries = uint32_t{1} << (2 * light_map_address_bits);

// An intensity as an 8-bit output level: round(clamp(I, 0, 1) * 255). Inline: three calls per
// fragment. The rounded value lies in (0.5, 255.5], so truncation is its floor.
inline int to_8bit(double intensity) {
    if (!(intensity > 0.0)) return 0;  // also NaN
    return static_cast<int>((intensity < 1.0 ? intensity : 1.0) * 255.0 + 0.5);
}

}  // namespace bumpsim
