// --shard i/N: parsing, and every point in exactly one shard.
#include "sweep_test_files.h"

#include "testbench/sweep/sweep_spec.h"

#include <catch2/catch.hpp>

using namespace bumpsim;
using bumpsim::test::error_of;

TEST_CASE("shard i/N is 0-based with 0 <= i < N") {
    CHECK(parse_shard("0/1").count == 1);
    const shard s = parse_shard("3/4");
    CHECK(s.index == 3);
    CHECK(s.count == 4);
    CHECK(s.text() == "3/4");
    for (const char* bad : {"4/4", "1/0", "a/2", "1", "-1/3", "1/2/3", "/2", "1/", " 1/2"}) {
        INFO(bad);
        CHECK_THAT(error_of([&] { parse_shard(bad); }),
                   Catch::StartsWith(std::string("--shard ") + bad + ": "));
    }
}

TEST_CASE("the shards of N hold every point exactly once") {
    const sweep_spec spec = parse_sweep_spec("[grid]\na = { from = 1, to = 23, step = 1 }\n", "s");
    REQUIRE(spec.points.size() == 23);
    for (std::size_t n = 1; n <= 7; ++n) {
        std::vector<int> holders(spec.points.size(), 0);
        std::vector<std::size_t> per_shard(n, 0);
        for (std::size_t i = 0; i < n; ++i)
            for (const sweep_point& p : spec.points)
                if (parse_shard(std::to_string(i) + "/" + std::to_string(n)).holds(p.index)) {
                    ++holders[p.index];
                    ++per_shard[i];
                }
        INFO("N = " << n);
        CHECK(std::count(holders.begin(), holders.end(), 1) == 23);
        // Balanced: shard sizes differ by at most one.
        const auto [low, high] = std::minmax_element(per_shard.begin(), per_shard.end());
        CHECK(*high - *low <= 1);
    }
}
