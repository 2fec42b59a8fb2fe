// FLD tables (fuzzylite's data format): rows of input and output values, read and written.

#include <cmath>
#include <cstdio>
#include <sstream>

#include "pfnav/fuzzy/evaluator.hpp"

namespace pfnav::fuzzy {

FldTable read_fld(const std::string& text, const std::string& file) {
  FldTable t;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    if (t.header.empty()) {
      t.header = w;
      continue;
    }
    std::vector<double> row;
    for (const auto& s : w) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (end == s.c_str() || *end != '\0') {
        throw InputError(Diagnostic{file, {line_no, 1}, "fld", "not a number: '" + s + "'", {}});
      }
      row.push_back(v);
    }
    if (row.size() != t.header.size()) {
      throw InputError(Diagnostic{file,
                                  {line_no, 1},
                                  "fld",
                                  "row has " + std::to_string(row.size()) + " values, the header " +
                                      std::to_string(t.header.size()),
                                  {}});
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string format_fld_value(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9f", v);
  return buffer;
}

}  // namespace pfnav::fuzzy
