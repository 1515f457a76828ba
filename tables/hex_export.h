// A ROM table as a Verilog $readmemh file, for an RTL team to take: a `//` header comment
// stating what the table holds (name, function, domain, index format, entry format with the
// value of one LSB, number of entries, generator version), then one hex word per line,
// address 0 first. Each word is the entry's two's-complement (or unsigned) bit pattern in the
// entry width, zero-padded to ceil(bits / 4) digits.
#pragma once

#include "tables/lookup_table.h"

#include <ostream>
#include <string>
#include <vector>

namespace bumpsim {

// "bumpsim <version>": the program whose generators filled the tables.
std::string table_generator_version();

// The header comment lines written before the data, each starting with "//".
std::vector<std::string> readmemh_header(const lookup_table& table);

void write_readmemh(std::ostream& out, const lookup_table& table);

// The entry format in words: "s16.14: signed two's complement, 16 bits, 14 fraction bits;
// 1 LSB = 2^-14 = 6.103515625e-05".
std::string describe_entry_format(const fixed_format& f);

}  // namespace bumpsim
