#pragma once
// What the sequential and the parallel explorer share: the start from m0, the limits, the stop,
// and the tallies of the expanders gathered into the StateSpace.

#include <chrono>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "expander.hpp"
#include "pfnav/petri/state_space.hpp"

namespace pfnav::petri::detail {

class ExplorationRun {
 public:
  ExplorationRun(const Net& net, const MarkingCodec& codec, const ExplorationLimits& limits,
                 StateSpace& out, ExplorationVisitor* visitor);

  // Creates the store and inserts m0 (and shows it to the visitor). An overflow when m0 does not
  // fit its fields; false in `go_on` when the visitor stopped at m0 (the run is finished then).
  std::optional<Overflow> start(bool& go_on);
  // True (and the run finished, incomplete) when a state, memory or time limit is passed.
  bool over_limits();
  void stop_by_visitor();
  // The tallies of every expander, in the order of the states they expanded, into the result.
  void finish(std::span<const ExpansionTally* const> tallies);

  const Net& net;
  const MarkingCodec& codec;
  const ExplorationLimits& limits;
  StateSpace& out;
  ExplorationVisitor* visitor;  // null: nobody watches (the hot path skips every visitor step)
  std::vector<Tokens> marking;  // a discovered state, decoded for the visitor

 private:
  void stop(std::string reason);
  std::chrono::steady_clock::time_point start_time_;
};

// Each explorer returns an overflow when a field was too narrow (the caller widens and restarts).
std::optional<Overflow> explore_sequentially(ExplorationRun& run);
std::optional<Overflow> explore_in_parallel(ExplorationRun& run, unsigned jobs);

}  // namespace pfnav::petri::detail
