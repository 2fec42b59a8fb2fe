#pragma once
// Where the robot is, on its own map: a particle filter (Probabilistic Robotics ch. 4, 8.3) over
// the pose and the body's constant heading bias per step (the servos' asymmetry: the body
// file's heading_bias_sigma_deg), moved by the odometry of each motion with the body's noise and
// weighed by the IR readings against the ranges the map predicts (the beam model by ray casting,
// §6.3).
// The particles are allocated once; a step allocates nothing.

#include <array>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "pfnav/mapping/particle_maps.hpp"
#include "pfnav/mapping/planner.hpp"

namespace pfnav::mapping {

struct MotionNoiseModel {
  double step_sigma = 0.15;  // a walk's length, relative: only when the odometry has none
  double drift_sigma_m = 0.01;
  double heading_sigma_deg = 3.0;
  double heading_bias_sigma_deg = 0.8;
  double turn_sigma = 0.12;
};

struct Estimate {
  double x = 0, y = 0, heading = 0;
  double spread_m = 0, spread_rad = 0;  // the particles' standard deviations
  int particle = 0;                     // the heaviest particle (whose map is believed)
};

struct Pose {
  double x = 0, y = 0, heading = 0;
};

struct Beam {
  double angle = 0;     // relative to the heading
  double offset_m = 0;  // the sensor from the body's centre along its beam
  double range_m = -1;  // < 0: no reading
};

class Localizer {
 public:
  Localizer(int particles, MotionNoiseModel noise, std::uint64_t seed);

  void reset(double x, double y, double heading);
  // A walk that moved `moved_m` (odometry; when not `measured`, the nominal length, each
  // particle's off by the step noise) in `steps` steps; a turn commanded by `angle`.
  void walk(double moved_m, int steps, bool measured = true);
  void turn(double angle);
  // A fall: the heading is unknown within `sigma` more.
  void scatter_heading(double sigma);
  // Weighs the particles by the readings against the map (each beam's expected range by ray
  // casting) and resamples when the weights have become uneven; true when it resampled
  // (parents() then says which particle each one was drawn from).
  bool weigh(const OccupancyGrid& grid, const std::array<Beam, 3>& beams, const RangerModel& model);
  // The same, each particle against its own map (`geometry`: the cells' layout).
  bool weigh(const ParticleMaps& maps, const OccupancyGrid& geometry,
             const std::array<Beam, 3>& beams, const RangerModel& model);
  // A bump: the body's front (a `radius_m` footprint) touches something. Particles whose map
  // has nothing there become unlikely (it is where the estimate is most wrong).
  bool weigh_contact(const OccupancyGrid& grid, const Planner& planner, double radius_m);
  std::span<const int> parents() const { return parents_; }
  Pose particle(int i) const {
    const auto& p = particles_[static_cast<std::size_t>(i)];
    return {p.x, p.y, p.heading};
  }
  Estimate estimate() const;
  int size() const { return static_cast<int>(particles_.size()); }

 private:
  struct Particle {
    double x, y, heading, bias, weight;
  };
  double gauss() { return normal_(rng_); }
  template <class Klass>
  bool weigh_with(const OccupancyGrid& grid, const std::array<Beam, 3>& beams,
                  const RangerModel& model, Klass&& klass);
  void resample();
  bool normalise(double total);

  MotionNoiseModel noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Particle> particles_, scratch_;
  std::vector<int> parents_;
};

}  // namespace pfnav::mapping
