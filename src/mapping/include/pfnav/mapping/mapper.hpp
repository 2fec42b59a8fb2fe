#pragma once
// The robot's map and its place on it, kept together (scan-to-map SLAM with one map): each
// motion moves the localizer's particles, each frame weighs them against the map and then adds
// the frame to the map from the estimated pose. With a given map (the oracle) the map stays as
// given and only the pose is estimated. Built once at a mission's start; nothing allocates after.

#include <array>
#include <cstdint>

#include "pfnav/mapping/localizer.hpp"
#include "pfnav/mapping/occupancy_grid.hpp"
#include "pfnav/mapping/planner.hpp"

namespace pfnav::mapping {

struct MapSpec {
  GridSpec grid;
  CostSpec cost;
  RangerModel ranger;
  int particles = 150;
  // A map per particle (Rao-Blackwellised; ParticleMaps) rather than one map for all.
  bool particle_maps = true;
  double view_range_m = 1.5;  // how far the camera is trusted to find the target
};

class Mapper {
 public:
  Mapper(const MapSpec& spec, const MotionNoiseModel& noise, std::uint64_t seed);

  // The start: the pose is (0, 0, 0) in the map's frame, the footprint free.
  void start(double footprint_radius_m);
  // `measured`: the distance is the robot's odometry; otherwise the walk's nominal length
  // (the body's step noise applies).
  void walked(double moved_m, int steps, bool measured = true);
  void turned(double angle);
  void fell();
  // A frame's three readings (the localizer weighs them, then the map takes them).
  void sensed(const std::array<Beam, 3>& beams);
  // A camera frame: the floor in view has no target (or the ray to it is free).
  void viewed(double pan_rad, double half_fov, bool target_seen, double bearing_rad,
              double distance_m);
  void bumped();
  // Search the arena again: what the camera searched and the goals given up are forgotten, and
  // a map of its own too (it says the target is nowhere: it is likely wrong; it is rebuilt
  // from here). A given map stays.
  void search_again(bool rebuild_map);
  // The map is given: it no longer learns from the readings.
  template <class Occupied>
  void set_truth(Occupied&& occupied_at) {
    grid_.set_all(occupied_at);
    oracle_ = true;
    refresh();
  }

  Estimate pose() const { return pose_; }
  const OccupancyGrid& grid() const { return grid_; }
  // The planner, its costmap brought up to date with the map first (recomputed only when the
  // map changed since, and only when asked: most frames change the map, few plans are made).
  Planner& planner() const {
    if (stale_) {
      planner_.update_costmap();
      stale_ = false;
    }
    return planner_;
  }
  const MapSpec& spec() const { return spec_; }
  bool oracle() const { return oracle_; }
  // Cells whose class changed (free, unknown, occupied) since the run began: the log's count.
  long updates() const { return updates_; }

 private:
  void refresh();
  // The estimate from the particles and, with maps of their own, the believed particle's map
  // as the grid.
  void believe();
  bool own_maps() const;
  bool mapped(const Beam& b) const;
  template <class Each>
  void each_particle(Each&& each);

  MapSpec spec_;
  OccupancyGrid grid_;
  mutable Planner planner_;
  mutable bool stale_ = true;
  Localizer localizer_;
  ParticleMaps maps_;
  Estimate pose_;
  double radius_ = 0.10;
  bool oracle_ = false, moved_ = true;
  long updates_ = 0;
};

}  // namespace pfnav::mapping
