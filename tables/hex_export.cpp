#include "tables/hex_export.h"
#include "model/errors.h"

#include <cinttypes>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#ifndef BUMPSIM_VERSION
#error "BUMPSIM_VERSION must be defined by the build"
#endif

namespace bumpsim {

namespace {

std::string g17(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

}  // namespace

std::string table_generator_version() { return std::string("bumpsim ") + BUMPSIM_VERSION; }


std::string describe_entry_format(const fixed_format& f) {
    std::ostringstream s;
    s << f.describe() << ": " << (f.is_signed ? "signed two's complement" : "unsigned") << ", "
      << f.bits << " bits, " << f.frac << " fraction bits; 1 LSB = 2^" << -f.frac << " = "
      << g17(f.lsb()) << "; value = code * 2^" << -f.frac;
    return s.str();
}

std::vector<std::string> readmemh_header(const lookup_table& table) {
    const fixed_format& f = table.entry_format();
    const index_map& idx = table.index();
    const int digits = (f.bits + 3) / 4;
    return {
        "// table:     " + table.name(),
        "// function:  " + table.function(),
        "// domain:    " + table.domain(),
        "// index:     " + idx.describe(),
        "// entry:     " + describe_entry_format(f),
        "// entries:   " + std::to_string(idx.size()) + " (addresses 0.." +
            std::to_string(idx.size() - 1) + "), one " + std::to_string(digits) +
            "-digit hex word per line, address 0 first",
        "// generator: " + table_generator_version(),
        "// the word at address a is the entry format's code of function(x_a), x_a the index "
        "grid point of a, rounded to nearest and saturated",
    };
}

void write_readmemh(std::ostream& out, const lookup_table& table) {
    const fixed_format& f = table.entry_format();
    const index_map& idx = table.index();
    const int digits = (f.bits + 3) / 4;
    for (const auto& line : readmemh_header(table)) out << line << "\n";
    const auto& codes = table.codes();  // the ROM words as stored
    if (codes.size() != idx.size())
        throw model_bug("write_readmemh: " + table.name() + " has a wrong entry count");
    char buf[24];
    for (int64_t raw : codes) {
        if (raw < f.min_raw() || raw > f.max_raw())
            throw model_bug("write_readmemh: " + table.name() + " code " + std::to_string(raw) +
                                   " is not a code of " + f.describe());
        std::snprintf(buf, sizeof buf, "%0*" PRIx64 "\n", digits, to_bits(raw, f));
        out << buf;
    }
}

}  // namespace bumpsim
