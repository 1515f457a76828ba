// Statistics as a tree with units (STYLE.md 10): each module registers its counters (name,
// unit, description) in a group; a report walks the tree. Values are read when the report is
// made, so derived figures (utilization, rates) are registered as functions.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bumpsim {

struct stat_value {
    bool integral = true;
    uint64_t count = 0;
    double real = 0.0;

    static stat_value of(uint64_t v) { return {true, v, 0.0}; }
    static stat_value of_real(double v) { return {false, 0, v}; }
    double as_double() const { return integral ? static_cast<double>(count) : real; }
};

class stat_group {
public:
    struct entry {
        std::string name, unit, description;
        std::function<stat_value()> value;
    };

    explicit stat_group(std::string name = {}) : name_(std::move(name)) {}

    // The child group `name`, created on first use (keeps registration order).
    stat_group& group(const std::string& name);
    const stat_group* find_group(const std::string& name) const;

    void add(const std::string& name, const std::string& unit, const std::string& description,
             std::function<stat_value()> value);
    void add_counter(const std::string& name, const uint64_t* counter, const std::string& unit,
                     const std::string& description);
    void add_real(const std::string& name, std::function<double()> value, const std::string& unit,
                  const std::string& description);

    const std::string& name() const { return name_; }
    const std::vector<entry>& entries() const { return entries_; }
    const std::vector<std::unique_ptr<stat_group>>& children() const { return children_; }

    // Give the entry at a dotted path a new value function (its unit and description stay);
    // throws std::out_of_range when absent.
    void replace(const std::string& path, std::function<stat_value()> value);

    // Value of a dotted path, e.g. "frame.cycles"; throws std::out_of_range when absent.
    stat_value value(const std::string& path) const;

    // Visit every entry with its dotted path, depth-first in registration order.
    void walk(const std::function<void(const std::string& path, const entry&)>& f,
              const std::string& prefix = {}) const;

private:
    std::string name_;
    std::vector<entry> entries_;
    std::vector<std::unique_ptr<stat_group>> children_;
};

}  // namespace bumpsim
