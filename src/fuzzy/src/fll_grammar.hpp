#pragma once
// The FLL grammar of terms ("name Triangle 0 1 2 [height]") and rules ("if a is [hedges] t and
// ... then o is t ... [with w]"), shared by every format reader: FCL writes terms and rules
// the same way, and FIS rules are translated to this text.

#include <optional>
#include <string>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy::detail {

// Without leading and trailing spaces, tabs and carriage returns.
std::string trim(const std::string& s);
// A line without its "//" or "#" comment, trimmed (the FIS and FCL convention).
std::string strip_comments(std::string line);
// A number as FLL writes it: decimal, "nan", "inf", "-inf", an optional '+'.
std::optional<double> parse_number(const std::string& w);

// Throws InputError at `at` (line, and the column where `text` starts) in `file`, with the
// diagnostic category given (e.g. "fis").
// "name Kind parameters... [height]" as in FLL; `col` is where `value` starts.
Term parse_term(const std::string& value, const std::string& file, SourcePosition at, int col,
                Category category);

Rule parse_rule(const Engine& engine, const std::string& text, const std::string& file,
                SourcePosition at, Category category);

}  // namespace pfnav::fuzzy::detail
