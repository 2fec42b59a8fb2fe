#include "csv.hpp"

#include <cmath>
#include <sstream>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav::perception::detail {

std::vector<std::pair<double, double>> read_pairs(const std::string& path, Category category,
                                                  const char* first, const char* second) {
  std::istringstream in(read_text_file(path));
  std::vector<std::pair<double, double>> rows;
  std::string line;
  int line_no = 0;
  const auto number = [](const std::string& s, double& v) {
    char* end = nullptr;
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return false;
    v = std::strtod(s.c_str() + b, &end);
    while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
    return end != s.c_str() + b && *end == '\0' && std::isfinite(v);
  };
  while (std::getline(in, line)) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto comma = line.find(',');
    if (comma == std::string::npos)
      throw InputError(Diagnostic{path,
                                  {line_no, 1},
                                  category,
                                  std::string("expected '") + first + "," + second + "'",
                                  {}});
    double a = 0, b = 0;
    if (!number(line.substr(0, comma), a) || !number(line.substr(comma + 1), b)) {
      if (rows.empty() && line.find(first) != std::string::npos) continue;  // the header
      throw InputError(Diagnostic{
          path,
          {line_no, 1},
          category,
          std::string("expected two numbers '") + first + "," + second + "', found '" + line + "'",
          {}});
    }
    rows.push_back({a, b});
  }
  return rows;
}

}  // namespace pfnav::perception::detail
