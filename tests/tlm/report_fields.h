// A report.json field by its dotted path ("memory.bvf.bytes_read"), REQUIREd to be there.
// Include it after <systemc> and <catch2/catch.hpp> (SystemC's CHECK macro must be gone first).
#pragma once

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

namespace bumpsim::test {

inline const nlohmann::json& report_field(const nlohmann::json& report, const std::string& dotted) {
    const nlohmann::json* node = &report;
    std::stringstream s(dotted);
    std::string part;
    while (std::getline(s, part, '.')) {
        INFO(dotted);
        REQUIRE(node->contains(part));
        node = &(*node)[part];
    }
    return *node;
}

}  // namespace bumpsim::test
