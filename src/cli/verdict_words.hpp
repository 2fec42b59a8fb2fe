#pragma once
// How a claim's verdict reads in `pfnav verify` and `pfnav net add-faults` (text and JSON
// alike; `pfnav check` answers in the contest's words instead: TRUE, FALSE, a bound).

namespace pfnav::cli {

inline const char* claim_word(bool decided, bool holds) {
  if (!decided) return "undecided";
  return holds ? "holds" : "FAILS";
}

}  // namespace pfnav::cli
