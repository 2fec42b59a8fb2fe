#include "pfnav/world/world.hpp"

#include <algorithm>
#include <limits>

namespace pfnav::world {

World::World(std::string name, double width, double height, std::vector<Obstacle> obstacles,
             Target target, Pose start)
    : name_(std::move(name)),
      width_(width),
      height_(height),
      obstacles_(std::move(obstacles)),
      target_(std::move(target)),
      start_(start) {
  const auto add = [&](Vec2 a, Vec2 b, bool wall) {
    edges_.push_back({{a, b},
                      {std::min(a.x, b.x), std::min(a.y, b.y)},
                      {std::max(a.x, b.x), std::max(a.y, b.y)},
                      wall});
  };
  add({0, 0}, {width, 0}, true);
  add({width, 0}, {width, height}, true);
  add({width, height}, {0, height}, true);
  add({0, height}, {0, 0}, true);
  for (const auto& o : obstacles_) {
    for (std::size_t i = 0; i < o.polygon.size(); ++i)
      add(o.polygon[i], o.polygon[(i + 1) % o.polygon.size()], false);
  }
}

RayHit World::cast(Vec2 origin, double angle, double max_range, bool target) const {
  const Vec2 dir = direction(angle);
  const Vec2 end = origin + max_range * dir;
  const Vec2 lo{std::min(origin.x, end.x), std::min(origin.y, end.y)};
  const Vec2 hi{std::max(origin.x, end.x), std::max(origin.y, end.y)};
  RayHit best{max_range, HitKind::kNone};
  for (const auto& e : edges_) {
    if (e.max.x < lo.x || e.min.x > hi.x || e.max.y < lo.y || e.min.y > hi.y) continue;
    const auto t = ray_segment(origin, dir, e.segment);
    if (t && *t < best.distance) best = {*t, e.wall ? HitKind::kWall : HitKind::kObstacle};
  }
  if (target) {
    const auto t = ray_circle(origin, dir, target_.center, target_.radius);
    if (t && *t < best.distance) best = {*t, HitKind::kTarget};
  }
  return best;
}

bool World::blocked(Vec2 a, Vec2 b) const {
  const Vec2 lo{std::min(a.x, b.x), std::min(a.y, b.y)};
  const Vec2 hi{std::max(a.x, b.x), std::max(a.y, b.y)};
  for (const auto& e : edges_) {
    if (e.max.x < lo.x || e.min.x > hi.x || e.max.y < lo.y || e.min.y > hi.y) continue;
    if (segments_intersect({a, b}, e.segment)) return true;
  }
  return false;
}

bool World::disk_collides(Vec2 c, double r, bool target) const {
  if (c.x - r < 0 || c.y - r < 0 || c.x + r > width_ || c.y + r > height_) return true;
  for (const auto& e : edges_) {
    if (e.wall) continue;
    if (e.max.x < c.x - r || e.min.x > c.x + r || e.max.y < c.y - r || e.min.y > c.y + r) continue;
    if (point_segment_distance(c, e.segment) < r) return true;
  }
  if (obstacle_at(c) >= 0) return true;
  return target && norm(c - target_.center) < r + target_.radius;
}

Vec2 World::nearest_point(Vec2 c, bool target) const {
  // The arena's walls, then every edge, then the target's rim.
  Vec2 best{0, c.y};
  double best_d = std::abs(c.x);
  const auto consider = [&](Vec2 p) {
    const double d = norm(p - c);
    if (d < best_d) best_d = d, best = p;
  };
  consider({width_, c.y});
  consider({c.x, 0});
  consider({c.x, height_});
  for (const auto& e : edges_) consider(closest_point(c, e.segment));
  if (target) {
    const Vec2 away = c - target_.center;
    const double d = norm(away);
    if (d > 0) consider(target_.center + (target_.radius / d) * away);
  }
  return best;
}

int World::obstacle_at(Vec2 p) const {
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    if (point_in_polygon(p, obstacles_[i].polygon)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace pfnav::world
