#pragma once
// An object's edge between two readings of one IR beam. A turn sweeps the front beam in 10°
// pieces and a walk carries the side beams along in 5 cm steps; when one reading of such a pair
// is much nearer than the other, what it hit ends somewhere between the two rays — where no beam
// looked, and where the body, 20 cm wide, may still walk into its corner. Fixed capacity:
// nothing here allocates.

#include <array>

namespace pfnav::navigation {

// One reading placed in the dead-reckoned frame: from its sensor at (x, y) along `angle`,
// something at `range_m`.
struct BeamReading {
  double x = 0, y = 0, angle = 0, range_m = 0;  // m, m, rad, m
};

struct EdgeRule {
  double max_turn_rad = 0.27;  // neighbours: at most this far apart in angle (15°: a turn piece)
  double max_shift_m = 0.07;   // and their sensors at most this far apart (a step)
  double jump_m = 0.10;        // an edge: the ranges differ by more than this
  double max_range_m = 0.90;   // and the nearer one is a hit (farther readings are too noisy)
  double spacing_m = 0.02;     // points about this far apart along the gap
  // How much of the gap, from the nearer ray, gets points: all of it closes the gaps between
  // obstacles in clutter (docs/supervisor.md measures it).
  double fill = 0.5;
};

struct EdgePoints {
  static constexpr int kCapacity = 16;
  struct Point {
    double x = 0, y = 0;
  };
  std::array<Point, kCapacity> points{};
  int count = 0;
};

// Two readings taken one after the other by one beam look at neighbouring places.
bool neighbours(const BeamReading& a, const BeamReading& b, const EdgeRule& rule = {});

// When a and b are neighbours and one is a hit much nearer than the other: points along the gap
// between the two rays at the nearer range, from beside the nearer ray over `fill` of the way
// to the further one (never on it), where the nearer object's edge must be. Otherwise none.
EdgePoints edge_points(const BeamReading& a, const BeamReading& b, const EdgeRule& rule = {});

}  // namespace pfnav::navigation
