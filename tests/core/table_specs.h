// What each ROM table must hold, stated independently of the generators in tables/: the
// function (with the saturation that is part of its design), the input domain the units use,
// and the largest slope |f'| over an interval, which bounds the error of reading a value
// between two grid points.
#pragma once

#include "tables/table_set.h"

#include <functional>
#include <vector>

namespace bumpsim::testing {

struct table_spec {
    table_id id;
    std::function<double(double)> f;                 // the entries' function, saturated by design
    std::function<double(double)> exact;             // what float mode must return
    std::function<double(double, double)> max_slope; // max |f'| on [u, v]; +inf where singular
    double lo, hi;                                   // sampled input domain
    bool is_signed;                                  // entry format signedness
    bool saturates;                                  // |f| is clamped to `limit` by design
    double limit;
};

// 1/sin and 1/cos saturate at half the entry's integer range: 2^(ceil(e / 2) - 1), i.e. 128
// for 16-bit entries and 2048 for 24-bit ones (table_set.cpp, "reciprocal_limit").
double reciprocal_saturation(int entry_bits);

table_spec spec_of(table_id id, int entry_bits, const phong_params& phong);
std::vector<table_id> all_table_ids();

}  // namespace bumpsim::testing
