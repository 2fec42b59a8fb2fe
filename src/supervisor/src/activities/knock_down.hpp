#pragma once
// P7: knock the target down; if it still stands, step closer and try again.
// A knock whose answer the link lost may have been done: when the link is back, the target is
// down if neither the camera nor the front beam finds it where it stood.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class KnockDown final : public Activity {
 public:
  static ActivitySchema schema();
  explicit KnockDown(const ActivityParameters& p)
      : attempts_(p.whole("attempts")), approach_steps_(p.whole("approach_steps")) {}
  void enter(Context&) override {
    left_ = attempts_;
    free_steps_ = approach_steps_;
  }
  void step(Context& c) override;

 private:
  int attempts_, approach_steps_, left_ = 0, free_steps_ = 0;
  bool unanswered_ = false;  // kept across the hold places' round trip
};

}  // namespace pfnav::supervisor::activities
