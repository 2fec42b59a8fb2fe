#include "pfnav/robot/body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pfnav::robot {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSubstep = 0.005;  // m: collision checks along a step
}  // namespace

Body::Body(BodyParams params, const world::World& world, std::uint64_t seed)
    : p_(std::move(params)),
      world_(world),
      seed_(seed),
      rng_(seed),
      ir_(p_.ir),
      camera_(p_.camera),
      pose_(world.start()) {
  heading_bias_ = gauss(p_.noise.heading_bias_sigma_deg) * kDeg;
}

void Body::reset() {
  rng_ = Rng(seed_);
  ir_ = IrArray(p_.ir);
  camera_ = Camera(p_.camera);
  pose_ = world_.start();
  pan_ = time_ = 0;
  collisions_ = falls_ = 0;
  fallen_ = just_turned_ = false;
  target_standing_ = true;
  heading_bias_ = gauss(p_.noise.heading_bias_sigma_deg) * kDeg;
}

double Body::gauss(double sigma) {
  return sigma > 0 ? std::normal_distribution<double>(0.0, sigma)(rng_) : 0.0;
}

bool Body::chance(double p) {
  return p > 0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

Outcome Body::execute(const Command& c) {
  Outcome o;
  if (fallen_ && c.motion != Motion::kGetUp) {
    o.refused = true;
    return o;
  }
  const auto& m = p_.motion;
  switch (c.motion) {
    case Motion::kWalkShort:
      o = walk(m.walk_short_m, false);
      break;
    case Motion::kWalkMedium:
      o = walk(m.walk_medium_m, false);
      break;
    case Motion::kWalkLong:
      o = walk(m.walk_long_m, true);
      break;
    case Motion::kTurnLeft:
    case Motion::kTurnRight: {
      const double a = std::fabs(c.angle_deg) * kDeg * (c.motion == Motion::kTurnLeft ? 1 : -1);
      o = turn(a, std::fabs(c.angle_deg) / m.turn_deg_per_s);
      break;
    }
    case Motion::kTurnAround:
      o = turn(std::numbers::pi, m.turn_around_s);
      break;
    case Motion::kPanCamera: {
      const double limit = p_.camera.pan_limit_deg * kDeg;
      const double goal = std::clamp(c.angle_deg * kDeg, -limit, limit);
      o.duration_s = std::fabs(goal - pan_) / (m.pan_deg_per_s * kDeg);
      pan_ = goal;
      break;
    }
    case Motion::kKnockDown: {
      o.duration_s = m.knock_down_s;
      const world::Vec2 to = world_.target().center - world::Vec2{pose_.x, pose_.y};
      const double gap = world::norm(to) - p_.footprint_radius_m - world_.target().radius;
      const double bearing = world::wrap_angle(std::atan2(to.y, to.x) - pose_.heading);
      if (target_standing_ && gap <= m.knock_reach_m && std::fabs(bearing) < 35 * kDeg) {
        target_standing_ = false;
        o.knocked_down = true;
      }
      just_turned_ = false;
      break;
    }
    case Motion::kGetUp:
      o.duration_s = fallen_ ? m.get_up_s : 0.0;
      if (fallen_)
        pose_.heading =
            world::wrap_angle(pose_.heading + gauss(p_.noise.get_up_heading_sigma_deg) * kDeg);
      fallen_ = false;
      break;
  }
  time_ += o.duration_s;
  if (o.bumped) ++collisions_;
  if (o.fell) ++falls_;
  return o;
}

// A walk is whole steps; each step's length, drift and heading are noisy, it may slip, fall or
// bump into something (then the walk stops there).
Outcome Body::walk(double distance, bool long_walk) {
  Outcome o;
  const auto& n = p_.noise;
  const int steps = std::max(1, static_cast<int>(std::lround(distance / p_.motion.step_m)));
  const double nominal = distance / steps;
  for (int s = 0; s < steps; ++s) {
    ++o.steps;
    o.duration_s += p_.motion.step_s;
    pose_.heading =
        world::wrap_angle(pose_.heading + gauss(n.heading_sigma_deg) * kDeg + heading_bias_);
    double length = nominal * (1.0 + gauss(n.step_sigma));
    if (chance(n.slip_probability)) {
      o.slipped = true;
      length *=
          1.0 - std::uniform_real_distribution<double>(n.slip_loss_min, n.slip_loss_max)(rng_);
    }
    const double drift = gauss(n.drift_sigma_m);
    const world::Vec2 forward = world::direction(pose_.heading);
    const world::Vec2 side{-forward.y, forward.x};
    const world::Vec2 from{pose_.x, pose_.y};
    const world::Vec2 delta = length * forward + drift * side;
    const int substeps = std::max(1, static_cast<int>(std::ceil(world::norm(delta) / kSubstep)));
    world::Vec2 at = from;
    for (int k = 1; k <= substeps; ++k) {
      const world::Vec2 next = from + (static_cast<double>(k) / substeps) * delta;
      if (world_.disk_collides(next, p_.footprint_radius_m, target_standing_)) {
        o.bumped = true;
        break;
      }
      at = next;
    }
    o.moved_m += world::norm(at - from);
    pose_.x = at.x;
    pose_.y = at.y;
    double hazard = n.fall_per_step * (long_walk ? n.fall_long_walk_factor : 1.0) *
                    (just_turned_ && s == 0 ? n.fall_after_turn_factor : 1.0);
    if (o.bumped) hazard = std::max(hazard, n.fall_on_bump);
    if (chance(hazard)) {
      o.fell = fallen_ = true;
      break;
    }
    if (o.bumped) break;
  }
  just_turned_ = false;
  return o;
}

Outcome Body::turn(double angle_rad, double duration_s) {
  Outcome o;
  o.duration_s = duration_s;
  pose_.heading = world::wrap_angle(pose_.heading + angle_rad * (1.0 + gauss(p_.noise.turn_sigma)));
  just_turned_ = true;
  return o;
}

SensorFrame Body::sense() {
  SensorFrame f;
  f.time_s = time_;
  f.pan_deg = pan_ / kDeg;
  f.fallen = fallen_;
  if (fallen_) return f;  // lying down: nothing sensible to report
  f.ir_adc = ir_.read(world_, pose_, target_standing_, time_, &rng_);
  f.camera = camera_.capture(world_, pose_, pan_, target_standing_, &rng_);
  return f;
}

}  // namespace pfnav::robot
