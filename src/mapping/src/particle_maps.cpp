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
      touched_{geometry.side(), geometry.side(), -1, -1},
      written_(touched_) {}

void ParticleMaps::change(int particle, int cell, float delta) {
  auto& v = row(maps_.get(), particle)[cell];
  const float q = delta / kStep;  // rounded half away from zero, as lround (not a libm call)
  const int steps = static_cast<int>(q + (q >= 0 ? 0.5f : -0.5f));
  v = static_cast<std::int8_t>(std::clamp(v + steps, -kClamp, kClamp));
}

void ParticleMaps::mark(int cell) {
  const int i = geometry_.column(cell), j = geometry_.row(cell);
  const auto grow = [i, j](OccupancyGrid::Extent& e) {
    e = {std::min(e.lo_i, i), std::min(e.lo_j, j), std::max(e.hi_i, i), std::max(e.hi_j, j)};
  };
  grow(touched_);
  grow(written_);
}

void ParticleMaps::mark(RayEnds ends) {
  if (ends.first < 0) return;
  mark(ends.first);
  mark(ends.last);
}

void ParticleMaps::add(int particle, int cell, float delta) {
  change(particle, cell, delta);
  mark(cell);
}

void ParticleMaps::add_reading(int particle, double x, double y, ray::Direction d, double range_m,
                               const RangerModel& m) {
  RayEnds ends;
  ray::reading(geometry_, x, y, d, range_m, m, [&](int k, float delta) {
    change(particle, k, delta);
    ends.add(k);
  });
  mark(ends);
}

void ParticleMaps::add_footprint(int particle, double x, double y, double radius_m) {
  std::int8_t* map = row(maps_.get(), particle);
  const int n = ray::disk(geometry_, x, y, radius_m, [&](int k) {
    if (map[k] > -kClamp) change(particle, k, -OccupancyGrid::kClamp);
  });
  // The disk's square, clipped to the grid, in the boxes (two corners mark it).
  const int centre = geometry_.index(x, y), last = geometry_.side() - 1;
  if (centre < 0) return;
  const int i = geometry_.column(centre), j = geometry_.row(centre);
  mark(geometry_.at(std::max(0, i - n), std::max(0, j - n)));
  mark(geometry_.at(std::min(last, i + n), std::min(last, j + n)));
}

void ParticleMaps::add_contact(int particle, double x, double y) {
  const int k = geometry_.index(x, y);
  if (k >= 0) add(particle, k, OccupancyGrid::kClamp);
}

void ParticleMaps::add_target_ray(int particle, double x, double y, double angle,
                                  double distance_m) {
  RayEnds ends;
  ray::trace(geometry_, x, y, angle, 0, distance_m - 2 * geometry_.cell_m(), [&](int k) {
    change(particle, k, OccupancyGrid::kTargetRayLogOdds);
    ends.add(k);
    return true;
  });
  mark(ends);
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
  copied_ = -1;  // every map may have changed
}

void ParticleMaps::clear() {
  for (auto* base : {maps_.get(), scratch_.get()}) {
    for (int p = 0; p < particles_; ++p) {
      std::int8_t* map = row(base, p);
      each_touched_row([&](std::size_t at, std::size_t width) { std::memset(map + at, 0, width); });
    }
  }
  touched_ = {geometry_.side(), geometry_.side(), -1, -1};
  written_ = touched_;
  copied_ = -1;
}

void ParticleMaps::copy_to(int particle, OccupancyGrid& grid) {
  const std::int8_t* from = row(maps_.get(), particle);
  const bool again = copied_ == particle && copied_to_ == &grid;
  grid.assign(again ? written_ : touched_,
              [from](int k) { return static_cast<float>(from[k]) * kStep; });
  copied_ = particle;
  copied_to_ = &grid;
  written_ = {geometry_.side(), geometry_.side(), -1, -1};
}

}  // namespace pfnav::mapping
