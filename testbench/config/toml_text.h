// One way to parse TOML text for every reader of it (configuration, scene and sweep files):
// the nesting is checked first (toml++ parses recursively, so a file of 50,000 nested tables
// would overflow the stack), then a parse error becomes a user_error "SOURCE:LINE:COLUMN: what".
#pragma once

#include <toml++/toml.h>

#include <string>

namespace bumpsim {

// Tables, arrays and dotted keys nested deeper than this are refused (docs/pipeline.md).
constexpr int max_toml_nesting = 64;

// Throws user_error naming `source`, line and column: nesting past max_toml_nesting, or a
// syntax error.
toml::table parse_toml_text(const std::string& text, const std::string& source);

}  // namespace bumpsim
