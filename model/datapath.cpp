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

op_counts op_counts::times(uint64_t n) const {
    op_counts r;
    r.multiplies = multiplies * n;
    r.adds = adds * n;
    r.divides = divides * n;
    r.square_roots = square_roots * n;
    for (int i = 0; i < table_count; ++i) r.table_reads[i] = table_reads[i] * n;
    return r;
}

bool op_counts::operator==(const op_counts& o) const {
    return multiplies == o.multiplies && adds == o.adds && divides == o.divides &&
           square_roots == o.square_roots && table_reads == o.table_reads;
}

op_counts make_op_counts(uint64_t multiplies, uint64_t adds,
                         std::initializer_list<std::pair<table_id, uint64_t>> reads,
                         uint64_t divides, uint64_t square_roots) {
    op_counts c;
    c.multiplies = multiplies;
    c.adds = adds;
    c.divides = divides;
    c.square_roots = square_roots;
    for (const auto& [id, n] : reads) c.table_reads[static_cast<int>(id)] += n;
    return c;
}

void record_table_accesses(const table_set& tables, const op_counts& c) {
    for (int i = 0; i < table_count; ++i)
        if (c.table_reads[i]) tables.record_accesses(static_cast<table_id>(i), c.table_reads[i]);
}



}  // namespace bumpsim
