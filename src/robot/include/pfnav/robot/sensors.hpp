#pragma once
// The robot's senses, as their hardware reports them: three Sharp GP2Y0A02YK0F IR rangers read
// by a 10-bit ADC (raw counts, held between measurements), and a HaViMo2-like colour camera on a
// pan servo that reports regions (colour, pixel count, centroid, bounding box).

#include <array>
#include <cstdint>
#include <random>

#include "pfnav/robot/body_params.hpp"
#include "pfnav/robot_api/frames.hpp"
#include "pfnav/world/world.hpp"

namespace pfnav::robot {

using Rng = std::mt19937_64;

// The Sharp curve V(x) (x in metres; Webots' fit 1.784·x^−0.4215 − 1.11 from 15 cm on, and
// the fold-back below: a very close object reads like a far one).
double sharp_voltage(double range_m);

class IrArray {
 public:
  explicit IrArray(const IrParams& p) : p_(p) {}
  // Front, left, right ADC counts at `time_s`: a new measurement every period, else the last.
  std::array<std::uint16_t, 3> read(const world::World& w, const world::Pose& pose,
                                    bool target_standing, double time_s, Rng* rng);
  // The noise-free count for a range (what calibration tables are made of).
  std::uint16_t counts(double volts) const;
  // The shortest of the beam's rays from one sensor.
  double range(const world::World& w, const world::Pose& pose, double mount_deg,
               bool target_standing) const;

 private:
  IrParams p_;
  std::array<std::uint16_t, 3> held_{};
  double last_ = -1e9;
};

class Camera {
 public:
  explicit Camera(const CameraParams& p);
  CameraFrame capture(const world::World& w, const world::Pose& pose, double pan_rad,
                      bool target_standing, Rng* rng) const;
  double focal_px() const { return focal_; }
  const CameraParams& params() const { return p_; }

 private:
  CameraParams p_;
  double focal_;
};

}  // namespace pfnav::robot
