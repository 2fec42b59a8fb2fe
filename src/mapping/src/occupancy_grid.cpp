#include "pfnav/mapping/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

#include "pfnav/mapping/ray_model.hpp"

namespace pfnav::mapping {

OccupancyGrid::OccupancyGrid(GridSpec spec)
    : cell_(std::clamp(spec.cell_m, 0.01, 0.5)),
      half_(std::max(spec.extent_m, 1.0) / 2),
      side_(static_cast<int>(std::ceil(2 * half_ / cell_))),
      log_odds_(static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_), 0.0f),
      looked_(log_odds_.size(), 0),
      seen_in_frame_(log_odds_.size(), 0) {
  half_ = side_ * cell_ / 2;
  per_cell_ = 1 / cell_;
  touched_ = {side_, side_, -1, -1};
}

OccupancyGrid::Changes OccupancyGrid::take_changes() {
  const Changes c = changes_;
  changes_ = {};
  return c;
}

void OccupancyGrid::add_reading(double x, double y, double angle, double range_m,
                                const RangerModel& m) {
  ray::reading(*this, x, y, angle, range_m, m, [this](int k, float delta) { add(k, delta); });
}

void OccupancyGrid::forget_looks() {
  std::fill(looked_.begin(), looked_.end(), std::uint8_t{0});
}

void OccupancyGrid::clear() {
  std::fill(log_odds_.begin(), log_odds_.end(), 0.0f);
  touched_ = {side_, side_, -1, -1};
  forget_looks();
  changes_ = {true, true};
}

void OccupancyGrid::add_footprint(double x, double y, double radius_m) {
  ray::disk(*this, x, y, radius_m, [this](int k) {
    if (log_odds(k) > -kClamp) add(k, -kClamp);
  });
}

void OccupancyGrid::add_contact(double x, double y) {
  add(index(x, y), kClamp);
}

namespace {
// One ray per cell width at the far end of a camera's view.
int view_rays(double half_fov, double range_m, double cell_m) {
  return std::max(3, static_cast<int>(std::ceil(2 * half_fov * range_m / cell_m)));
}
}  // namespace

void OccupancyGrid::add_view(double x, double y, double angle, double half_fov, double range_m) {
  const int rays = view_rays(half_fov, range_m, cell_);
  ++frame_;  // a cell many rays cross near the camera is still seen once a frame
  for (int r = 0; r < rays; ++r) {
    const double a = angle - half_fov + 2 * half_fov * r / (rays - 1);
    ray::trace(*this, x, y, a, 0, range_m, [this](int k) {
      if (occupied(k)) return false;
      const auto cell = static_cast<std::size_t>(k);
      if (seen_in_frame_[cell] == frame_) return true;
      seen_in_frame_[cell] = frame_;
      if (looked_[cell] < 255) ++looked_[cell];
      return true;
    });
  }
}

double OccupancyGrid::unlooked_in_view(double x, double y, double angle, double half_fov,
                                       double range_m) const {
  const int rays = view_rays(half_fov, range_m, cell_);
  long unlooked = 0;
  for (int r = 0; r < rays; ++r) {
    const double a = angle - half_fov + 2 * half_fov * r / (rays - 1);
    ray::trace(*this, x, y, a, 0, range_m, [&](int k) {
      if (occupied(k)) return false;
      unlooked += !looked(k);
      return true;
    });
  }
  return static_cast<double>(unlooked) / rays;
}

void OccupancyGrid::add_target_ray(double x, double y, double angle, double distance_m) {
  ray::trace(*this, x, y, angle, 0, distance_m - 2 * cell_, [this](int k) {
    add(k, kTargetRayLogOdds);
    return true;
  });
}

}  // namespace pfnav::mapping
