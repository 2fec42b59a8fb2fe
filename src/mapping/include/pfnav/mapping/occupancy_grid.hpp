#pragma once
// A log-odds occupancy grid (Moravec & Elfes; Thrun, Burgard & Fox, Probabilistic Robotics §9.2)
// in the robot's own frame (the start at the centre, heading 0 along +x): the robot does not
// know the world file, so the grid's extent is the mission's, allocated once. Every IR reading,
// every camera frame and every bump updates it; nothing allocates after construction.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pfnav::mapping {

struct GridSpec {
  double cell_m = 0.04;
  double extent_m = 8.0;  // side of the square the grid covers, centred on the start
};

// The Sharp ranger as the body simulates it (inverse sensor model, §9.2): readings from
// `min_m` to `max_m` place an obstacle at the reading and free space before it; a reading at
// or beyond `max_m` is "nothing within": it only clears free space up to `clear_m`. Below
// `min_m` the Sharp's curve folds back (a very close object reads far): a far reading says
// nothing about the first `min_m` of the beam unless the body covers it (`blind_m`, the sensor
// to the body's edge, is inside the footprint, free anyway).
struct RangerModel {
  double min_m = 0.20, max_m = 1.30, clear_m = 1.0;
  double blind_m = 0.16;      // sensor to the body's edge along the beam
  double hit_log_odds = 0.9;  // evidence of one reading for the cell it ends in
  double free_log_odds = -0.4;
  double hit_depth_m = 0.04;  // how far behind the reading the cell counts as hit
};

class OccupancyGrid {
 public:
  explicit OccupancyGrid(GridSpec spec);

  int side() const { return side_; }
  double cell_m() const { return cell_; }
  // Half the grid's side: cell (0, 0) has its corner at (-half_extent, -half_extent).
  double half_extent() const { return half_; }
  // The cell of a point (robot frame), or -1 outside the grid. Inline: every ray step calls it.
  int index(double x, double y) const {
    const double fi = std::floor((x + half_) * per_cell_), fj = std::floor((y + half_) * per_cell_);
    if (!(fi >= 0 && fj >= 0 && fi < side_ && fj < side_)) return -1;
    return at(static_cast<int>(fi), static_cast<int>(fj));
  }
  int at(int i, int j) const { return j * side_ + i; }
  double x_of(int i) const { return (i + 0.5) * cell_ - half_; }
  double y_of(int j) const { return (j + 0.5) * cell_ - half_; }
  int column(int cell) const { return cell % side_; }
  int row(int cell) const { return cell / side_; }
  std::size_t cells() const { return log_odds_.size(); }

  float log_odds(int cell) const { return log_odds_[static_cast<std::size_t>(cell)]; }
  bool occupied(int cell) const { return log_odds(cell) > kOccupied; }
  bool free(int cell) const { return log_odds(cell) < kFree; }
  bool known(int cell) const { return occupied(cell) || free(cell); }
  // Some reading has said something about it (known or not yet sure).
  bool observed(int cell) const { return log_odds(cell) != 0; }
  // Whether the camera has looked at the cell's floor without seeing the target there, in two
  // frames at least (a frame misses a far target now and then: the body file's
  // miss_probability).
  bool looked(int cell) const { return looked_[static_cast<std::size_t>(cell)] >= kLooks; }
  // Forget what the camera searched (a second search of an arena where it found nothing).
  void forget_looks();
  // Forget everything: unknown and unsearched again.
  void clear();
  // Changes of a cell's class (free, unknown, occupied) since the last take_changes(), and
  // whether any was into or out of occupied (the costmap recomputes only then).
  struct Changes {
    bool any = false, obstacles = false;
  };
  Changes take_changes();
  // The columns and rows that have ever held evidence (inclusive; empty when lo > hi): the
  // rest of the grid is unknown and empty, and the costmap need not look there.
  struct Extent {
    int lo_i, lo_j, hi_i, hi_j;
  };
  Extent touched() const { return touched_; }

