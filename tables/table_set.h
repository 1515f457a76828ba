// The ROMs of the paper's units, generated for a numeric configuration.
//
// Angles going into and coming out of tables are in turns (1 turn = 2 pi, see model/polar.h).
#pragma once

#include "tables/lookup_table.h"
#include "model/numeric/polar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>

namespace bumpsim {

// The periodic tables' functions, shared by their recipes (tables/table_set.cpp) and float
// mode's paired read (table_set::exact_pair).
namespace table_functions {
// Float mode's 1/sin and 1/cos: exact up to a bound far beyond any angle the inputs can
// resolve, so that 0 * (1/0) is 0 and not NaN.
constexpr double float_limit = 1e15;
inline double sin_of_turns(double x) { return std::sin(two_pi * x); }
inline double cos_of_turns(double x) { return std::cos(two_pi * x); }
inline double saturated_reciprocal(double v, double lim) { return std::clamp(1.0 / v, -lim, lim); }
}  // namespace table_functions

// Every table any algorithm reads. The names are the keys of the access counters in reports.
enum class table_id : int {
    sin,       // sin(2 pi x)                 VRU sin & cos ROM
    cos,       // cos(2 pi x)                 VRU sin & cos ROM; IU cosine tables
    asin,      // asin(x) in turns            VRU (eq. 7)
    atan,      // atan(|x|) in turns          VRU (eq. 10), minifloat address
    rsin,      // 1 / sin(2 pi x), saturated  VRU 1/sin & 1/cos ROM (eq. 10)
    rcos,      // 1 / cos(2 pi x), saturated  VRU 1/sin & 1/cos ROM (eq. 31)
    tprop,     // 1 - acos(|y|) / 90 deg      VRU T_prop (eq. 30)
    recip,     // 1 / m, m in [1, 2]          exact-angular: divisor of the atan ratio (after a
               //                             normalising shift, as a floating divider does)
    atan_octant,  // atan(x), x in [0, 1]     exact-angular: octant-reduced atan2
    sec_octant,   // 1 / cos(2 pi x), x in [0, 1/8]: exact-angular, rho from max(|x'|, |y'|)
    diffuse,   // Ia ka + Ii kd max(0, x)     IU diffuse light table (ambient folded in)
    specular,  // Ii ks max(0, x)^n           IU specular light table
    count_
};
constexpr int table_count = static_cast<int>(table_id::count_);
const char* table_name(table_id id);

// The binary point of each table's entries at 16-bit entries (fixed_format::for_range of the
// table's range, tables/table_set.cpp) as a constant, for the datapath of constant formats
// (model/datapath.h, fixed_arith_paper_formats); -1 for the light tables, whose range follows the
// material. table_set checks each table against it when it builds one.
constexpr int entry_frac_at_16_bits(table_id id) {
    switch (id) {
        case table_id::sin: case table_id::cos: return 14;  // s16.14, +-1
        case table_id::asin: return 16;                      // s16.16, +-1/4 turn
        case table_id::atan: return 17;                      // u16.17, [0, 1/4] turn
        case table_id::rsin: case table_id::rcos: return 7;  // s16.7, +-128
        case table_id::tprop: case table_id::recip: return 15;  // u16.15, [0, 1]
        case table_id::atan_octant: return 18;               // u16.18, [0, 1/8] turn
        case table_id::sec_octant: return 15;                // u16.15, [1, sqrt 2]
        default: return -1;
    }
}

// The light tables' binary point at 16-bit entries for every material whose diffuse
// (Ia ka + Ii kd) and specular (Ii ks) maxima are below 2: u16.15, the paper's material's and
// every built-in scene's (table_set::paper_formats says whether a table set's are).
constexpr int light_entry_frac_at_16_bits = 15;

// The kind of each table's index map (tables/table_set.cpp), as a constant for the same datapath;
// checked when a table is built.
constexpr index_map::kind index_kind_of(table_id id) {
    switch (id) {
        case table_id::sin: case table_id::cos: case table_id::rsin: case table_id::rcos:
            return index_map::kind::periodic;
        case table_id::atan: return index_map::kind::minifloat;
        default: return index_map::kind::linear;
    }
}

// Phong parameters (eq. 2): I = Ia ka + Ii (kd max(0, N'.L') + ks max(0, N'.H')^n).
// Eq. 2 as printed omits kd and the Ii on the specular term; the paper's k's sum to 1.
struct phong_params {
    double ambient_intensity = 1.0;  // Ia
    double light_intensity = 1.0;    // Ii
    double ka = 0.1;
    double kd = 0.6;
    double ks = 0.3;
    double shininess = 16.0;  // n
};

// Whether the specular path runs for a material (ks = 0 switches H off: not interpolated,
// rotated nor shaded).
inline bool specular_enabled(const phong_params& p) { return p.ks != 0.0; }

// How the units compute: exact functions and unquantised arithmetic (float mode), or ROM
// tables and fixed-point datapath words (bit-accurate mode).
struct numeric_config {
    bool float_mode = false;
    int index_bits = 10;        // table address width, 4..16
    int entry_bits = 16;        // table entry width, 8..32
    int light_index_bits = 0;   // light tables' address width; 0 = same as index_bits
    int datapath_bits = 32;     // adders and multipliers, 16..32 (the paper's: 32)

