#include "model/datapath.h"

#include <cmath>

namespace bumpsim {

uint64_t op_counts::table_accesses() const {
    uint64_t s = 0;
    for (uint64_t r : table_reads) s += r;
    return s;
}

op_counts& op_counts::operator+=(const op_counts& o) {
    multiplies += o.multiplies;
    adds += o.adds;
    divides += o.divides;
    square_roots += o.square_roots;
    for (int i = 0; i < table_count; ++i) table_reads[i] += o.table_reads[i];
    return *this;
}

bool op_counts::operator==(const op_counts& o) const {
    return multiplies == o.multiplies && adds == o.adds && divides == o.divides &&
           square_roots == o.square_roots && table_reads == o.table_reads;
}

datapath_formats datapath_formats::for_width(int bits) {
    datapath_formats f;
    f.angle = {bits, bits - 3, true};
    f.value = {bits, bits - 4, true};
    f.ratio = {bits, bits / 2, true};
    return f;
}

datapath::datapath(const table_set& tables, op_counts& counts)
    : tables_(tables),
      counts_(counts),
      float_mode_(tables.config().float_mode),
      formats_(datapath_formats::for_width(tables.config().datapath_bits)) {}

double datapath::div(double a, double b, const fixed_format& f) {
    ++counts_.divides;
    if (b == 0.0) {  // a hardware divider saturates; so does the model, in both modes
        const double big = f.max_value();
        return a == 0.0 ? 0.0 : (a > 0.0 ? big : -big);
    }
    return float_mode_ ? a / b : quantize(static_cast<long double>(a) / b, f);
}

double datapath::sqrt(double a, const fixed_format& f) {
    ++counts_.square_roots;
    const double r = a > 0.0 ? std::sqrt(a) : 0.0;
    return float_mode_ ? r : quantize(static_cast<long double>(std::sqrt(static_cast<long double>(a > 0 ? a : 0))), f);
}

double wrap_signed_turns(double t) { return t - std::floor(t + 0.5); }
double wrap_unsigned_turns(double t) {
    const double w = t - std::floor(t);
    return w >= 1.0 ? 0.0 : w;
}

}  // namespace bumpsim
