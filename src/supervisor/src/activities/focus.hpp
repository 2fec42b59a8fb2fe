#pragma once
// P4: is the target centred in the image?

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class Focus final : public Activity {
 public:
  static ActivitySchema schema();
  explicit Focus(const ActivityParameters& p) : tolerance_deg_(p.number("tolerance_deg")) {}
  void step(Context& c) override;

 private:
  double tolerance_deg_;
};

}  // namespace pfnav::supervisor::activities
