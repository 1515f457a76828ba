#include "tlm/statistics.h"
#include "model/errors.h"

#include <stdexcept>

namespace bumpsim {

stat_group& stat_group::group(const std::string& name) {
    for (auto& c : children_)
        if (c->name_ == name) return *c;
    children_.push_back(std::make_unique<stat_group>(name));
    return *children_.back();
}

const stat_group* stat_group::find_group(const std::string& name) const {
    for (const auto& c : children_)
        if (c->name_ == name) return c.get();
    return nullptr;
}

void stat_group::add(const std::string& name, const std::string& unit,
                     const std::string& description, std::function<stat_value()> value) {
    for (auto& e : entries_)
        if (e.name == name) throw model_bug("statistic '" + name + "' registered twice");
    entries_.push_back({name, unit, description, std::move(value)});
}

void stat_group::add_counter(const std::string& name, const uint64_t* counter,
                             const std::string& unit, const std::string& description) {
    add(name, unit, description, [counter] { return stat_value::of(*counter); });
}

void stat_group::add_real(const std::string& name, std::function<double()> value,
                          const std::string& unit, const std::string& description) {
    add(name, unit, description, [value = std::move(value)] { return stat_value::of_real(value()); });
}

stat_value stat_group::value(const std::string& path) const {
    const auto dot = path.find('.');
    if (dot == std::string::npos) {
        for (const auto& e : entries_)
            if (e.name == path) return e.value();
        throw std::out_of_range("no statistic '" + path + "'");
    }
    const stat_group* g = find_group(path.substr(0, dot));
    if (!g) throw std::out_of_range("no statistics group '" + path.substr(0, dot) + "'");
    return g->value(path.substr(dot + 1));
}

void stat_group::replace(const std::string& path, std::function<stat_value()> value) {
    const auto dot = path.find('.');
    if (dot == std::string::npos) {
        for (auto& e : entries_)
            if (e.name == path) {
                e.value = std::move(value);
                return;
            }
        throw std::out_of_range("no statistic '" + path + "'");
    }
    for (auto& c : children_)
        if (c->name_ == path.substr(0, dot)) return c->replace(path.substr(dot + 1), std::move(value));
    throw std::out_of_range("no statistics group '" + path.substr(0, dot) + "'");
}

void stat_group::walk(const std::function<void(const std::string&, const entry&)>& f,
                      const std::string& prefix) const {
    for (const auto& e : entries_) f(prefix + e.name, e);
    for (const auto& c : children_) c->walk(f, prefix + c->name_ + ".");
}

}  // namespace bumpsim
