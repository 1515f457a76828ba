#include "model/cost/design_inventory.h"
#include "model/errors.h"

#include "model/illumination.h"
#include "model/rotation.h"

#include <optional>
#include <stdexcept>
#include <utility>

namespace bumpsim {

namespace {

// Two functions read at one address: one ROM with both words per entry.
struct shared_rom {
    table_id first, second;
    uint32_t count;  // per call
    const char* name;
};

// The hardware facts of an algorithm that its operation table does not hold (each checked
// against the algorithm's text in model/rotation*.cpp and model/illumination.cpp).
struct algorithm_facts {
    std::vector<shared_rom> shared;
    uint32_t register_words;        // words a pipeline rank of one lane holds
    std::vector<path_ops> paths;    // its input-to-output paths, one per output
    // Tables read as vector-indexed maps (IMEM's, Visa+'s light maps), with their address bits.
    std::vector<std::pair<table_id, int>> maps = {};
    // sin and cos ROMs holding a quarter turn (angular-xyz): 2 address bits fewer than the
    // full-turn tables the model reads, the same words.
    bool quarter_wave = false;
};

std::optional<algorithm_facts> rotation_facts(const std::string& name) {
    if (name == "paper")  // sin & cos at X and at Y, 1/sin & 1/cos at Z (section 5.1)
        return algorithm_facts{{{table_id::sin, table_id::cos, 2, "sin & cos"}, {table_id::rsin, table_id::rcos, 1, "1/sin & 1/cos"}},
                4,
                {{2, 5, 0, 0, 4},    // theta': dphi, X, sin, sum, asin, Z, 1/cos, y_k, T_prop, lift, theta'
                 {1, 4, 0, 0, 4}}};  // phi': dphi, X, sin, sum, asin, Z, 1/sin, tan, atan
    if (name == "exact-angular")  // sin & cos at X, Y, thN + thA and thN - thA
        return algorithm_facts{{{table_id::sin, table_id::cos, 4, "sin & cos"}},
                4,
                {{4, 7, 0, 0, 6},    // theta': ..., x', comparator, recip, ratio, atan, sec, rho, comparator, recip, ratio, atan, complement
                 {2, 6, 0, 0, 3}}};  // phi': dphi, X, sin, sum, product, x', comparator, recip, ratio, atan, complement
    if (name == "angular-xyz")  // exact-angular's sin & cos reads, quarter-wave; its x' path, no atan2
        return algorithm_facts{{{table_id::sin, table_id::cos, 4, "sin & cos"}},
                4,
                {{1, 4, 0, 0, 1}},  // x': dphi, X, sin, sum, product, x'
                {},
                true};
    if (name == "cartesian")  // three matrix rows and A; transform, squares, sqrt, divide
        return algorithm_facts{{}, 12, {{2, 4, 1, 1, 0}}};
    if (name == "blinn")  // frame rows and A; product, two sums
        return algorithm_facts{{}, 12, {{1, 2, 0, 0, 0}}};
    if (name == "texram")  // |N|, its divide, |e1|, its divide, e2, the last dot product
        return algorithm_facts{{}, 12, {{4, 6, 2, 2, 0}}};
    if (name == "reference") return algorithm_facts{{}, 0, {}};
    return std::nullopt;
}

std::optional<algorithm_facts> illumination_facts(const std::string& name) {
    if (name == "paper")  // a + b, cos, bracket, product, sum, light table, D + S
        return algorithm_facts{{}, 6, {{1, 4, 0, 0, 2}}};
    if (name == "kim")
        return algorithm_facts{{}, 6,
                {{2, 2, 0, 0, 2},    // sin thA, sin sin, times cos dphi, sum, light table, D + S
                 {1, 3, 0, 0, 2}}};  // dphi, cos dphi, product, sum, light table, D + S
    if (name == "cartesian" || name == "cartesian-positive")  // product, two sums, light table, D + S
        return algorithm_facts{{}, 9, {{1, 3, 0, 0, 1}}};
    if (name == "ernst")
        return algorithm_facts{{}, 9,
                {{2, 4, 0, 0, 0},    // product, two sums, times Ii kd, plus Ia ka, D + S
                 {1, 3, 0, 0, 1}}};  // product, two sums, power table, D + S
    if (name == "truga001")
        return algorithm_facts{{}, 6,
                {{3, 5, 0, 0, 2},    // cos phi, theta cos phi, dx, dx^2, sum, times pi^2/2, limit, 1 - it, table, D + S
                 {2, 3, 0, 0, 2}}};  // sin thA, sin sin, times (1 - cos dphi), difference, table, D + S
    if (name == "imem")  // two exact angular rotations (address generation), two maps
        return algorithm_facts{{{table_id::sin, table_id::cos, 8, "sin & cos"}}, 6,
                {{4, 8, 0, 0, 7}},  // exact-angular's theta' path, the map, D + S
                {{table_id::diffuse, 2 * light_map_address_bits}, {table_id::specular, 2 * light_map_address_bits}}};
    if (name == "visa")
        return algorithm_facts{{}, 9,
                {{1, 3, 1, 0, 2}},  // product, two sums, y / x, atan, the map, D + S
                {{table_id::diffuse, 2 * light_map_address_bits}, {table_id::specular, 2 * light_map_address_bits}}};
    if (name == "reference") return algorithm_facts{{}, 0, {}};
    return std::nullopt;
}

std::optional<algorithm_facts> known_facts(const std::string& unit, const std::string& algorithm) {
    return unit == "vru" ? rotation_facts(algorithm) : illumination_facts(algorithm);
}

// An algorithm without stated facts (one added later) still gets a cost: one ROM per read, the
// polar words per rank, no path (critical path 0). tests/cost/test_cost.cpp fails until its
// facts are written here.
algorithm_facts facts_of(const std::string& unit, const std::string& algorithm) {
    const std::optional<algorithm_facts> f = known_facts(unit, algorithm);
    return f ? *f : algorithm_facts{{}, unit == "vru" ? 4u : 6u, {}};
}

rom_instance rom_of(const lookup_table& t, const std::string& name, int functions, uint32_t count, bool map = false) {
    rom_instance r;
    r.name = name;
    r.address_bits = t.index().bits;
    r.entry_bits = t.entry_format().bits;
    r.functions = functions;
    r.count = count;
    r.map = map;
    return r;
}

unit_inventory unit_of(const std::string& unit, const std::string& algorithm, const op_counts& per_call,
                       const table_set& tables, uint32_t lanes, uint32_t stages) {
    const algorithm_facts facts = facts_of(unit, algorithm);
    unit_inventory u;
    u.name = unit;
    u.algorithm = algorithm;
    u.datapath_bits = tables.config().datapath_bits;
    u.multipliers = static_cast<uint32_t>(per_call.multiplies) * lanes;
    u.adders = static_cast<uint32_t>(per_call.adds) * lanes;
    u.dividers = static_cast<uint32_t>(per_call.divides) * lanes;
    u.square_roots = static_cast<uint32_t>(per_call.square_roots) * lanes;
    u.roms = roms_of(unit, algorithm, per_call, tables);
    for (rom_instance& r : u.roms) r.count *= lanes;
    const bool hardware = per_call.multiplies + per_call.adds + per_call.table_accesses() > 0;
    u.pipeline_stages = hardware ? stages : 0;
    u.register_words = facts.register_words * lanes;
    u.paths = facts.paths;
    return u;
}

}  // namespace

bool has_hardware_facts(const std::string& unit, const std::string& algorithm) {
    return known_facts(unit, algorithm).has_value();
}

std::vector<rom_instance> roms_of(const std::string& unit, const std::string& algorithm, const op_counts& reads,
                                  const table_set& tables) {
    op_counts left = reads;
    std::vector<rom_instance> roms;
    const algorithm_facts facts = facts_of(unit, algorithm);
    for (const shared_rom& s : facts.shared) {
        uint64_t& a = left.table_reads[static_cast<int>(s.first)];
        uint64_t& b = left.table_reads[static_cast<int>(s.second)];
        if (a < s.count || b < s.count)
            throw model_bug(std::string("shared ROM ") + s.name + " of '" + algorithm +
                                   "' has more reads than the algorithm performs");
        a -= s.count;
        b -= s.count;
        roms.push_back(rom_of(tables[s.first], s.name, 2, s.count));
    }
    for (const auto& [id, address_bits] : facts.maps) {
        uint64_t& reads_of_map = left.table_reads[static_cast<int>(id)];
        if (reads_of_map == 0) continue;
        rom_instance m = rom_of(tables[id], std::string(table_name(id)) + " map", 1,
                                static_cast<uint32_t>(reads_of_map), true);
        m.address_bits = address_bits;
        roms.push_back(m);
        reads_of_map = 0;
    }
    for (int t = 0; t < table_count; ++t)
        if (left.table_reads[t] > 0) {
            const table_id id = static_cast<table_id>(t);
            roms.push_back(rom_of(tables[id], table_name(id), 1, static_cast<uint32_t>(left.table_reads[t])));
        }
    if (facts.quarter_wave)
        for (rom_instance& r : roms)
            if (r.name == "sin & cos" || r.name == table_name(table_id::sin) || r.name == table_name(table_id::cos))
                r.address_bits -= 2;
    return roms;
}

design_inventory inventory_of(const design_choice& d) {
    const auto rotation = make_rotation(d.rotation, d.numeric);
    const auto illumination = make_illumination(d.illumination, d.numeric, phong_params{});
    design_inventory inv;
    inv.vru = unit_of("vru", d.rotation, rotation->path_counts(), rotation->tables(), d.vru_lanes, d.vru_stages);
    inv.iu = unit_of("iu", d.illumination, illumination->shade_path_counts(true), illumination->tables(), d.iu_lanes,
                     d.iu_stages);
    return inv;
}

frame_activity activity_of(const op_counts& ops, const table_set& tables, uint64_t memory_bytes,
                           const std::string& illumination) {
    const algorithm_facts facts = facts_of("iu", illumination);
    frame_activity a;
    a.datapath_bits = tables.config().datapath_bits;
    a.multiplies = ops.multiplies;
    a.adds = ops.adds;
    a.divides = ops.divides;
    a.square_roots = ops.square_roots;
    for (int t = 0; t < table_count; ++t) {
        if (ops.table_reads[t] == 0) continue;
        const lookup_table& table = tables[static_cast<table_id>(t)];
        int address_bits = table.index().bits;
        for (const auto& [id, map_address_bits] : facts.maps)
            if (static_cast<int>(id) == t) address_bits = map_address_bits;
        a.tables.push_back({table.name(), ops.table_reads[t], address_bits, table.entry_format().bits});
    }
    a.memory_bytes = memory_bytes;
    return a;
}

}  // namespace bumpsim
