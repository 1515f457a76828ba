#include "testbench/config/toml_text.h"

#include "model/errors.h"

#include <cctype>

namespace bumpsim {
namespace {

[[noreturn]] void fail_at(const std::string& source, int line, int column, const std::string& what) {
    throw user_error(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
}

// The deepest nesting of the text, outside strings and comments: open brackets and braces, plus
// the dots of the dotted key being read (a dot between two digits is a number's).
void check_nesting(const std::string& text, const std::string& source) {
    int line = 1, column = 0, brackets = 0, dots = 0;
    const size_t n = text.size();
    auto too_deep = [&] {
        fail_at(source, line, column,
                "nested deeper than " + std::to_string(max_toml_nesting) + " levels (the limit)");
    };
    for (size_t i = 0; i < n; ++i) {
        const char c = text[i];
        ++column;
        if (c == '\n') {
            ++line;
            column = 0;
            dots = 0;
        } else if (c == '#') {
            while (i + 1 < n && text[i + 1] != '\n') ++i;
        } else if (c == '"' || c == '\'') {
            const bool multi = i + 2 < n && text[i + 1] == c && text[i + 2] == c;
            const std::string close = multi ? std::string(3, c) : std::string(1, c);
            size_t j = i + close.size();
            while (j < n && text.compare(j, close.size(), close) != 0) {
                if (c == '"' && text[j] == '\\') ++j;  // an escaped character
                if (j < n && text[j] == '\n') {
                    if (!multi) break;  // an unterminated string: the parser says so
                    ++line;
                    column = 0;
                }
                ++j;
            }
            i = std::min(j + close.size(), n) - 1;
        } else if (c == '[' || c == '{') {
            if (++brackets + dots > max_toml_nesting) too_deep();
        } else if (c == ']' || c == '}') {
            if (brackets > 0) --brackets;
        } else if (c == '.') {
            const bool in_number = i > 0 && i + 1 < n && std::isdigit(static_cast<unsigned char>(text[i - 1])) &&
                                   std::isdigit(static_cast<unsigned char>(text[i + 1]));
            if (!in_number && brackets + ++dots > max_toml_nesting) too_deep();
        } else if (c == '=' || c == ',') {
            dots = 0;  // the key has ended (or the next one of an inline table starts)
        }
    }
}

}  // namespace

toml::table parse_toml_text(const std::string& text, const std::string& source) {
    check_nesting(text, source);
    try {
        return toml::parse(text, source);
    } catch (const toml::parse_error& e) {
        const auto& at = e.source().begin;
        fail_at(source, static_cast<int>(at.line), static_cast<int>(at.column), std::string(e.description()));
    }
}

}  // namespace bumpsim
