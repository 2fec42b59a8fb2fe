#pragma once
// Karp–Miller coverability graph: markings over N ∪ {ω}. It always terminates, so it decides
// boundedness and names the places that can grow without limit.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "pfnav/petri/net.hpp"

namespace pfnav::petri {

inline constexpr Tokens kOmega = std::numeric_limits<Tokens>::max();

struct CoverabilityResult {
  bool complete = true;
  std::string incomplete_reason;
  std::uint64_t nodes = 0;
  bool bounded = true;
  std::vector<bool> unbounded_place;     // ω appears in some node
  std::vector<Tokens> place_bound;       // the largest finite value (meaningful when bounded)
  std::vector<bool> transition_enabled;  // quasi-liveness is exact on the coverability graph
};

CoverabilityResult coverability(const Net& net, std::uint64_t max_nodes);

}  // namespace pfnav::petri
