#pragma once
// How fuzzylite writes numbers: three decimals ("nan", "inf", "-inf"); a value that three
// decimals would change is written in full (shortest exact form), so that write → read is
// lossless where fuzzylite's own files would round.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy::detail {

inline std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char three[64];
  std::snprintf(three, sizeof three, "%.3f", v);
  if (std::strtod(three, nullptr) == v) return three;
  char exact[64];
  const auto r = std::to_chars(exact, exact + sizeof exact, v);
  return std::string(exact, r.ptr);
}

// A term's parameters as FLL (and FCL) write them: numbers, then the height when it is not 1;
// a Function's formula.
inline std::string term_parameters_text(const Term& t) {
  if (t.kind == TermKind::kFunction) return t.formula;
  std::string out;
  for (double p : t.parameters) out += (out.empty() ? "" : " ") + format_number(p);
  if (t.height != 1.0) out += " " + format_number(t.height);
  return out;
}

}  // namespace pfnav::fuzzy::detail
