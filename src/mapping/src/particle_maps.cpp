#include "pfnav/mapping/particle_maps.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

#include "pfnav/mapping/ray_model.hpp"

namespace pfnav::mapping {

namespace {
// calloc: the system hands out zeroed pages, touched only where a map is written.
std::unique_ptr<std::int8_t[], decltype(&std::free)> zeroed(std::size_t bytes) {
  auto* p = static_cast<std::int8_t*>(std::calloc(std::max<std::size_t>(bytes, 1), 1));
  if (p == nullptr) throw std::bad_alloc();
  return {p, &std::free};
}
}  // namespace

ParticleMaps::ParticleMaps(const OccupancyGrid& geometry, int particles)
    : geometry_(geometry),
      particles_(std::max(1, particles)),
      cells_(geometry.cells()),
      maps_(zeroed(cells_ * static_cast<std::size_t>(particles_))),
      scratch_(zeroed(cells_ * static_cast<std::size_t>(particles_))),
      touched_{geometry.side(), geometry.side(), -1, -1} {}

void ParticleMaps::add(int particle, int cell, float delta) {
  auto& v = row(maps_.get(), particle)[cell];
  const int steps = static_cast<int>(std::lround(delta / kStep));
  v = static_cast<std::int8_t>(std::clamp(v + steps, -kClamp, kClamp));
  const int i = geometry_.column(cell), j = geometry_.row(cell);
  touched_ = {std::min(touched_.lo_i, i), std::min(touched_.lo_j, j), std::max(touched_.hi_i, i),
              std::max(touched_.hi_j, j)};
}

void ParticleMaps::add_reading(int particle, double x, double y, double angle, double range_m,
                               const RangerModel& m) {
  ray::reading(geometry_, x, y, angle, range_m, m,
               [&](int k, float delta) { add(particle, k, delta); });
}

void ParticleMaps::add_footprint(int particle, double x, double y, double radius_m) {
  ray::disk(geometry_, x, y, radius_m, [&](int k) {
    if (row(maps_.get(), particle)[k] > -kClamp) add(particle, k, -OccupancyGrid::kClamp);
  });
}

void ParticleMaps::add_contact(int particle, double x, double y) {
  const int k = geometry_.index(x, y);
  if (k >= 0) add(particle, k, OccupancyGrid::kClamp);
}

void ParticleMaps::add_target_ray(int particle, double x, double y, double angle,
                                  double distance_m) {
  ray::trace(geometry_, x, y, angle, 0, distance_m - 2 * geometry_.cell_m(), [&](int k) {
    add(particle, k, OccupancyGrid::kTargetRayLogOdds);
    return true;
  });
}

template <class Row>
void ParticleMaps::each_touched_row(Row&& row_at) const {
  if (touched_.lo_i > touched_.hi_i) return;
  const auto side = static_cast<std::size_t>(geometry_.side());
  const auto width = static_cast<std::size_t>(touched_.hi_i - touched_.lo_i + 1);
  for (int j = touched_.lo_j; j <= touched_.hi_j; ++j)
    row_at(static_cast<std::size_t>(j) * side + static_cast<std::size_t>(touched_.lo_i), width);
}

void ParticleMaps::follow(std::span<const int> parents) {
  if (touched_.lo_i > touched_.hi_i) return;  // nothing mapped yet: all maps equal
  const int n = std::min(particles_, static_cast<int>(parents.size()));
  for (int m = 0; m < n; ++m) {
    const std::int8_t* from = row(maps_.get(), parents[static_cast<std::size_t>(m)]);
    std::int8_t* to = row(scratch_.get(), m);
    each_touched_row(
        [&](std::size_t at, std::size_t width) { std::memcpy(to + at, from + at, width); });
  }
  std::swap(maps_, scratch_);
}

void ParticleMaps::clear() {
  for (auto* base : {maps_.get(), scratch_.get()}) {
    for (int p = 0; p < particles_; ++p) {
      std::int8_t* map = row(base, p);
      each_touched_row([&](std::size_t at, std::size_t width) { std::memset(map + at, 0, width); });
    }
  }
  touched_ = {geometry_.side(), geometry_.side(), -1, -1};
}

void ParticleMaps::copy_to(int particle, OccupancyGrid& grid) const {
  const std::int8_t* from = row(maps_.get(), particle);
  for (int j = touched_.lo_j; j <= touched_.hi_j; ++j) {
    for (int i = touched_.lo_i; i <= touched_.hi_i; ++i) {
      const int k = grid.at(i, j);
      grid.set_log_odds(k, static_cast<float>(from[k]) * kStep);
    }
  }
}

}  // namespace pfnav::mapping
