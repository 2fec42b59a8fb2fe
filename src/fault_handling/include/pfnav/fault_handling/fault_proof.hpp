#pragma once
// What a net with fault handling must satisfy, decided on its reachability graph.

#include <cstdint>
#include <string>
#include <vector>

#include "pfnav/fault_handling/add_faults.hpp"
#include "pfnav/petri/query.hpp"

namespace pfnav::fault_handling {

struct Claim {
  enum class Verdict { kHolds, kFails, kUndecided };
  std::string name;       // "safe", "conservative", "deadlocks only at end places", ...
  std::string statement;  // what was proved, in words
  Verdict verdict = Verdict::kUndecided;
  std::string evidence;  // why: counts, a counterexample firing sequence, a limit reached
};

struct FaultProof {
  std::vector<Claim> claims;
  std::uint64_t markings = 0;
  double seconds = 0;
  bool holds() const;
  bool decided() const;
};

// Safe (no reachable marking puts two tokens in one place), conservative (a positive P-invariant
// covers every place), deadlocks only at end places (AG (deadlock -> some end place marked)),
// and for each recover and hold place f: AG (f -> EF no fault place marked).
FaultProof prove(const FaultNet& faulty, const petri::QueryLimits& limits = {});

}  // namespace pfnav::fault_handling
