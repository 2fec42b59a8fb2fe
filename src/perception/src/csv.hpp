#pragma once
// Two-column numeric CSV files: '#' comments, an optional header line of names.

#include <string>
#include <utility>
#include <vector>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav::perception::detail {

// Rows of two numbers; a first line naming `first` and `second` is a header. InputError
// naming the file and line for anything else.
std::vector<std::pair<double, double>> read_pairs(const std::string& path, Category category,
                                                  const char* first, const char* second);

}  // namespace pfnav::perception::detail
