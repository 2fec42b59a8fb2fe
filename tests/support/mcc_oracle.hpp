#pragma once
// Reads a Model Checking Contest oracle.txt (shared by the tests and the benchmarks).

#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace pfnav::testing {

struct MccOracle {
  std::map<std::string, std::uint64_t> state_space;  // STATES, TRANSITIONS, MAX_TOKEN_IN_PLACE, ...
  std::map<std::string, bool> formulas;              // ReachabilityDeadlock, Liveness, ...

  std::optional<std::uint64_t> value(const std::string& key) const {
    const auto it = state_space.find(key);
    return it == state_space.end() ? std::nullopt : std::optional<std::uint64_t>(it->second);
  }
  std::optional<bool> formula(const std::string& key) const {
    const auto it = formulas.find(key);
    return it == formulas.end() ? std::nullopt : std::optional<bool>(it->second);
  }
};

inline MccOracle read_mcc_oracle(const std::string& path) {
  MccOracle o;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string kind, key, value;
    words >> kind >> key >> value;
    if (kind == "STATE_SPACE") o.state_space[key] = std::stoull(value);
    if (kind == "FORMULA") o.formulas[key] = value == "TRUE";
  }
  return o;
}

// The 24 contest nets with their state-space answers, copied into the repository
// (tests/data/mcc-state-space/README.md).
inline std::string mcc_dir() {
  return std::string(PFNAV_SOURCE_DIR) + "/tests/data/mcc-state-space";
}

}  // namespace pfnav::testing
