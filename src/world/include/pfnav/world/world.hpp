#pragma once
// The arena the robot walks in: closed walls, static obstacles (polygons), the target and the
// start pose, with the queries the simulated sensors and body need. Immutable once built; what
// changes in a run (the robot, a knocked-down target) lives in the simulation.

#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/world/geometry.hpp"

namespace pfnav::world {

struct Pose {
  double x = 0, y = 0, heading = 0;  // metres, radians (0 = +x, counter-clockwise)
};

struct Obstacle {
  std::vector<Vec2> polygon;  // counter-clockwise
  std::string kind;           // "box", "polygon", "map"
  SourcePosition position;    // where the world file defines it
};

struct Target {
  Vec2 center;
  double radius = 0.026, height = 0.29;  // a standing cylinder, metres
  std::string color = "red";
};

enum class HitKind { kNone, kWall, kObstacle, kTarget };

struct RayHit {
  double distance;  // max_range when nothing is hit
  HitKind kind;
};

class World {
 public:
  World(std::string name, double width, double height, std::vector<Obstacle> obstacles,
        Target target, Pose start);

  const std::string& name() const { return name_; }
  double width() const { return width_; }
  double height() const { return height_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const Target& target() const { return target_; }
  const Pose& start() const { return start_; }

  // The first wall, obstacle or (with `target`) standing target along the ray.
  RayHit cast(Vec2 origin, double angle, double max_range, bool target = true) const;
  // Whether the open segment a–b crosses a wall or an obstacle (not the target).
  bool blocked(Vec2 a, Vec2 b) const;
  // Whether a disk of radius r at c overlaps a wall or an obstacle (and, with `target`, the
  // target).
  bool disk_collides(Vec2 c, double r, bool target) const;
  // The point of a wall, an obstacle or (with `target`) the standing target nearest c: where a
  // body at c touched what it bumped into.
  Vec2 nearest_point(Vec2 c, bool target) const;
  // Index of the obstacle containing p, or -1.
  int obstacle_at(Vec2 p) const;

 private:
  struct Edge {
    Segment segment;
    Vec2 min, max;  // bounding box, for a cheap rejection
    bool wall;
  };
  std::string name_;
  double width_, height_;
  std::vector<Obstacle> obstacles_;
  Target target_;
  Pose start_;
  std::vector<Edge> edges_;
};

// World files (YAML, see docs/worlds.md) and ROS map_server maps they may refer to. Problems
// are InputErrors naming the file, line and field; `clearance` is the robot's radius for the
// checks that the start is free and the target reachable.
World read_world_file(const std::string& path, double clearance = 0.10);
World read_world(const std::string& yaml_text, const std::string& file, double clearance = 0.10);

// The shipped worlds by name (worlds/NAME.yaml under the source or install tree), or a path.
std::string resolve_world(const std::string& name_or_path);
// The file of a shipped world by its plain name (letters, digits, '-', '_': never a path), in
// ./worlds or the source tree's worlds/; empty when there is none.
std::string shipped_world(const std::string& name);

}  // namespace pfnav::world
