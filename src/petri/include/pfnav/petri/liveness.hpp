#pragma once
// Behavioural properties from the strongly connected components of a complete reachability
// graph: liveness, reversibility and home markings.

#include <cstdint>
#include <vector>

#include "pfnav/petri/net.hpp"
#include "pfnav/petri/state_space.hpp"

namespace pfnav::petri {

struct SccSummary {
  std::uint64_t component_count = 0;
  std::uint64_t bottom_component_count = 0;
  // A transition is live iff every bottom SCC contains a marking that enables it (a bottom
  // SCC is closed, so that firing stays inside it and can repeat forever).
  std::vector<bool> transition_live;
  bool live = false;
  // Reversible: the initial marking is reachable from every reachable marking, i.e. the whole
  // graph is one SCC.
  bool reversible = false;
  // Home markings exist iff there is exactly one bottom SCC; they are its markings.
  std::uint64_t home_marking_count = 0;
  std::vector<std::uint32_t> home_markings;  // state indices, the first few
  std::uint64_t states_reaching_initial = 0;
};

// States reaching the initial marking are found first by sweeps over the edges (at most
// `max_sweeps`, each a sequential pass); when they are not all of them, or the sweeps did not
// settle, one Tarjan pass finds the rest of the components.
SccSummary analyse_components(const Net& net, const StateSpace& space,
                              std::size_t max_home_markings_kept = 10, unsigned max_sweeps = 64);

// States (indices) from which `target` is reachable, by a backward search over the graph.
std::vector<bool> states_reaching(const StateSpace& space, std::uint32_t target);

}  // namespace pfnav::petri
