// A pipeline's integral statistic by its path (report.json's names), required to be integral.
// Include it first: it brings SystemC and Catch2 in the order they need (SystemC defines CHECK).
#pragma once

#include "tlm/pipeline.h"

#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

namespace bumpsim::test {

inline uint64_t stat(const pipeline& p, const std::string& path) {
    const stat_value v = p.stats().value(path);
    REQUIRE(v.integral);
    return v.count;
}

}  // namespace bumpsim::test
