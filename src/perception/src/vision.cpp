#include "pfnav/perception/vision.hpp"

#include <cmath>

namespace pfnav::perception {

double PixelDistanceModel::distance_cm(double pixels) const {
  return a * std::pow(pixels, b) + c;
}

TargetPercept perceive_target(double pixels, double cx, double pan_rad, double focal_px, int width,
                              const PixelDistanceModel& model) {
  TargetPercept p;
  if (!(pixels > 0)) return p;
  p.visible = true;
  p.pixels = pixels;
  p.bearing_rad = pan_rad + std::atan((0.5 * width - cx) / focal_px);
  p.distance_cm = model.distance_cm(pixels);
  return p;
}

}  // namespace pfnav::perception