  // One IR reading of `range_m` from a sensor at (x, y) looking along `angle`.
  void add_reading(double x, double y, double angle, double range_m, const RangerModel& m);
  // The body stands here: its footprint is free.
  void add_footprint(double x, double y, double radius_m);
  // A bump: something at this point the beams did not see.
  void add_contact(double x, double y);
  // A camera frame from (x, y) looking along `angle` with half its field `half_fov`: the floor
  // it saw up to `range_m` (stopping at known obstacles) has no target; with `target_at`,
  // the ray to the target is free up to it.
  void add_view(double x, double y, double angle, double half_fov, double range_m);
  void add_target_ray(double x, double y, double angle, double distance_m);
  // What a camera frame from there would add: the floor in view (as add_view traces it) not
  // yet looked at, in cells per ray (a cell seen by several rays counts for each).
  double unlooked_in_view(double x, double y, double angle, double half_fov, double range_m) const;
  // Everything set from a truth (the oracle map): each cell occupied or free as `occupied`
  // says, none looked at yet (the target is for the camera to find).
  template <class Occupied>
  void set_all(Occupied&& occupied_at) {
    for (int j = 0; j < side_; ++j)
      for (int i = 0; i < side_; ++i)
        log_odds_[static_cast<std::size_t>(at(i, j))] =
            occupied_at(x_of(i), y_of(j)) ? kClamp : -kClamp;
    std::fill(looked_.begin(), looked_.end(), std::uint8_t{0});
    touched_ = {0, 0, side_ - 1, side_ - 1};
    changes_ = {true, true};
  }

  // The evidence of every cell of `box` replaced by value_at(cell), in one pass (a particle's
  // whole map copied in after each frame).
  template <class ValueAt>
  void assign(Extent box, ValueAt&& value_at) {
    if (box.lo_i > box.hi_i || box.lo_j > box.hi_j) return;
    touched_ = {std::min(touched_.lo_i, box.lo_i), std::min(touched_.lo_j, box.lo_j),
                std::max(touched_.hi_i, box.hi_i), std::max(touched_.hi_j, box.hi_j)};
    Changes changes;
    for (int j = box.lo_j; j <= box.hi_j; ++j) {
      for (int i = box.lo_i; i <= box.hi_i; ++i) {
        const int cell = at(i, j);
        auto& l = log_odds_[static_cast<std::size_t>(cell)];
        const float value = std::clamp(static_cast<float>(value_at(cell)), -kClamp, kClamp);
        note(changes, l, value);
        l = value;
      }
    }
    note(changes_, changes);
  }

  static constexpr float kOccupied = 0.6f, kFree = -0.6f, kClamp = 4.0f;
  // A sighting's ray to the target: free floor, though less sure than a footprint.
  static constexpr float kTargetRayLogOdds = -kClamp / 4;
  static constexpr std::uint8_t kLooks = 2;

 private:
  // Free, unknown, occupied: only a change of class changes a plan.
  static int klass(float v) { return v > kOccupied ? 1 : (v < kFree ? -1 : 0); }
  static void note(Changes& c, float from, float to) {
    c.any |= klass(from) != klass(to);
    c.obstacles |= (from > kOccupied) != (to > kOccupied);
  }
  static void note(Changes& c, Changes more) {
    c.any |= more.any;
    c.obstacles |= more.obstacles;
  }
  void add(int cell, float delta) {
    if (cell < 0) return;
    store(cell, std::clamp(log_odds(cell) + delta, -kClamp, kClamp));
  }
  void store(int cell, float value) {
    auto& l = log_odds_[static_cast<std::size_t>(cell)];
    const int i = column(cell), j = row(cell);
    touched_ = {std::min(touched_.lo_i, i), std::min(touched_.lo_j, j), std::max(touched_.hi_i, i),
                std::max(touched_.hi_j, j)};
    note(changes_, l, value);
    l = value;
  }

  double cell_, half_, per_cell_;
  int side_;
  Extent touched_;
  std::vector<float> log_odds_;
  std::vector<std::uint8_t> looked_;
  std::vector<std::uint32_t> seen_in_frame_;  // the camera frame that last counted the cell
  std::uint32_t frame_ = 0;
  Changes changes_{true, true};
};

}  // namespace pfnav::mapping
