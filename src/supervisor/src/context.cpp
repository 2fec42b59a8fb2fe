#include "pfnav/supervisor/context.hpp"

#include <cmath>
#include <numbers>

#include "pfnav/perception/vision.hpp"

namespace pfnav::supervisor {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

bool LoopDetector::visit(double x, double y, int limit) {
  const auto cell = [](double v) {
    const int c = static_cast<int>(std::floor(v / kCell)) + kSide / 2;
    return std::clamp(c, 0, kSide - 1);
  };
  auto& n = counts_[static_cast<std::size_t>(cell(y) * kSide + cell(x))];
  if (++n < limit) return false;
  n = 0;
  return true;
}

void Context::perceive(const robot::SensorFrame& f) {
  vars[Var::kTime] = f.time_s;
  vars[Var::kFront] = ir.range(f.ir_adc[0]).cm;
  vars[Var::kLeft] = ir.range(f.ir_adc[1]).cm;
  vars[Var::kRight] = ir.range(f.ir_adc[2]).cm;
  vars[Var::kFallen] = f.fallen ? 1.0 : 0.0;
  vars[Var::kLinkOk] = robot.link_ok() ? 1.0 : 0.0;
  pan_deg = f.pan_deg;
  const robot::Region* best = nullptr;
  for (int i = 0; i < f.camera.count; ++i) {
    const auto& r = f.camera.regions[static_cast<std::size_t>(i)];
    if (r.color == 1 && (!best || r.pixels > best->pixels)) best = &r;
  }
  const auto t = best ? perception::perceive_target(best->pixels, best->cx, f.pan_deg * kDeg,
                                                    focal_px, camera.width)
                      : perception::TargetPercept{};
  vars[Var::kTargetVisible] = t.visible ? 1.0 : 0.0;
  vars[Var::kTargetPixels] = t.pixels;
  if (t.visible) {
    target_seen = true;
    target_bearing_deg = t.bearing_rad / kDeg;
    target_distance_cm = t.distance_cm;
    vars[Var::kTargetBearing] = target_bearing_deg;
    vars[Var::kTargetDistance] = target_distance_cm;
  }
}

robot::Outcome Context::command(const robot::Command& c) {
  const auto o = robot.execute(c);
  if (!o.refused && c.motion != robot::Motion::kPanCamera) ++stats.motions;
  if (o.bumped) ++stats.bumps;
  if (o.fell) ++stats.falls;
  // Dead reckoning: what was asked for, not what happened.
  switch (c.motion) {
    case robot::Motion::kTurnLeft:
      heading += std::fabs(c.angle_deg) * kDeg;
      break;
    case robot::Motion::kTurnRight:
      heading -= std::fabs(c.angle_deg) * kDeg;
      break;
    case robot::Motion::kTurnAround:
      heading += std::numbers::pi;
      break;
    default:
      if (o.moved_m > 0) {  // the robot reports how far its steps went (odometry)
        x += o.moved_m * std::cos(heading);
        y += o.moved_m * std::sin(heading);
      }
  }
  perceive(robot.sense());
  return o;
}

void Context::look() {
  perceive(robot.sense());
}

}  // namespace pfnav::supervisor
