// `bumpsim cost`: the hardware cost of a configuration (the VRU and IU it instantiates: area by
// kind, critical path, energy per fragment) and, with --table1, the paper's Table 1 from the
// model (docs/cost_model.md).
#include "model/cost/table1.h"
#include "testbench/commands.h"
#include "testbench/config/presets.h"
#include "testbench/cost_stats.h"
#include "testbench/pipeline_parameters.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace bumpsim {

namespace {

struct cost_options {
    std::string preset;
    config_cli config;
    bool json = false;
    bool table1 = false;
};

nlohmann::ordered_json area_json(const unit_area& a) {
    return {{"multipliers", a.multipliers}, {"adders", a.adders},   {"dividers", a.dividers},
            {"square_roots", a.square_roots}, {"roms", a.roms},     {"registers", a.registers},
            {"total", a.total()}};
}

nlohmann::ordered_json counts_json(const step_counts& s) {
    return {{"multipliers", s.multipliers}, {"dividers", s.dividers}, {"square_roots", s.square_roots},
            {"adders", s.adders},           {"luts", s.luts},         {"maps", s.maps}};
}

double rom_kbits(const unit_inventory& u) {
    double bits = 0;
    for (const rom_instance& r : u.roms) bits += r.bits();
    return bits / 1024.0;
}

// One fragment (one light, specular on): each rotation lane once per vector, the IU once.
frame_energy fragment_energy(const design_inventory& per_fragment, const unit_costs& c) {
    frame_energy e = energy_of(activity_of(per_fragment.vru), c);
    const frame_energy i = energy_of(activity_of(per_fragment.iu), c);
    e.arithmetic_pj += i.arithmetic_pj;
    e.tables_pj += i.tables_pj;
    return e;
}

int print_units(const cost_options& o) {
    const parameters p = effective_parameters(o.config, o.preset);
    const pipeline_config config = pipeline_config_from(p);
    const unit_costs costs = unit_costs_from(p);
    const design_choice choice = design_choice_from(config);
    const design_inventory inv = inventory_of(choice);
    design_choice one_fragment = choice;
    one_fragment.vru_lanes = 2;  // L and H
    one_fragment.iu_lanes = 1;
    const frame_energy e = fragment_energy(inventory_of(one_fragment), costs);

    nlohmann::ordered_json j;
    j["rotation"] = choice.rotation;
    j["illumination"] = choice.illumination;
    j["numeric"] = choice.numeric.describe();
    double total = 0;
    for (const unit_inventory* u : {&inv.vru, &inv.iu}) {
        const unit_area a = area_of(*u, costs);
        total += a.total();
        nlohmann::ordered_json roms = nlohmann::ordered_json::array();
        for (const rom_instance& r : u->roms)
            roms.push_back({{"name", r.name}, {"count", r.count}, {"address_bits", r.address_bits},
                            {"entry_bits", r.entry_bits}, {"functions", r.functions}});
        j["units"].push_back({{"unit", u->name}, {"algorithm", u->algorithm}, {"datapath_bits", u->datapath_bits},
                              {"multipliers", u->multipliers}, {"adders", u->adders}, {"dividers", u->dividers},
                              {"square_roots", u->square_roots}, {"roms", roms},
                              {"pipeline_stages", u->pipeline_stages},
                              {"register_bits", u->pipeline_stages * u->register_words * u->datapath_bits},
                              {"area", area_json(a)}, {"critical_path", critical_path_delay(*u, costs)}});
    }
    j["area"] = total;
    j["energy_per_fragment"] = {{"arithmetic", e.arithmetic_pj}, {"tables", e.tables_pj}, {"total", e.total_pj()}};
    j["units_of"] = {{"area", "mul32 areas"}, {"critical_path", "mul32 delays"}, {"energy_per_fragment", "pJ"}};
    if (o.json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::cout << "bumpsim cost: VRU " << choice.rotation << " (" << choice.vru_lanes << " lanes), IU "
              << choice.illumination << " (" << choice.iu_lanes << " lane" << (choice.iu_lanes == 1 ? "" : "s")
              << "); " << choice.numeric.describe() << "\n"
              << "area in mul32 areas (a 32 x 32-bit multiplier = 1), delay in mul32 delays (docs/cost_model.md)\n\n";
    std::printf("  %-4s %-14s %4s %4s %4s %4s %5s %9s %8s %8s %10s\n", "unit", "algorithm", "mul", "add", "div",
                "sqrt", "ROMs", "ROM kbit", "reg bit", "area", "crit. path");
    for (const unit_inventory* u : {&inv.vru, &inv.iu})
        std::printf("  %-4s %-14s %4u %4u %4u %4u %5u %9.1f %8u %8.3f %10.2f\n", u->name.c_str(),
                    u->algorithm.c_str(), u->multipliers, u->adders, u->dividers, u->square_roots, u->rom_count(),
                    rom_kbits(*u), u->pipeline_stages * u->register_words * u->datapath_bits,
                    area_of(*u, costs).total(), critical_path_delay(*u, costs));
    std::cout << "\n  area by kind:\n";
    for (const unit_inventory* u : {&inv.vru, &inv.iu}) {
        const unit_area a = area_of(*u, costs);
        std::printf("    %-4s multipliers %.3f, adders %.3f, dividers %.3f, square roots %.3f, ROMs %.3f, "
                    "registers %.3f\n",
                    u->name.c_str(), a.multipliers, a.adders, a.dividers, a.square_roots, a.roms, a.registers);
    }
    for (const unit_inventory* u : {&inv.vru, &inv.iu})
        if (u->algorithm == "reference")
            std::cout << "  (" << u->name << ": the double-precision reference is not hardware: it instantiates nothing)\n";
    std::printf("\n  total area %.3f mul32 areas\n", total);
    std::printf("  energy per fragment (one light, L and H rotated, specular on): %.2f pJ arithmetic + %.2f pJ "
                "table reads = %.2f pJ\n  (memory bytes are a frame's: `bumpsim run` reports them in cost.energy)\n",
                e.arithmetic_pj, e.tables_pj, e.total_pj());
    return 0;
}

std::string counts_text(const step_counts& s) {
    char line[80];
    std::snprintf(line, sizeof line, "%4u %4u %4u %4u %4u %4u", s.multipliers, s.dividers, s.square_roots, s.adders,
                  s.luts, s.maps);
    return line;
}

int print_table1(const cost_options& o) {
    const parameters p = effective_parameters(o.config, o.preset);
    const unit_costs costs = unit_costs_from(p);
    const pipeline_config config = pipeline_config_from(p);
    const std::vector<table1_row> rows = table1_rows(config.frame.shading.numeric);

    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const table1_row& r : rows) {
        const double area = area_of(r.setup, costs).total() + area_of(r.illumination, costs).total();
        const double energy = energy_of(activity_of(r.setup), costs).total_pj() +
                              energy_of(activity_of(r.illumination), costs).total_pj();
        nlohmann::ordered_json row{{"design", r.design}, {"cited", r.cited}, {"coordinates", r.coordinates},
                                   {"source", r.source}};
        row["model"] = {{"setup", counts_json(counts_of(r.setup))},
                        {"illumination", counts_json(counts_of(r.illumination))}};
        nlohmann::ordered_json printed_illumination;  // null: the row is not in Table 1
        if (r.printed_illumination) printed_illumination = counts_json(*r.printed_illumination);
        else if (r.printed_illumination_na) printed_illumination = "not available";
        row["paper"] = {{"setup", r.printed_setup ? counts_json(*r.printed_setup) : nlohmann::ordered_json()},
                        {"illumination", printed_illumination}};
        row["area"] = area;
        row["energy_per_fragment"] = energy;
        row["notes"] = r.notes;
        j.push_back(row);
    }
    if (o.json) {
        std::cout << nlohmann::ordered_json{{"table1", j},
                                            {"units_of", {{"area", "mul32 areas"}, {"energy_per_fragment", "pJ"}}}}
                         .dump(2)
                  << "\n";
        return 0;
    }
    std::cout << "Table 1 from the model: environment setup (L and H into reference space) and illumination,\n"
                 "the model's instantiation beside the paper's printed numbers (docs/cost_model.md);\n"
                 "area (arithmetic and ROMs, no pipeline registers) in mul32 areas, energy per fragment (one light)\n"
                 "in pJ at 45 nm\n\n";
    std::printf("  %-17s %-12s  %-29s  %-29s %8s %8s\n", "design", "step", " model: mul  div sqrt  add  LUT  map",
                " paper: mul  div sqrt  add  LUT  map", "area", "pJ/frag");
    for (const table1_row& r : rows) {
        const std::string name = r.design + (r.cited.empty() ? "" : " " + r.cited);
        const double area = area_of(r.setup, costs).total() + area_of(r.illumination, costs).total();
        const double energy = energy_of(activity_of(r.setup), costs).total_pj() +
                              energy_of(activity_of(r.illumination), costs).total_pj();
        const std::string none = "                      -";
        std::printf("  %-17s %-12s        %s         %-29s %8.2f %8.1f\n", name.c_str(), "setup",
                    counts_text(counts_of(r.setup)).c_str(),
                    r.printed_setup ? counts_text(*r.printed_setup).c_str() : none.c_str(), area, energy);
        std::printf("  %-17s %-12s        %s         %-29s\n", "", "illumination",
                    counts_text(counts_of(r.illumination)).c_str(),
                    r.printed_illumination ? counts_text(*r.printed_illumination).c_str()
                    : r.printed_illumination_na ? "        not available" : none.c_str());
    }
    std::cout << "\nwhere the counts come from, and every difference:\n";
    for (const table1_row& r : rows) {
        std::cout << "  " << r.design << " (" << r.source << ")\n";
        for (const std::string& n : r.notes) std::cout << "    - " << n << "\n";
    }
    return 0;
}

}  // namespace

void add_cost_command(CLI::App& app, command_runner& run) {
    auto o = std::make_shared<cost_options>();
    CLI::App* cmd = app.add_subcommand(
        "cost", "Hardware cost of a configuration: the VRU and IU it instantiates, area, critical path and "
                "energy per fragment; --table1: the paper's Table 1 from the model (docs/cost_model.md).");
    cmd->add_option("--preset", o->preset, "start from a named configuration (bumpsim compare --list-presets), "
                                           "then --config and --set");
    add_config_options(*cmd, o->config);
    cmd->add_flag("--json", o->json, "print JSON instead of the table");
    cmd->add_flag("--table1", o->table1, "Table 1: every design's counts, the model's beside the paper's");
    cmd->callback([&run, o] { run = [o] { return o->table1 ? print_table1(*o) : print_units(*o); }; });
}

}  // namespace bumpsim
