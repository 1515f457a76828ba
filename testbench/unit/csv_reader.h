// Reading a CSV input file of numbers: a header line naming the columns, then one record per
// line. Columns are found by name; other columns are ignored. Every mistake in the file is a
// user_error naming the place: "FILE:LINE: ..." or "FILE:LINE:COLUMN (column K): ...", with
// COLUMN the header name and K its 1-based position.
//
// Fields may be quoted ("a, b" and "" for a quote, RFC 4180) but not span lines; spaces around
// a field are ignored; blank lines are skipped; CRLF line ends are accepted.
#pragma once

#include <cstddef>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace bumpsim {

class csv_reader {
public:
    // Opens `path` and reads its header. Throws user_error when the file cannot be read, is
    // empty, or its header names a column twice.
    explicit csv_reader(std::string path);

    const std::string& path() const { return path_; }
    const std::vector<std::string>& header() const { return header_; }

    // Position of a column in the header, if present.
    std::optional<std::size_t> find(const std::string& name) const;
    // Position of a column that must be present; throws user_error "FILE:1: missing column".
    std::size_t require(const std::string& name) const;

    // Advances to the next record; false at the end of the file. Throws user_error when the
    // record has a different number of fields than the header.
    bool next();
    int line() const { return line_; }  // 1-based line number of the current record

    // Field `column` of the current record as a finite number; throws user_error naming the
    // place when it is empty, not a number, or not finite.
    double number(std::size_t column) const;
    const std::string& text(std::size_t column) const { return fields_.at(column); }

    // "FILE:LINE:NAME (column K)", the prefix of a message about one field.
    std::string where(std::size_t column) const;
    // "FILE:LINE", the prefix of a message about the current record.
    std::string where() const;

private:
    std::vector<std::string> split(const std::string& line) const;

    std::string path_;
    std::ifstream in_;
    std::vector<std::string> header_;
    std::vector<std::string> fields_;
    int line_ = 0;
};

// Parses a whole string as a number (an optional leading '+' is allowed; "nan" and "inf" are
// numbers here); nullopt otherwise. Locale independent.
std::optional<double> parse_number(const std::string& s);
// The same, but nullopt for a non-finite value too.
std::optional<double> parse_finite_number(const std::string& s);

}  // namespace bumpsim
