#include "pfnav/robot/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pfnav::robot {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFoldBack = 0.15;  // m: the peak of the curve
}  // namespace

double sharp_voltage(double x) {
  if (x <= 0) return 0.0;
  const auto curve = [](double r) { return 1.784 * std::pow(r, -0.4215) - 1.11; };
  if (x < kFoldBack) return curve(kFoldBack) * std::pow(x / kFoldBack, 0.92);  // ~1 V at 5 cm
  return std::max(0.0, curve(x));
}

std::uint16_t IrArray::counts(double volts) const {
  const double full = std::ldexp(1.0, p_.adc_bits) - 1;
  return static_cast<std::uint16_t>(std::clamp(std::round(volts / p_.adc_vref * full), 0.0, full));
}

double IrArray::range(const world::World& w, const world::Pose& pose, double mount_deg,
                      bool target_standing) const {
  const double axis = pose.heading + mount_deg * kDeg;
  const world::Vec2 origin{pose.x + p_.mount_offset_m * std::cos(axis),
                           pose.y + p_.mount_offset_m * std::sin(axis)};
  double best = p_.max_range_m;
  for (int k = 0; k < p_.rays; ++k) {
    const double offset = (k - 0.5 * (p_.rays - 1)) * p_.spread_deg * kDeg;
    best = std::min(best, w.cast(origin, axis + offset, p_.max_range_m, target_standing).distance);
  }
  return best;
}

std::array<std::uint16_t, 3> IrArray::read(const world::World& w, const world::Pose& pose,
                                           bool target_standing, double time_s, Rng* rng) {
  if (time_s - last_ < p_.period_s) return held_;
  last_ = time_s;
  const double mounts[3] = {p_.front_deg, p_.left_deg, p_.right_deg};
  for (int s = 0; s < 3; ++s) {
    double v = sharp_voltage(range(w, pose, mounts[s], target_standing));
    if (rng && p_.noise > 0) v *= 1.0 + std::normal_distribution<double>(0.0, p_.noise)(*rng);
    held_[static_cast<std::size_t>(s)] = counts(v);
  }
  return held_;
}

Camera::Camera(const CameraParams& p)
    : p_(p), focal_(0.5 * p.width / std::tan(0.5 * p.fov_deg * kDeg)) {}

// The target is a vertical cylinder: its image spans the columns between the tangents from the
// lens, and the rows between its foot and its top (both clipped to the frame). Columns sampled
// across it are dropped where a wall or an obstacle hides them; segmentation loses
// `edge_loss_px` on each side and adds relative noise.
CameraFrame Camera::capture(const world::World& w, const world::Pose& pose, double pan_rad,
                            bool target_standing, Rng* rng) const {
  CameraFrame frame;
  if (!target_standing) return frame;
  const auto& t = w.target();
  const world::Vec2 lens{pose.x, pose.y};
  const world::Vec2 to = t.center - lens;
  const double d = world::norm(to);
  if (d <= t.radius) return frame;
  const double axis = pose.heading + pan_rad;
  const double bearing = world::wrap_angle(std::atan2(to.y, to.x) - axis);
  const double half = std::asin(t.radius / d);
  const double half_fov = std::atan(0.5 * p_.width / focal_);
  if (std::fabs(bearing) - half >= half_fov) return frame;
  // Image x grows to the right, i.e. with decreasing bearing.
  const auto column = [&](double b) { return 0.5 * p_.width - focal_ * std::tan(b); };
  double visible_left = 1e9, visible_right = -1e9;
  int visible = 0;
  for (int k = 0; k < p_.columns; ++k) {
    const double b = bearing + half - (k + 0.5) * (2 * half / p_.columns);
    if (std::fabs(b) >= half_fov) continue;
    // A point on the target's near surface along that line of sight.
    const double a = axis + b;
    const world::Vec2 dir = world::direction(a);
    const auto hit = world::ray_circle(lens, dir, t.center, t.radius);
    if (!hit) continue;
    if (w.blocked(lens, lens + (*hit - 1e-6) * dir)) continue;
    ++visible;
    const double x = column(b);
    visible_left = std::min(visible_left, x - focal_ * (2 * half / p_.columns) * 0.5);
    visible_right = std::max(visible_right, x + focal_ * (2 * half / p_.columns) * 0.5);
  }
  if (visible == 0) return frame;
  const double x0 = std::max(0.0, visible_left), x1 = std::min<double>(p_.width, visible_right);
  const double top = std::min(0.5 * p_.height, focal_ * (t.height - p_.height_m) / d);
  const double bottom = std::max(-0.5 * p_.height, focal_ * (0.0 - p_.height_m) / d);
  const double wpx = std::max(0.0, x1 - x0 - 2 * p_.edge_loss_px * 0.5);
  const double hpx = std::max(0.0, top - bottom - 2 * p_.edge_loss_px * 0.5);
  double pixels = wpx * hpx;
  if (rng) {
    if (p_.segmentation_sigma > 0)
      pixels *= 1.0 + std::normal_distribution<double>(0.0, p_.segmentation_sigma)(*rng);
    const double miss = p_.miss_probability * std::min(2.0, d / 1.3);
    if (miss > 0 && std::uniform_real_distribution<double>(0.0, 1.0)(*rng) < miss) return frame;
  }
  pixels = std::round(pixels);
  if (pixels < p_.min_pixels) return frame;
  Region& r = frame.regions[0];
  frame.count = 1;
  r.color = 1;
  r.pixels = static_cast<std::uint16_t>(std::min(pixels, 65535.0));
  r.cx = 0.5 * (x0 + x1);
  r.cy = 0.5 * p_.height - 0.5 * (top + bottom);
  const auto byte = [](double v) {
    return static_cast<std::uint8_t>(std::clamp(std::floor(v), 0.0, 255.0));
  };
  r.min_x = byte(x0);
  r.max_x = byte(std::max(x0, x1 - 1));
  r.min_y = byte(0.5 * p_.height - top);
  r.max_y = byte(std::max(0.5 * p_.height - top, 0.5 * p_.height - bottom - 1));
  return frame;
}

}  // namespace pfnav::robot
