#pragma once
// Plane geometry for the arena: points, segments, rays against segments and circles. Metres,
// radians, counter-clockwise angles from the +x axis.

#include <cmath>
#include <optional>
#include <vector>

namespace pfnav::world {

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double k, Vec2 a) {
  return {k * a.x, k * a.y};
}
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a) {
  return std::sqrt(dot(a, a));
}
inline Vec2 direction(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

struct Segment {
  Vec2 a, b;
};

// Distance along the ray origin + t·dir (dir of unit length) to the segment, if it is hit at
// t >= 0 (touching counts; a segment along the ray is not a hit).
std::optional<double> ray_segment(Vec2 origin, Vec2 dir, const Segment& s);
// Distance along the ray to the circle's boundary from outside (or 0 from inside).
std::optional<double> ray_circle(Vec2 origin, Vec2 dir, Vec2 center, double radius);
double point_segment_distance(Vec2 p, const Segment& s);
// The point of the segment nearest p.
Vec2 closest_point(Vec2 p, const Segment& s);
// Even-odd rule; points on the boundary may go either way.
bool point_in_polygon(Vec2 p, const std::vector<Vec2>& polygon);
// Signed area: positive when counter-clockwise.
double polygon_area(const std::vector<Vec2>& polygon);
bool segments_intersect(const Segment& s, const Segment& t);

// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

}  // namespace pfnav::world
