#include "tables/table_set.h"
#include "model/errors.h"

#include "model/numeric/polar.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <tuple>

namespace bumpsim {

const char* table_name(table_id id) {
    switch (id) {
        case table_id::sin: return "sin";
        case table_id::cos: return "cos";
        case table_id::asin: return "asin";
        case table_id::atan: return "atan";
        case table_id::rsin: return "rsin";
        case table_id::rcos: return "rcos";
        case table_id::tprop: return "tprop";
        case table_id::recip: return "recip";
        case table_id::atan_octant: return "atan_octant";
        case table_id::sec_octant: return "sec_octant";
        case table_id::diffuse: return "diffuse";
        case table_id::specular: return "specular";
        case table_id::count_: break;
    }
    return "?";
}

void numeric_config::validate() const {
    auto check = [](const char* key, int v, int lo, int hi) {
        if (v < lo || v > hi)
            throw model_bug(std::string(key) + " = " + std::to_string(v) +
                                        " is out of range [" + std::to_string(lo) + ", " +
                                        std::to_string(hi) + "]");
    };
    check("index_bits", index_bits, 4, 16);
    check("entry_bits", entry_bits, 8, 32);
    if (light_index_bits != 0) check("light_index_bits", light_index_bits, 4, 16);
    check("datapath_bits", datapath_bits, 16, 32);
}

std::string numeric_config::describe() const {
    if (float_mode) return "float";
    std::ostringstream s;
    s << index_bits << "-bit tables, " << entry_bits << "-bit entries, " << datapath_bits
      << "-bit datapath";
    if (light_index_bits) s << ", " << light_index_bits << "-bit light tables";
    return s.str();
}

namespace {

constexpr double quarter = 0.25;  // 90 degrees in turns

// Largest magnitude of the saturating reciprocal tables: half the entry's integer range.
double reciprocal_limit(int entry_bits) { return std::ldexp(1.0, (entry_bits + 1) / 2 - 1); }

using namespace table_functions;

uint64_t bits_of(double x) {
    uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

// The tables some table_set holds, by what their entries depend on. Each is generated once while
// any set holds it, by the first thread that reads it; the others wait for it at the lock (the
// generation of a whole frame's tables is a few million instructions, once).
std::shared_ptr<const lookup_table> shared_table(const table_set::table_key& key,
                                                 const std::function<std::unique_ptr<lookup_table>()>& make) {
    static std::mutex mutex;
    static std::map<table_set::table_key, std::weak_ptr<const lookup_table>> tables;
    std::lock_guard<std::mutex> lock(mutex);
    std::weak_ptr<const lookup_table>& held = tables[key];
    if (std::shared_ptr<const lookup_table> t = held.lock()) return t;
    std::shared_ptr<const lookup_table> t = make();
    held = t;
    return t;
}

}  // namespace

bool table_set::table_key::operator<(const table_key& o) const {
    return std::tie(id, index_kind, index_bits, exp_bits, emin, lo, hi, entry_bits, entry_frac, entry_signed, parameters) <
           std::tie(o.id, o.index_kind, o.index_bits, o.exp_bits, o.emin, o.lo, o.hi, o.entry_bits, o.entry_frac,
                    o.entry_signed, o.parameters);
}

table_set::table_set(const numeric_config& config, const phong_params& phong, light_table_range light_range)
    : config_(config) {
    config_.validate();
    const int n = config_.index_bits;
    const int e = config_.entry_bits;
    const int nl = config_.effective_light_index_bits();
    const double rlim = reciprocal_limit(e);
    using fmt = fixed_format;
    const bool positive = light_range == light_table_range::positive;
    // The key (table_key) is formed from what makes a recipe: its index map and entry format
    // whole, and `parameters`, the doubles its function closes over (table sets with equal keys
    // share the table).
    auto put = [&](table_id id, std::string function, std::function<double(double)> f,
                   index_map idx, fixed_format entry, std::string domain,
                   std::function<double(double)> exact = nullptr, std::array<double, 3> parameters = {}) {
        table_key& key = keys_[static_cast<int>(id)];
        key.id = static_cast<int>(id);
        key.index_kind = static_cast<int>(idx.type);
        key.index_bits = idx.bits;
        key.exp_bits = idx.exp_bits;
        key.emin = idx.emin;
        key.lo = bits_of(idx.lo);
        key.hi = bits_of(idx.hi);
        key.entry_bits = entry.bits;
        key.entry_frac = entry.frac;
        key.entry_signed = entry.is_signed;
        for (size_t i = 0; i < parameters.size(); ++i) key.parameters[i] = bits_of(parameters[i]);
        entry_formats_[static_cast<int>(id)] = entry;
        recipes_[static_cast<int>(id)] = [=] {
            return std::make_unique<lookup_table>(table_name(id), function, f, idx, entry, domain, exact);
        };
    };
    put(table_id::sin, "sin(2 pi x)", sin_of_turns,
        index_map::periodic(n), fmt::for_range(e, 1.0, true), "x in turns, one period");
    put(table_id::cos, "cos(2 pi x)", cos_of_turns,
        index_map::periodic(n), fmt::for_range(e, 1.0, true), "x in turns, one period");
    put(table_id::asin, "asin(x) / (2 pi), in turns",
        [](double x) { return std::asin(std::clamp(x, -1.0, 1.0)) / two_pi; },
        index_map::linear(n, -1.0, 1.0), fmt::for_range(e, quarter, true), "x in [-1, 1]");
    put(table_id::atan, "atan(|x|) / (2 pi), in turns",
        [](double x) { return std::atan(std::fabs(x)) / two_pi; },
        index_map::minifloat(n, 512.0), fmt::for_range(e, quarter, false), "|x| in [0, 512)");
    put(table_id::rsin, "1 / sin(2 pi x), saturated",
        [=](double x) { return saturated_reciprocal(sin_of_turns(x), rlim); },
        index_map::periodic(n), fmt::for_range(e, rlim, true), "x in turns, one period",
        [](double x) { return saturated_reciprocal(sin_of_turns(x), float_limit); }, {rlim});
    put(table_id::rcos, "1 / cos(2 pi x), saturated",
        [=](double x) { return saturated_reciprocal(cos_of_turns(x), rlim); },
        index_map::periodic(n), fmt::for_range(e, rlim, true), "x in turns, one period",
        [](double x) { return saturated_reciprocal(cos_of_turns(x), float_limit); }, {rlim});
    put(table_id::tprop, "1 - acos(|y|) / 90 deg (eq. 30)",
        [](double y) { return 1.0 - std::acos(std::clamp(std::fabs(y), 0.0, 1.0)) / (pi / 2); },
        index_map::linear(n, 0.0, 1.0), fmt::for_range(e, 1.0, false), "|y| in [0, 1]");
    put(table_id::recip, "1 / m, the mantissa of a normalised divisor",
        [](double m) { return 1.0 / std::clamp(m, 1.0, 2.0); },
        index_map::linear(n, 1.0, 2.0), fmt::for_range(e, 1.0, false), "m in [1, 2]");
    put(table_id::atan_octant, "atan(x) / (2 pi), in turns",
        [](double x) { return std::atan(std::clamp(x, 0.0, 1.0)) / two_pi; },
        index_map::linear(n, 0.0, 1.0), fmt::for_range(e, 0.125, false), "x in [0, 1]");
    put(table_id::sec_octant, "1 / cos(2 pi x)",
        [](double x) { return 1.0 / std::cos(two_pi * std::clamp(x, 0.0, 0.125)); },
        index_map::linear(n, 0.0, 0.125), fmt::for_range(e, std::sqrt(2.0), false),
        "x in [0, 1/8] turn");

    const double ambient = phong.ambient_intensity * phong.ka;
    const double dmax = ambient + phong.light_intensity * phong.kd;
    const double smax = phong.light_intensity * phong.ks;
    const double ii = phong.light_intensity, kd = phong.kd, ks = phong.ks, sh = phong.shininess;
    const double light_lo = positive ? 0.0 : -1.0;
    put(table_id::diffuse, "Ia ka + Ii kd max(0, x)",
        [=](double x) { return ambient + ii * kd * std::max(0.0, x); },
        index_map::linear(nl, light_lo, 1.0), fmt::for_range(e, std::max(dmax, 1.0), false),
        positive ? "x = N'.L' in [0, 1] (below 0: the entry at 0)" : "x = N'.L' in [-1, 1]", nullptr, {ambient, ii, kd});
    put(table_id::specular, "Ii ks max(0, x)^n",
        [=](double x) { return ii * ks * std::pow(std::max(0.0, x), sh); },
        index_map::linear(nl, light_lo, 1.0), fmt::for_range(e, std::max(smax, 1.0), false),
        positive ? "x = N'.H' in [0, 1] (below 0: the entry at 0)" : "x = N'.H' in [-1, 1]", nullptr, {ii, ks, sh});
    paper_formats_ = config_.datapath_bits == 32 && config_.entry_bits == 16 &&
                     entry_format(table_id::diffuse).frac == light_entry_frac_at_16_bits &&
                     entry_format(table_id::specular).frac == light_entry_frac_at_16_bits;
}

const lookup_table& table_set::fetch(table_id id) const {
    std::shared_ptr<const lookup_table>& t = tables_[static_cast<int>(id)];
    t = shared_table(keys_[static_cast<int>(id)], recipes_[static_cast<int>(id)]);
    if (t->index().type != index_kind_of(id))
        throw model_bug("table " + t->name() + ": its index map is not of the kind index_kind_of says");
    const int constant_frac = entry_frac_at_16_bits(id);
    if (t->entry_format().bits == 16 && constant_frac >= 0 && t->entry_format().frac != constant_frac)
        throw model_bug("table " + t->name() + ": its 16-bit entries are " + t->entry_format().describe() +
                        ", entry_frac_at_16_bits says " + std::to_string(constant_frac) + " fraction bits");
    return *t;
}

}  // namespace bumpsim
