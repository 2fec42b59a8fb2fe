#pragma once
// The target from a colour region: visible or not, its bearing (from the centroid and the pan
// angle) and its distance from the pixel count by the paper's eq. 1, d = a·p^b + c.

namespace pfnav::perception {

struct PixelDistanceModel {
  double a = 905.5, b = -0.4162, c = -10.96;  // the paper's fit (cm, pixels)
  double distance_cm(double pixels) const;
};

struct TargetPercept {
  bool visible = false;
  double pixels = 0;
  double bearing_rad = 0;  // relative to the body's heading, left positive
  double distance_cm = 0;
};

// A region of `pixels` centred at column `cx` of an image `width` wide, seen by a camera of
// focal length `focal_px` panned by `pan_rad`.
TargetPercept perceive_target(double pixels, double cx, double pan_rad, double focal_px, int width,
                              const PixelDistanceModel& model = {});

}  // namespace pfnav::perception
