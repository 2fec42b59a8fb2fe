#pragma once
// What the three IR beams saw during the last few motions, kept as points in the dead-reckoned
// frame. The beams are 90° apart and narrow: an obstacle's corner between them is invisible at
// the moment the robot walks into it, but it was usually seen a moment earlier by a side beam
// passing along its face, or by the front beam before a turn. Checking a walk's swept corridor
// against these points avoids most such collisions. Points expire after a number of motions,
// because dead reckoning drifts. Fixed capacity: recording and querying allocate nothing.

#include <array>
#include <cstddef>

namespace pfnav::navigation {

struct Pose2 {
  double x = 0, y = 0, heading = 0;  // m, m, rad
};

// How far a disk can walk straight ahead before one of the remembered points comes within its
// radius plus the lateral margin, and on which side that point lies.
struct Clearance {
  double travel_m;  // unbounded (the horizon) when nothing is in the corridor
  int side;         // +1: the limiting point is on the left, -1: right, 0: none
};

struct Disk {
  double x = 0, y = 0, radius = -1;  // a negative radius contains nothing
};

class ObstacleMemory {
 public:
  static constexpr std::size_t kCapacity = 512;

  // `max_age`: a point recorded at motion count s is forgotten at count s + max_age; 0 keeps
  // nothing.
  explicit ObstacleMemory(int max_age) : max_age_(max_age) {}

  void record(double x, double y, int motion_count);  // nothing when max_age is 0
  void clear() { size_ = 0; }
  std::size_t size() const { return size_; }

  // Points within `ignore` (the goal, which the front beam sees too) are not obstacles.
  Clearance clearance(const Pose2& from, double radius_m, double lateral_margin_m, double horizon_m,
                      int motion_count, Disk ignore = {}) const;

 private:
  struct Point {
    double x, y;
    int stamp;
  };
  std::array<Point, kCapacity> points_{};
  std::size_t size_ = 0, next_ = 0;
  int max_age_;
};

}  // namespace pfnav::navigation
