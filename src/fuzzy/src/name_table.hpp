#pragma once
// Lookup in a fixed table of FLL names: one loop for norms, defuzzifiers and activations.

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

}  // namespace pfnav::fuzzy::detail
