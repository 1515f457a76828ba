// Statistics as a tree with units (STYLE.md 10): each module registers its figures in a group,
// every one with the same signature (name, unit, description, value); a report walks the tree.
// Values are read when the report is made, so derived figures (utilization, rates) are
// registered as functions.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace bumpsim {

// The unit of a statistic; unit_text() is what report.json's legend shows.
enum class stat_unit : uint8_t {
    cycles, ns, seconds, mhz,
    pixels, triangles, fragments, fetching_fragments, vectors, samples, texels, depth_tests,
    rotations, operations, adds, reads, lookups, batches, transactions, requests, syncs, bytes,
    fraction, fragments_per_cycle, mfragments_per_second, fragments_per_second, bytes_per_fragment,
    bytes_per_cycle, gbytes_per_second, threads, waits, ranges,
    mul32_areas, mul32_delays, nanojoules, picojoules_per_fragment,  // the cost section (docs/cost_model.md)
    tiles, seed,  // the sample section of a sampled frame (tlm/frame_sampler.h)
};
const char* unit_text(stat_unit u);

struct stat_value {
    bool integral = true;
    uint64_t count = 0;
    double real = 0.0;

    static stat_value of(uint64_t v) { return {true, v, 0.0}; }
    static stat_value of_real(double v) { return {false, 0, v}; }
    double as_double() const { return integral ? static_cast<double>(count) : real; }
};

// num / den, 0 when den is 0 (a rate of an empty frame).
inline double ratio(double num, double den) { return den != 0 ? num / den : 0.0; }

class stat_group {
public:
    struct entry {
        std::string name;
        stat_unit unit;
        std::string description;
        std::function<stat_value()> value;
    };

    explicit stat_group(std::string name = {}) : name_(std::move(name)) {}

    // The child group `name`, created on first use (keeps registration order).
    stat_group& group(const std::string& name);
    const stat_group* find_group(const std::string& name) const;

    // Register a statistic. `value`: a counter (const uint64_t*, read when reported) or a
    // function returning an integer (reported exactly) or a floating-point number.
    template <class Value>
    void add(const std::string& name, stat_unit unit, const std::string& description, Value value) {
        add_entry({name, unit, description, reader(std::move(value))});
    }

    const std::string& name() const { return name_; }
    const std::vector<entry>& entries() const { return entries_; }
    const std::vector<std::unique_ptr<stat_group>>& children() const { return children_; }

    // Give the entry at a dotted path a new value function (its unit and description stay);
    // throws std::out_of_range when absent.
    void replace(const std::string& path, std::function<stat_value()> value);

    // The entry at a dotted path, e.g. "frame.cycles"; throws std::out_of_range when absent.
    // The reference stays valid while no entry is added to its group or replaced.
    const entry& at(const std::string& path) const;
    // Value of a dotted path (at(path).value()).
    stat_value value(const std::string& path) const { return at(path).value(); }

    // Visit every entry with its dotted path, depth-first in registration order.
    void walk(const std::function<void(const std::string& path, const entry&)>& f,
              const std::string& prefix = {}) const;

private:
    static std::function<stat_value()> reader(const uint64_t* counter) {
        return [counter] { return stat_value::of(*counter); };
    }
    template <class F>
    static std::function<stat_value()> reader(F f) {
        using result = decltype(f());
        static_assert(std::is_arithmetic_v<result> && !std::is_same_v<result, bool>,
                      "a statistic is a counter or a function returning a number");
        if constexpr (std::is_floating_point_v<result>)
            return [f = std::move(f)] { return stat_value::of_real(f()); };
        else
            return [f = std::move(f)] { return stat_value::of(static_cast<uint64_t>(f())); };
    }
    void add_entry(entry e);

    std::string name_;
    std::vector<entry> entries_;
    std::vector<std::unique_ptr<stat_group>> children_;
};

// busy_cycles and utilization (busy_cycles / frame.cycles): the two figures every unit and
// memory registers, with its own descriptions of them.
void add_busy_stats(stat_group& g, std::function<double()> busy_cycles, std::function<uint64_t()> frame_cycles,
                    const std::string& busy_description, const std::string& utilization_description);

// One counter per bucket of a histogram, named "0", "1", ... and "<last>_or_more";
// `description` says what bucket `name` counts.
void add_histogram(stat_group& g, stat_unit unit, const uint64_t* buckets, size_t count,
                   const std::function<std::string(const std::string& name)>& description);

}  // namespace bumpsim
