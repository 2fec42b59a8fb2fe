#pragma once
// P9: ask the FIS what to do (or, every few moves, ask for a new search); a loop (the same
// dead-reckoned cell visited loop_visits times; 0: never, as in the paper) is broken by turning
// around on the other wall, or (loop_break: least_visited) towards the least visited direction.
// With `escape_moves: N`, the N moves after a loop break walk on that way while the front is
// clear, whatever the FIS says (a wall follower turns back to the walls of the loop it just left).

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class Explore final : public Activity {
 public:
  static ActivitySchema schema();
  explicit Explore(const ActivityParameters& p)
      : search_every_(p.whole("search_every")),
        loop_visits_(p.whole("loop_visits")),
        escape_moves_(p.whole("escape_moves")) {}
  void step(Context& c) override;

 private:
  int search_every_, loop_visits_, escape_moves_;
};

}  // namespace pfnav::supervisor::activities
