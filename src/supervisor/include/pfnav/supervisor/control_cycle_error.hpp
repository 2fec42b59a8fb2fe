#pragma once
// An exception raised inside one control cycle, said with where it was raised: the cycle, and
// the place and activity stepping or the transition whose guard or firing was evaluated.

#include <stdexcept>
#include <string>

namespace pfnav::supervisor {

class ControlCycleError : public std::runtime_error {
 public:
  // `where`: "place P6 (activity walk_to_goal)", "transition T9 (guard 'at_goal')", ...
  ControlCycleError(int cycle, std::string where, const std::string& what)
      : std::runtime_error("cycle " + std::to_string(cycle) + ", " + where + ": " + what),
        cycle_(cycle),
        where_(std::move(where)) {}
  int cycle() const { return cycle_; }
  const std::string& where() const { return where_; }

 private:
  int cycle_;
  std::string where_;
};

}  // namespace pfnav::supervisor
