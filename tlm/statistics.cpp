#include "tlm/statistics.h"
#include "model/errors.h"

#include <stdexcept>

namespace bumpsim {

const char* unit_text(stat_unit u) {
    switch (u) {
        case stat_unit::cycles: return "cycles";
        case stat_unit::ns: return "ns";
        case stat_unit::seconds: return "s";
        case stat_unit::mhz: return "MHz";
        case stat_unit::pixels: return "pixels";
        case stat_unit::triangles: return "triangles";
        case stat_unit::fragments: return "fragments";
        case stat_unit::fetching_fragments: return "fetching fragments";
        case stat_unit::vectors: return "vectors";
        case stat_unit::samples: return "samples";
        case stat_unit::texels: return "texels";
        case stat_unit::depth_tests: return "depth tests";
        case stat_unit::rotations: return "rotations";
        case stat_unit::operations: return "operations";
        case stat_unit::adds: return "adds";
        case stat_unit::reads: return "reads";
        case stat_unit::lookups: return "lookups";
        case stat_unit::batches: return "batches";
        case stat_unit::transactions: return "transactions";
        case stat_unit::requests: return "requests";
        case stat_unit::syncs: return "syncs";
        case stat_unit::bytes: return "bytes";
        case stat_unit::fraction: return "fraction";
        case stat_unit::fragments_per_cycle: return "fragments/cycle";
        case stat_unit::mfragments_per_second: return "Mfragments/s";
        case stat_unit::fragments_per_second: return "fragments/s";
        case stat_unit::bytes_per_fragment: return "bytes/fragment";
        case stat_unit::bytes_per_cycle: return "bytes/cycle";
        case stat_unit::gbytes_per_second: return "GB/s";
        case stat_unit::threads: return "threads";
        case stat_unit::waits: return "waits";
        case stat_unit::ranges: return "ranges";
        case stat_unit::mul32_areas: return "mul32 areas";
        case stat_unit::mul32_delays: return "mul32 delays";
        case stat_unit::nanojoules: return "nJ";
        case stat_unit::picojoules_per_fragment: return "pJ/fragment";
        case stat_unit::tiles: return "tiles";
        case stat_unit::seed: return "seed";
    }
    throw model_bug("unit_text: unknown unit " + std::to_string(static_cast<int>(u)));
}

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

void stat_group::add_entry(entry e) {
    for (const auto& x : entries_)
        if (x.name == e.name) throw model_bug("statistic '" + e.name + "' registered twice");
    entries_.push_back(std::move(e));
}

const stat_group::entry& stat_group::at(const std::string& path) const {
    const auto dot = path.find('.');
    if (dot == std::string::npos) {
        for (const auto& e : entries_)
            if (e.name == path) return e;
        throw std::out_of_range("no statistic '" + path + "'");
    }
    const stat_group* g = find_group(path.substr(0, dot));
    if (!g) throw std::out_of_range("no statistics group '" + path.substr(0, dot) + "'");
    return g->at(path.substr(dot + 1));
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

void add_busy_stats(stat_group& g, std::function<double()> busy_cycles, std::function<uint64_t()> frame_cycles,
                    const std::string& busy_description, const std::string& utilization_description) {
    g.add("busy_cycles", stat_unit::cycles, busy_description, busy_cycles);
    g.add("utilization", stat_unit::fraction, utilization_description,
          [busy_cycles, frame_cycles] { return ratio(busy_cycles(), static_cast<double>(frame_cycles())); });
}

void add_histogram(stat_group& g, stat_unit unit, const uint64_t* buckets, size_t count,
                   const std::function<std::string(const std::string& name)>& description) {
    for (size_t k = 0; k < count; ++k) {
        const std::string name = k + 1 == count ? std::to_string(k) + "_or_more" : std::to_string(k);
        g.add(name, unit, description(name), &buckets[k]);
    }
}

}  // namespace bumpsim
