// The hardware cost model: area and critical-path delay of a unit from what it instantiates
// (multipliers, adders, dividers, square roots, ROMs, pipeline registers), and the energy of a
// frame from what it does (operations, table reads, memory bytes). Plain C++, no SystemC.
//
// Units (docs/cost_model.md): area in areas of a 32 x 32-bit multiplier ("mul32 areas") and delay
// in delays of one, because the paper's only hardware figure is a ratio to that multiplier (an
// 8-10-bit-input ROM of 16-bit entries is about 1/4 its area and 1/2 its delay, its ref. [23]);
// energy in picojoules at 45 nm, 0.9 V (Horowitz, ISSCC 2014).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bumpsim {

// The cost of each kind of unit: parameters `cost.*` (testbench/cost_parameters.cpp holds their
// names, units, descriptions and ranges; the defaults and their sources are here).
struct unit_costs {
    // Area, in mul32 areas, of the 32-bit (multiplier: 32 x 32) part; adders and registers scale
    // linearly with width, multipliers, dividers and square roots quadratically, ROMs with bits.
    double multiplier_area = 1.0;         // the reference
    double adder_area = 1.0 / 32.0;       // w full adders against the array multiplier's w^2
    double divider_area = 1.0;            // array divider: w^2 cells, as the multiplier
    double square_root_area = 0.5;        // array square root: about w^2 / 2 cells
    double rom_area = 0.25;               // a 2^10 x 16-bit ROM (the paper's ref. [23])
    double register_bit_area = 0.7 / 1024.0;  // a flip-flop ~ 0.7 full adder; 1024 in a multiplier
    // Delay, in mul32 delays, independent of width.
    double multiplier_delay = 1.0;
    double adder_delay = 0.25;            // carry-lookahead: ~log2 w levels against the multiplier's tree + final adder
    double divider_delay = 4.0;           // iterative: several carry-save steps per bit pair
    double square_root_delay = 4.0;
    double rom_delay = 0.5;               // the paper's ref. [23]
    // Energy, picojoules (Horowitz, ISSCC 2014, 45 nm): per 32-bit operation, scaled like the area.
    double add_energy_pj = 0.1;
    double multiply_energy_pj = 3.1;
    double divide_energy_pj = 3.1;        // no published figure: the multiplier's, as its cells
    double square_root_energy_pj = 1.55;  // half the divider's
    double sram_read_energy_pj = 10.0;    // one 64-bit read of an 8 KB SRAM; scales with sqrt(size) and width
    double dram_energy_pj_per_byte = 1950.0 / 8.0;  // 1.3-2.6 nJ per 64-bit DRAM access: the middle
};

// A ROM (or a map) the design instantiates: `functions` tables sharing one address (the paper's
// "sin & cos table" delivers two words per address), each entry `entry_bits` wide per function.
struct rom_instance {
    std::string name;      // "sin & cos", "atan", "diffuse", ...
    int address_bits = 10;
    int entry_bits = 16;   // per function
    int functions = 1;
    uint32_t count = 1;    // identical instances
    bool map = false;      // a vector-indexed map (IMEM) rather than a scalar-indexed table

    double bits() const;   // count x 2^address_bits x entry_bits x functions
};

// The operations on the longest input-to-output path of a unit (STYLE: counted by hand from the
// algorithm's text, written next to it in model/cost/design_inventory.cpp).
struct path_ops {
    uint32_t multiplies = 0, adds = 0, divides = 0, square_roots = 0, rom_reads = 0;
};

// What one unit instantiates.
struct unit_inventory {
    std::string name;                      // "vru", "iu"
    std::string algorithm;
    int datapath_bits = 32;                // adders, multipliers, dividers, square roots
    uint32_t multipliers = 0, adders = 0, dividers = 0, square_roots = 0;
    std::vector<rom_instance> roms;
    uint32_t pipeline_stages = 0;          // register ranks (the unit's latency in cycles)
    uint32_t register_words = 0;           // datapath words held per rank
    std::vector<path_ops> paths;           // candidate critical paths; the delay is their maximum

    uint32_t rom_count() const;  // ROM instances, maps included (a shared-address ROM is one)
    uint32_t map_count() const;
};

struct unit_area {
    double multipliers = 0, adders = 0, dividers = 0, square_roots = 0, roms = 0, registers = 0;
    double total() const { return multipliers + adders + dividers + square_roots + roms + registers; }
};

unit_area area_of(const unit_inventory& u, const unit_costs& c);
double rom_area(const rom_instance& r, const unit_costs& c);  // all `count` instances
// The longest of the unit's paths, in mul32 delays (0 for a unit with no paths).
double critical_path_delay(const unit_inventory& u, const unit_costs& c);

// What a frame (or one fragment) does.
struct table_reads_of {
    std::string table;
    uint64_t reads = 0;
    int address_bits = 10, entry_bits = 16;
};
struct frame_activity {
    int datapath_bits = 32;
    uint64_t multiplies = 0, adds = 0, divides = 0, square_roots = 0;
    std::vector<table_reads_of> tables;
    uint64_t memory_bytes = 0;  // read and written, every memory
};

struct frame_energy {
    double arithmetic_pj = 0, tables_pj = 0, memory_pj = 0;
    double total_pj() const { return arithmetic_pj + tables_pj + memory_pj; }
};

// Energy of one read of a 2^address_bits x entry_bits table.
double table_read_energy_pj(int address_bits, int entry_bits, const unit_costs& c);
frame_energy energy_of(const frame_activity& a, const unit_costs& c);

}  // namespace bumpsim
