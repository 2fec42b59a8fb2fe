#pragma once
// The supervisor: runs a mission's Petri net. Each control cycle the activities of the marked
// places step (commanding the robot), then the guards of the enabled transitions are evaluated
// and the holding one of highest priority fires (m' = m + W·s). Conformance is checked every
// cycle: a fired transition must be enabled, and the marking must keep every P-invariant's
// weighted token count; a violation stops the run with an error. No hand-written state
// machine: the net is the PNML.

#include <memory>
#include <string>
#include <vector>

#include "pfnav/petri/net.hpp"
#include "pfnav/supervisor/activities.hpp"
#include "pfnav/supervisor/control_cycle_error.hpp"
#include "pfnav/supervisor/guards.hpp"
#include "pfnav/supervisor/mission.hpp"

namespace pfnav::supervisor {

struct CycleRecord {
  int cycle;
  double time_s;
  int fired;  // transition index, or -1
};

class Supervisor {
 public:
  // Loads the mission's net and binds its places and transitions; every problem (a place or
  // transition without a binding, an unknown id, activity or guard name) is an InputError. The
  // activities and guard variables are the registry's (a program's own, or pfnav's).
  Supervisor(const MissionFile& mission, Context& ctx,
             const ActivityRegistry& activities = shipped_activities());
  ~Supervisor();

  // One control cycle; false once the mission has ended (ctx.finished says how). An exception an
  // activity or a guard raises comes out as a ControlCycleError naming the cycle, the place and
  // its activity or the transition and its guard (an InputError keeps its type, with that as
  // its hint).
  bool cycle();
  // Fires transition t by hand (an operator's decision, whatever its guard says), with the same
  // conformance checks; false when it is not enabled or the mission has ended.
  bool fire_by_hand(std::uint32_t t);

  const petri::Net& net() const { return *net_; }
  const petri::Marking& marking() const { return marking_; }
  const std::vector<std::uint32_t>& fired() const { return fired_; }
  int cycles() const { return cycles_; }
  // The first marked place with an activity (the net's "current activity").
  std::size_t current_place() const;
  // What the mission bound: a place's activity name, a transition's guard as written.
  const std::string& activity_name(std::size_t place) const { return activity_name_.at(place); }
  const std::string& guard_text(std::size_t transition) const { return guard_text_.at(transition); }

 private:
  void enter(std::size_t place);
  void fire(std::uint32_t t);
  // The activities' steps, then the first enabled transition whose guard holds fires; false when
  // an activity ended the mission during the steps.
  bool run_cycle();
  // Where the cycle was when it threw: the place stepping or entered, the transition evaluated.
  std::string where_in_cycle() const;

  const MissionFile& mission_;
  Context& ctx_;
  std::unique_ptr<petri::Net> net_;
  petri::Marking marking_;
  std::vector<std::unique_ptr<Activity>> activity_;  // per place
  std::vector<std::string> activity_name_;           // per place
  std::vector<std::string> guard_text_;              // per transition
  static constexpr std::size_t kNowhere = static_cast<std::size_t>(-1);
  std::size_t at_place_ = kNowhere, at_transition_ = kNowhere;
  std::vector<bool> is_condition_;           // places bound to "none"
  std::vector<std::optional<Guard>> guard_;  // per transition
  std::vector<int> priority_;
  std::vector<std::uint32_t> order_;  // transitions by priority, then index
  std::vector<std::vector<std::int64_t>> p_invariants_;
  std::vector<std::int64_t> invariant_totals_;
  std::vector<std::uint32_t> fired_;
  int cycles_ = 0;
};

}  // namespace pfnav::supervisor
