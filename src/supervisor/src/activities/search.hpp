#pragma once
// P2: a pan sweep; stops at the first angle that shows the target. After a blocked approach
// the sweep is skipped for a few exploration moves.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class Search final : public Activity {
 public:
  static ActivitySchema schema();
  explicit Search(const ActivityParameters& p);
  void enter(Context&) override { next_ = 0; }
  void step(Context& c) override;

 private:
  bool worth_looking(const Context& c, double pan_deg) const;

  std::vector<double> angles_;
  double min_new_cm_;
  std::size_t next_ = 0;
};

}  // namespace pfnav::supervisor::activities
