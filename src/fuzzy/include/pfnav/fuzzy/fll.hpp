#pragma once
// FLL, the FuzzyLite Language: read (with file:line:col diagnostics) and write.

#include <string>
#include <string_view>

#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy {

// Throws pfnav::InputError: syntax errors stop at the first; unknown variables, terms, norms
// and defuzzifiers in a well-formed file are all reported together.
Engine read_fll(std::string_view text, const std::string& file = "<input>");
Engine read_fll_file(const std::string& path);

std::string write_fll(const Engine& engine);

}  // namespace pfnav::fuzzy
