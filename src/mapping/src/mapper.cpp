#include "pfnav/mapping/mapper.hpp"

#include <cmath>
#include <numbers>

#include "pfnav/mapping/ray_model.hpp"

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
      localizer_(spec.particles, noise, seed),
      maps_(grid_, spec.particle_maps ? spec.particles : 1) {}

bool Mapper::own_maps() const {
  return spec_.particle_maps && !oracle_;
}

template <class Each>
void Mapper::each_particle(Each&& each) {
  for (int p = 0; p < maps_.particles(); ++p) each(p, localizer_.particle(p));
}

void Mapper::believe() {
  pose_ = localizer_.estimate();
  if (own_maps()) maps_.copy_to(pose_.particle, grid_);
  refresh();
}

void Mapper::start(double footprint_radius_m) {
  radius_ = footprint_radius_m;
  localizer_.reset(0, 0, 0);
  if (own_maps()) {
    each_particle([&](int p, Pose) { maps_.add_footprint(p, 0, 0, radius_); });
  } else if (!oracle_) {
    grid_.add_footprint(0, 0, radius_);
  }
  believe();
}

void Mapper::refresh() {
  const auto changes = grid_.take_changes();
  if (changes.any) ++updates_;
  if (changes.obstacles) stale_ = true;  // the costmap depends on the obstacles alone
}

void Mapper::walked(double moved_m, int steps, bool measured) {
  localizer_.walk(moved_m, steps, measured);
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
  if (own_maps()) {
    // Each particle is weighed against its own map and maps the frame from its own pose.
    if (localizer_.weigh(maps_, grid_, beams, spec_.ranger)) maps_.follow(localizer_.parents());
    std::array<ray::Direction, 3> turn;
    for (std::size_t k = 0; k < beams.size(); ++k) turn[k] = ray::Direction::of(beams[k].angle);
    each_particle([&](int p, Pose q) {
      maps_.add_footprint(p, q.x, q.y, radius_);
      const auto heading = ray::Direction::of(q.heading);
      for (std::size_t k = 0; k < beams.size(); ++k) {
        const auto& b = beams[k];
        if (!mapped(b)) continue;
        const auto d = heading.turned(turn[k]);
        maps_.add_reading(p, q.x + b.offset_m * d.c, q.y + b.offset_m * d.s, d, b.range_m,
                          spec_.ranger);
      }
    });
    believe();
    return;
  }
  localizer_.weigh(grid_, beams, spec_.ranger);
  pose_ = localizer_.estimate();
  if (oracle_) return;
  grid_.add_footprint(pose_.x, pose_.y, radius_);
  // Mapped from every pose, however uncertain: waiting for the particles to agree starved the
  // map (docs/navigation.md, "what was tried").
  for (const auto& b : beams) {
    if (!mapped(b)) continue;
    const double a = pose_.heading + b.angle;
    grid_.add_reading(pose_.x + b.offset_m * std::cos(a), pose_.y + b.offset_m * std::sin(a), a,
                      b.range_m, spec_.ranger);
  }
  refresh();
}

bool Mapper::mapped(const Beam& b) const {
  return b.range_m >= 0 && (b.range_m <= kMapRangeM || b.range_m >= spec_.ranger.max_m);
}

void Mapper::viewed(double pan_rad, double half_fov, bool target_seen, double bearing_rad,
                    double distance_m) {
  // A frame that sees the target has not searched its floor without finding it.
  if (!target_seen)
    grid_.add_view(pose_.x, pose_.y, pose_.heading + pan_rad, half_fov, spec_.view_range_m);
  if (!target_seen || oracle_) return refresh();
  if (!own_maps()) {
    grid_.add_target_ray(pose_.x, pose_.y, pose_.heading + bearing_rad, distance_m);
    return refresh();
  }
  each_particle([&](int p, Pose q) {
    maps_.add_target_ray(p, q.x, q.y, q.heading + bearing_rad, distance_m);
  });
  believe();
}

void Mapper::search_again(bool rebuild_map) {
  if (oracle_ || !rebuild_map) {
    grid_.forget_looks();
  } else if (own_maps()) {
    grid_.clear();
    maps_.clear();
    each_particle([&](int p, Pose q) { maps_.add_footprint(p, q.x, q.y, radius_); });
    maps_.copy_to(pose_.particle, grid_);
  } else {
    grid_.clear();
    grid_.add_footprint(pose_.x, pose_.y, radius_);
  }
  planner_.clear_blacklist();
  refresh();
}

void Mapper::bumped() {
  const bool resampled = localizer_.weigh_contact(grid_, planner(), radius_);
  if (own_maps()) {
    if (resampled) maps_.follow(localizer_.parents());
    each_particle([&](int p, Pose q) {
      for (const double deg : {0.0, 35.0, -35.0}) {
        const double at = q.heading + deg * std::numbers::pi / 180, along = radius_ + 0.02;
        maps_.add_contact(p, q.x + along * std::cos(at), q.y + along * std::sin(at));
      }
    });
    return believe();
  }
  pose_ = localizer_.estimate();
  if (oracle_) return;
  for (const double deg : {0.0, 35.0, -35.0}) {
    const double at = pose_.heading + deg * std::numbers::pi / 180, along = radius_ + 0.02;
    grid_.add_contact(pose_.x + along * std::cos(at), pose_.y + along * std::sin(at));
  }
  refresh();
}

}  // namespace pfnav::mapping