    int effective_light_index_bits() const {
        return light_index_bits > 0 ? light_index_bits : index_bits;
    }
    // Throws model_bug naming the field when a value is out of range (the parameters are validated before).
    void validate() const;
    std::string describe() const;  // "float" or e.g. "10-bit tables, 16-bit entries, 32-bit datapath"
};

// The domain of the diffuse and specular tables: N'.A' over [-1, 1] (the paper's), or over [0, 1]
// only (max(0, x) is constant below 0; the saturating linear address sends every negative x to
// the entry at 0), which halves the step at the same address width (docs/numeric_core.md,
// "angular-xyz").
enum class light_table_range { whole, positive };

// Each table is generated when a unit first reads it: a unit reads only the ROMs it uses (a VRU
// that rotates nothing, no object having a bump map, reads none), and no table is generated twice
// in a process while some table_set holds it: table sets of the same widths (and, for the light
// tables, the same material) share one read-only table, whichever thread reads it first (the
// shading threads, model/render/block_shading.h, and the pipeline's units). The entries are the
// same whenever and wherever they are built. What a table_set keeps for itself is its access
// counters: one table_set belongs to one unit and one thread (each shader owns its algorithms).
class table_set {
public:
    table_set(const numeric_config& config, const phong_params& phong = {},
              light_table_range light_range = light_table_range::whole);

    const lookup_table& operator[](table_id id) const {
        const std::shared_ptr<const lookup_table>& t = tables_[static_cast<int>(id)];
        return t ? *t : fetch(id);
    }
    // Float mode's reads of two tables at one argument: {(*this)[a].exact(x), (*this)[b].exact(x)}.
    // sin and cos (either order), and 1/sin and 1/cos, come from one glibc sincos, which gives
    // the same doubles as sin and cos (checked by tests/core/test_datapath.cpp).
    // Inline: the algorithms name the tables by constants, so the tests below fold away.
    std::pair<double, double> exact_pair(table_id a, table_id b, double x) const;
    // Whether this set has read table `id` (and so holds it, generated here or shared).
    bool built(table_id id) const { return tables_[static_cast<int>(id)] != nullptr; }
    // The format of table `id`'s entries, without generating it.
    const fixed_format& entry_format(table_id id) const { return entry_formats_[static_cast<int>(id)]; }
    // Whether the tables are those of the paper's datapath, whose formats model/datapath.h's
    // fixed_arith_paper_formats holds as constants: 32-bit words, 16-bit entries, the light
    // tables' at light_entry_frac_at_16_bits. Decided once, when the set is made.
    bool paper_formats() const { return paper_formats_; }
    const numeric_config& config() const { return config_; }

    // This unit's reads of table `id`: the algorithms record them per call (model/datapath.h,
    // path_tally), without generating the table.
    void record_accesses(table_id id, uint64_t n) const { accesses_[static_cast<int>(id)] += n; }
    uint64_t accesses(table_id id) const { return accesses_[static_cast<int>(id)]; }
    void reset_accesses() { accesses_ = {}; }

    // What a table's entries depend on, the key under which table sets share it: the table, its
    // index map and entry format whole, and the bits of the doubles its function closes over.
    struct table_key {
        int id = 0;
        int index_kind = 0, index_bits = 0, exp_bits = 0, emin = 0;
        uint64_t lo = 0, hi = 0;  // the index map's range, as bits
        int entry_bits = 0, entry_frac = 0;
        bool entry_signed = false;
        std::array<uint64_t, 3> parameters{};
        bool operator<(const table_key& o) const;
    };

private:
    const lookup_table& fetch(table_id id) const;

    numeric_config config_;
    std::array<std::function<std::unique_ptr<lookup_table>()>, table_count> recipes_;
    std::array<table_key, table_count> keys_;
    std::array<fixed_format, table_count> entry_formats_;
    bool paper_formats_ = false;
    mutable std::array<std::shared_ptr<const lookup_table>, table_count> tables_;
    mutable std::array<uint64_t, table_count> accesses_{};
};

inline std::pair<double, double> table_set::exact_pair(table_id a, table_id b, double x) const {
    using namespace table_functions;
    const bool sin_cos = a == table_id::sin && b == table_id::cos;
    const bool cos_sin = a == table_id::cos && b == table_id::sin;
    const bool reciprocals = a == table_id::rsin && b == table_id::rcos;
    if (!sin_cos && !cos_sin && !reciprocals) return {(*this)[a].exact(x), (*this)[b].exact(x)};
    (void)(*this)[a];  // held, as every read holds the tables it reads (table_set::built)
    (void)(*this)[b];
    double s = 0.0, c = 0.0;
    sincos(two_pi * x, &s, &c);  // the argument of sin_of_turns and cos_of_turns
    if (cos_sin) return {c, s};
    if (reciprocals) return {saturated_reciprocal(s, float_limit), saturated_reciprocal(c, float_limit)};
    return {s, c};
}

}  // namespace bumpsim
