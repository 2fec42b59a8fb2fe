#pragma once
// Structural classes of a net (no state space needed).

#include <cstdint>
#include <vector>

#include "pfnav/petri/invariants.hpp"
#include "pfnav/petri/net.hpp"

namespace pfnav::petri {

struct StructuralProperties {
  bool pure = true;           // no place is both input and output of one transition
  bool ordinary = true;       // every arc weight is 1
  bool state_machine = true;  // ordinary, every transition has one input and one output place
  bool marked_graph = true;   // ordinary, every place has one input and one output transition
  bool free_choice = true;    // ordinary, and a place shared by two transitions is their only input
  bool extended_free_choice = true;   // transitions sharing an input place share all of them
  bool strictly_conservative = true;  // every transition consumes as many tokens as it produces
  // x > 0 with x^T·W = 0 exists (every place is in the support of a P-invariant); unknown
  // (false, with conservative_known false) when the invariant computation was incomplete.
  bool conservative = false;
  bool conservative_known = false;
  bool consistent = false;  // y > 0 with W·y = 0 (every transition in a T-invariant)
  bool consistent_known = false;
  struct SelfLoop {
    std::uint32_t place, transition;
  };
  std::vector<SelfLoop> self_loops;
};

StructuralProperties structural_properties(const Net& net, const InvariantSet& p_invariants,
                                           const InvariantSet& t_invariants);

}  // namespace pfnav::petri
