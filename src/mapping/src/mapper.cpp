#include "pfnav/mapping/mapper.hpp"

#include <cmath>
#include <numbers>

namespace pfnav::mapping {

namespace {
// Readings beyond this (and short of the far reading) are mapped from too far for a heading
// error of a few degrees to place them well; they still weigh the particles.
constexpr double kMapRangeM = 0.9;
}  // namespace

Mapper::Mapper(const MapSpec& spec, const MotionNoiseModel& noise, std::uint64_t seed)
    : spec_(spec),
      grid_(spec.grid),
      planner_(grid_, spec.cost),
      localizer_(spec.particles, noise, seed) {}

void Mapper::start(double footprint_radius_m) {
  radius_ = footprint_radius_m;
  localizer_.reset(0, 0, 0);
  pose_ = localizer_.estimate();
  if (!oracle_) grid_.add_footprint(0, 0, radius_);
  refresh();
}

void Mapper::refresh() {
  if (grid_.take_changes()) {
    stale_ = true;
    ++updates_;
  }
}

void Mapper::walked(double moved_m, int steps) {
  localizer_.walk(moved_m, steps);
  pose_ = localizer_.estimate();
  moved_ = true;
}

void Mapper::turned(double angle) {
  localizer_.turn(angle);
  pose_ = localizer_.estimate();
  moved_ = true;
}

void Mapper::fell() {
  localizer_.scatter_heading(0.35);  // the body file's 20° after getting up
  pose_ = localizer_.estimate();
}

void Mapper::sensed(const std::array<Beam, 3>& beams) {
  // Only a frame after a motion says something new (a held frame repeats the last).
  if (!moved_) return;
  moved_ = false;
  localizer_.weigh(grid_, beams, spec_.ranger);
  pose_ = localizer_.estimate();
  if (oracle_) return;
  grid_.add_footprint(pose_.x, pose_.y, radius_);
  // Mapped from every pose, however uncertain: waiting for the particles to agree starved the
  // map (docs/navigation.md, "what was tried").
  for (const auto& b : beams) {
    if (b.range_m < 0 || (b.range_m > kMapRangeM && b.range_m < spec_.ranger.max_m)) continue;
    const double a = pose_.heading + b.angle;
    grid_.add_reading(pose_.x + b.offset_m * std::cos(a), pose_.y + b.offset_m * std::sin(a), a,
                      b.range_m, spec_.ranger);
  }
  refresh();
}

void Mapper::viewed(double pan_rad, double half_fov, bool target_seen, double bearing_rad,
                    double distance_m) {
  const double a = pose_.heading + pan_rad;
  grid_.add_view(pose_.x, pose_.y, a, half_fov, spec_.view_range_m);
  if (target_seen && !oracle_)
    grid_.add_target_ray(pose_.x, pose_.y, pose_.heading + bearing_rad, distance_m);
  refresh();
}

void Mapper::search_again(bool rebuild_map) {
  if (oracle_ || !rebuild_map) {
    grid_.forget_looks();
  } else {
    grid_.clear();
    grid_.add_footprint(pose_.x, pose_.y, radius_);
  }
  planner_.clear_blacklist();
  refresh();
}

void Mapper::bumped() {
  localizer_.weigh_contact(grid_, planner(), radius_);
  pose_ = localizer_.estimate();
  if (oracle_) return;
  for (const double deg : {0.0, 35.0, -35.0}) {
    const double at = pose_.heading + deg * std::numbers::pi / 180, along = radius_ + 0.02;
    grid_.add_contact(pose_.x + along * std::cos(at), pose_.y + along * std::sin(at));
  }
  refresh();
}

}  // namespace pfnav::mapping
