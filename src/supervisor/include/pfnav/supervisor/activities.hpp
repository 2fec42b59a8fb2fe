#pragma once
// The activities of the paper's Table 1, one per place: each step() runs once per control
// cycle while its place is marked, commands at most a few motions and sets outcome variables
// for the guards. Built by name from a mission file's binding (docs/supervisor.md lists them
// and their parameters).

#include <memory>

#include "pfnav/supervisor/context.hpp"
#include "pfnav/supervisor/mission.hpp"

namespace pfnav::supervisor {

class Activity {
 public:
  virtual ~Activity() = default;
  virtual void enter(Context&) {}
  virtual void step(Context& ctx) = 0;
};

// InputError (file, line) for an unknown activity or parameter.
std::unique_ptr<Activity> make_activity(const ActivityBinding& b, const std::string& file);

// Every activity name, for error messages and docs.
const char* activity_names();

}  // namespace pfnav::supervisor
