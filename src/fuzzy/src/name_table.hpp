#pragma once
// Lookup in a fixed table of FLL names: one loop for norms, defuzzifiers and activations; and
// the two-way tables between FLL's names and another format's (FIS, FCL).

#include <cstddef>
#include <string>
#include <utility>

namespace pfnav::fuzzy::detail {

template <class T, std::size_t N>
bool lookup_name(const std::pair<const char*, T> (&table)[N], const std::string& name, T& out) {
  for (const auto& [n, v] : table) {
    if (name == n) {
      out = v;
      return true;
    }
  }
  return false;
}

// One thing's name in FLL and in another format.
struct NamePair {
  const char* fll;
  const char* other;
};

// A name in one column from the other; unknown names pass through, as in fuzzylite.
template <std::size_t N>
std::string to_other(const NamePair (&table)[N], const std::string& fll) {
  for (const auto& n : table) {
    if (fll == n.fll) return n.other;
  }
  return fll;
}
template <std::size_t N>
std::string from_other(const NamePair (&table)[N], const std::string& other) {
  for (const auto& n : table) {
    if (other == n.other) return n.fll;
  }
  return other;
}

}  // namespace pfnav::fuzzy::detail
