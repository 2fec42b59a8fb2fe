#pragma once
// A map for each particle (Rao-Blackwellised SLAM: Murphy 1999; Montemerlo et al.'s FastSLAM;
// Grisetti et al.'s GMapping): each particle maps the readings from its own pose, so a wrong
// pose spoils only its own map, and the particles whose maps later disagree with the readings
// lose weight — the map the robot plans on is that of the particle it believes. The maps are
// bytes (log-odds in steps of kStep) over the shared grid's cells, allocated at construction;
// resampling copies only the part of the grid any particle has touched.

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>

#include "pfnav/mapping/occupancy_grid.hpp"
#include "pfnav/mapping/ray_model.hpp"

namespace pfnav::mapping {

class ParticleMaps {
 public:
  // Maps of `geometry`'s cells (it must outlive this) for `particles` particles.
  ParticleMaps(const OccupancyGrid& geometry, int particles);

  int particles() const { return particles_; }
  // > 0 occupied, 0 unknown, < 0 free (OccupancyGrid's thresholds).
  int klass(int particle, int cell) const {
    const int v = row(maps_.get(), particle)[cell];
    return v > kOccupied ? 1 : (v < -kOccupied ? -1 : 0);
  }
  void add_reading(int particle, double x, double y, ray::Direction d, double range_m,
                   const RangerModel& m);
  void add_reading(int particle, double x, double y, double angle, double range_m,
                   const RangerModel& m) {
    add_reading(particle, x, y, ray::Direction::of(angle), range_m, m);
  }
  void add_footprint(int particle, double x, double y, double radius_m);
  void add_contact(int particle, double x, double y);
  void add_target_ray(int particle, double x, double y, double angle, double distance_m);
  // After resampling: particle m's map becomes the map of the particle it was drawn from,
  // parents[m].
  void follow(std::span<const int> parents);
  // Every map unknown again.
  void clear();
  // The grid takes `particle`'s map (its looked-at layer stays). The grid's evidence must come
  // from copy_to alone: when it last took the same particle's map and no resampling or clear()
  // came between, only the cells written since are copied.
  void copy_to(int particle, OccupancyGrid& grid);

  static constexpr float kStep = 0.05f;  // log-odds per byte step

 private:
  using Cells = std::unique_ptr<std::int8_t[], decltype(&std::free)>;
  static constexpr int kClamp = static_cast<int>(OccupancyGrid::kClamp / kStep + 0.5f);
  static constexpr int kOccupied = static_cast<int>(OccupancyGrid::kOccupied / kStep + 0.5f);

  std::int8_t* row(std::int8_t* base, int particle) const {
    return base + static_cast<std::size_t>(particle) * cells_;
  }
  const std::int8_t* row(const std::int8_t* base, int particle) const {
    return base + static_cast<std::size_t>(particle) * cells_;
  }
  void add(int particle, int cell, float delta);  // change() and mark()
  void change(int particle, int cell, float delta);
  void mark(int cell);  // the cell is in the touched and the written box
  // The cells one ray crossed lie in the box of its first and last: only those two are marked.
  struct RayEnds {
    int first = -1, last = -1;
    void add(int cell) {
      if (first < 0) first = cell;
      last = cell;
    }
  };
  void mark(RayEnds ends);
  // row_at(offset, width) for each row of the part any map has touched.
  template <class Row>
  void each_touched_row(Row&& row_at) const;

  const OccupancyGrid& geometry_;
  int particles_;
  std::size_t cells_;
  Cells maps_, scratch_;
  OccupancyGrid::Extent touched_;
  // The cells written since the last copy_to, and what that copy was.
  OccupancyGrid::Extent written_;
  const OccupancyGrid* copied_to_ = nullptr;
  int copied_ = -1;
};

}  // namespace pfnav::mapping
