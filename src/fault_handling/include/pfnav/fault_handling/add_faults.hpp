#pragma once
// The transformation: a nominal net plus a fault spec gives the net with fault handling.

#include <cstdint>
#include <vector>

#include "pfnav/fault_handling/fault_spec.hpp"
#include "pfnav/petri/net.hpp"

namespace pfnav::fault_handling {

// What one fault of the spec added.
struct AddedFault {
  std::string name;
  Fault::Kind kind = Fault::Kind::kRecover;
  std::size_t sources = 0;
  std::vector<std::string> places, transitions;  // ids, in the order they were made
};

struct FaultNet {
  petri::Net net;
  // The nominal net's places and transitions come first, in its order, unchanged.
  std::size_t nominal_places = 0;
  std::size_t nominal_transitions = 0;
  std::vector<std::uint32_t> returning_places;  // recover and hold places: must lead back
  std::vector<std::uint32_t> stop_places;       // sinks
  // Where a run may end: the stop places and the nominal places no transition leaves (P8).
  std::vector<std::uint32_t> end_places;
  std::vector<AddedFault> added;  // one per fault of the spec
};

// Adds every fault of `spec` to `nominal`. New places follow the nominal ones: first those with
// an id in the spec, in its order, then the numbered ones in the order they are made; new
// transitions are numbered after the largest `T<n>` in the order they are made (for each fault,
// the way in from each source — for a hold fault with its way back — then a recover fault's
// way out). Positions: a given `at`, else computed from the sources'. InputError at the spec's
// line for a place the net (or an earlier fault) does not have, an id taken twice, a source
// without `{activity}` words where a name needs them.
FaultNet add_faults(const petri::Net& nominal, const FaultSpec& spec);

}  // namespace pfnav::fault_handling
