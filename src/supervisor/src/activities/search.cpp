#include "search.hpp"

#include "walks.hpp"

namespace pfnav::supervisor::activities {

ActivitySchema Search::schema() {
  return {"P2: pans the camera through a sweep until the target is seen",
          {ParameterSpec::list("sweep_deg", {0, 40, -40, 80, -80}, -90, 90, "°",
                               "the pan angles, in order (the pan servo's range)"),
           ParameterSpec::number(
               "min_new_cm", 0, 0, 1000, "cm",
               "with a map: skip a pan whose view holds less unsearched floor a ray (0: never)")}};
}

Search::Search(const ActivityParameters& p)
    : angles_(p.list("sweep_deg")), min_new_cm_(p.number("min_new_cm")) {}

// With a map, a pan is worth its time when its view holds floor the camera has not searched
// (at least min_new_cm a ray): the rest of the sweep would only look again.
bool Search::worth_looking(const Context& c, double pan_deg) const {
  if (!c.map || min_new_cm_ <= 0) return true;
  const auto& g = c.map->grid();
  const double cells = g.unlooked_in_view(c.x, c.y, c.heading + pan_deg * kDeg, c.half_fov_rad,
                                          c.map->spec().view_range_m);
  return 100 * cells * g.cell_m() >= min_new_cm_;
}

void Search::step(Context& c) {
  if (c.ignore_target_moves > 0) {
    c.command({Motion::kPanCamera, 0});
    c.vars[Var::kTargetVisible] = 0;
    c.vars[Var::kSweepDone] = 1;
    return;
  }
  while (next_ < angles_.size() && !worth_looking(c, angles_[next_])) ++next_;
  if (next_ < angles_.size()) {
    c.command({Motion::kPanCamera, angles_[next_++]});
    if (c.vars[Var::kTargetVisible] == 0 && next_ >= angles_.size()) {
      c.command({Motion::kPanCamera, 0});
      c.vars[Var::kSweepDone] = 1;
    }
    return;
  }
  // The rest of the sweep skipped: the camera to the front, a frame that says whether the
  // target is in sight after all.
  c.command({Motion::kPanCamera, 0});
  if (c.vars[Var::kTargetVisible] == 0) c.vars[Var::kSweepDone] = 1;
}

}  // namespace pfnav::supervisor::activities
