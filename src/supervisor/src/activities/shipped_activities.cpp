// pfnav's own activities, registered the way a program registers its own
// (ActivityRegistry::add<A>: each class brings its schema and builds itself from its parameters).

#include "pfnav/supervisor/activities.hpp"

#include "change_direction.hpp"
#include "compute_distance.hpp"
#include "done.hpp"
#include "explore.hpp"
#include "focus.hpp"
#include "get_up.hpp"
#include "hold.hpp"
#include "knock_down.hpp"
#include "none.hpp"
#include "safe_stop.hpp"
#include "search.hpp"
#include "turn_to_goal.hpp"
#include "wait.hpp"
#include "walk_to_goal.hpp"

namespace pfnav::supervisor {

namespace {

ActivityRegistry make_shipped() {
  using namespace activities;
  ActivityRegistry r;
  r.add<Wait>("wait");
  r.add<Search>("search");
  r.add<TurnToGoal>("turn_to_goal");
  r.add<Focus>("focus");
  r.add<ComputeDistance>("compute_distance");
  r.add<WalkToGoal>("walk_to_goal");
  r.add<KnockDown>("knock_down");
  r.add<Done>("done");
  r.add<Explore>("explore");
  r.add<ChangeDirection>("change_direction");
  r.add<GetUp>("get_up");
  r.add<Hold>("hold");
  r.add<SafeStop>("safe_stop");
  r.add<None>("none");
  return r;
}

}  // namespace

const ActivityRegistry& shipped_activities() {
  static const ActivityRegistry registry = make_shipped();
  return registry;
}

}  // namespace pfnav::supervisor
