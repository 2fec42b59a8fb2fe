// Random arenas (generator.hpp): build the obstacles of a kind, place the start and a target the
// start cannot see, write the YAML, and accept it only if the world reader does (parse, verify)
// and the target is still hidden once the numbers are rounded to millimetres. A rejected attempt
// is tried again with the next attempt's numbers.

#include "pfnav/world/generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "pfnav/world/world.hpp"

namespace pfnav::world {

namespace {

constexpr double kWall = 0.04;                   // interior walls' thickness, m
constexpr double kMinSide = 1.2, kMaxSide = 12;  // arena sides, m
constexpr int kAttempts = 200;                   // whole worlds
constexpr int kPlacements = 400;                 // per start, target or obstacle

// Uniform numbers from the engine's raw bits: the same on every standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  std::mt19937_64 engine_;
};

struct Box {
  double x0, y0, x1, y1;
  double gap(const Box& o) const {
    const double dx = std::max({0.0, o.x0 - x1, x0 - o.x1});
    const double dy = std::max({0.0, o.y0 - y1, y0 - o.y1});
    return std::hypot(dx, dy);
  }
};

struct Shape {
  Box bounds;
  bool wedge = false;  // a triangle in its bounds instead of the box
  int corner = 0;      // which corner of the bounds the wedge leaves out
};

struct Layout {
  double width, height;
  std::vector<Shape> shapes;
  // Where start and target may go: either anywhere (empty), or the start's and the target's
  // own regions (a partition's two sides, a maze's first and farthest cell).
  std::optional<Box> start_region, target_region;
};

std::vector<Vec2> polygon_of(const Shape& s) {
  const auto& b = s.bounds;
  std::vector<Vec2> corners{{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  if (s.wedge) corners.erase(corners.begin() + s.corner);
  return corners;
}

World world_of(const Layout& l, Target target, Pose start) {
  std::vector<Obstacle> obstacles;
  for (const auto& s : l.shapes) obstacles.push_back({polygon_of(s), "generated", {}});
  return World("generated", l.width, l.height, std::move(obstacles), std::move(target), start);
}

// Adds up to `count` free-standing shapes with sides in [lo, hi], each `gap` clear of every
// other shape and of the walls (or, with `wall_touch` > 0 as its probability, flush against a
// wall): passages between them are at least `gap` wide.
void scatter(Layout& l, Random& r, int count, double lo, double hi, double gap, double wall_touch,
             double wedges) {
  for (int k = 0, tries = 0; k < count && tries < kPlacements * count; ++tries) {
    const double w = r.uniform(lo, hi), h = r.uniform(lo, hi);
    double x = r.uniform(gap, l.width - gap - w), y = r.uniform(gap, l.height - gap - h);
    if (l.width - 2 * gap - w <= 0 || l.height - 2 * gap - h <= 0) return;
    if (r.chance(wall_touch)) {
      switch (r.below(4)) {
        case 0:
          x = 0;
          break;
        case 1:
          x = l.width - w;
          break;
        case 2:
          y = 0;
          break;
        default:
          y = l.height - h;
          break;
      }
    }
    const Box b{x, y, x + w, y + h};
    const bool clear = std::all_of(l.shapes.begin(), l.shapes.end(),
                                   [&](const Shape& s) { return s.bounds.gap(b) >= gap; });
    if (!clear) continue;
    l.shapes.push_back({b, r.chance(wedges), r.below(4)});
    ++k;
  }
}

// A wall along one line from `from` to `to` (x or y), at `at` on the other axis, with a doorway
// of `door` metres somewhere along it (0: none) that keeps `keep` from either end.
void wall_with_door(Layout& l, Random& r, bool vertical, double at, double from, double to,
                    double door, double keep) {
  const auto piece = [&](double a, double b) {
    if (b - a <= 1e-3) return;
    const Box box = vertical ? Box{at - kWall / 2, a, at + kWall / 2, b}
                             : Box{a, at - kWall / 2, b, at + kWall / 2};
    l.shapes.push_back({box});
  };
  if (door <= 0) {
    piece(from, to);
    return;
  }
  const double start = r.uniform(from + keep, std::max(from + keep, to - keep - door));
  piece(from, start);
  piece(start + door, to);
}

double door_width(Random& r, double body_radius, double room) {
  const double least = 4.5 * body_radius;  // twice the body's width, and a little
  return std::min(room, r.uniform(least, least + 2.5 * body_radius));
}

Layout partition(Random& r, double w, double h, double body) {
  Layout l{w, h, {}, {}, {}};
  const bool vertical = w >= h;
  const double length = vertical ? h : w, across = vertical ? w : h;
  const double at = r.uniform(0.4, 0.6) * across;
  const double door = door_width(r, body, length / 2);
  const int where = r.below(3);  // at one end, the other, or between
  if (where == 0) {
    wall_with_door(l, r, vertical, at, door, length, 0, 0);
  } else if (where == 1) {
    wall_with_door(l, r, vertical, at, 0, length - door, 0, 0);
  } else {
    wall_with_door(l, r, vertical, at, 0, length, door, 0.2 * length);
  }
  scatter(l, r, r.below(3), 0.15, 0.35, door, 0.0, 0.3);
  const double margin = at - kWall;
  Box near = vertical ? Box{0, 0, margin, h} : Box{0, 0, w, margin};
  Box far = vertical ? Box{at + kWall, 0, w, h} : Box{0, at + kWall, w, h};
  if (r.chance(0.5)) std::swap(near, far);
  l.start_region = near;
  l.target_region = far;
  return l;
}

// The rooms' doorways: a random spanning tree of the rooms' adjacency, and extra doors.
Layout rooms(Random& r, double w, double h, double body) {
  Layout l{w, h, {}, {}, {}};
  int nx = std::clamp(static_cast<int>(std::lround(w / 1.2)), 1, 5);
  const int ny = std::clamp(static_cast<int>(std::lround(h / 1.2)), 1, 4);
  if (nx * ny < 2) nx = 2;
  std::vector<double> xs(static_cast<std::size_t>(nx) + 1), ys(static_cast<std::size_t>(ny) + 1);
  for (int i = 0; i <= nx; ++i)
    xs[static_cast<std::size_t>(i)] =
        i == 0 || i == nx ? i * w / nx : (i + r.uniform(-0.12, 0.12)) * w / nx;
  for (int j = 0; j <= ny; ++j)
    ys[static_cast<std::size_t>(j)] =
        j == 0 || j == ny ? j * h / ny : (j + r.uniform(-0.12, 0.12)) * h / ny;
  // Union-find over rooms for the tree.
  std::vector<int> parent(static_cast<std::size_t>(nx * ny));
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<int>(k);
  const auto root = [&](int a) {
    while (parent[static_cast<std::size_t>(a)] != a) a = parent[static_cast<std::size_t>(a)];
    return a;
  };
  struct Side {
    int a, b;
    bool vertical;
    int i, j;
  };
  std::vector<Side> sides;
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i < nx; ++i) sides.push_back({j * nx + i - 1, j * nx + i, true, i, j});
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) sides.push_back({(j - 1) * nx + i, j * nx + i, false, i, j});
  for (std::size_t k = sides.size(); k > 1; --k)
    std::swap(sides[k - 1], sides[static_cast<std::size_t>(r.below(static_cast<int>(k)))]);
  for (const auto& s : sides) {
    const bool joins = root(s.a) != root(s.b);
    if (joins) parent[static_cast<std::size_t>(root(s.a))] = root(s.b);
    const bool door = joins || r.chance(0.25);
    const auto iu = static_cast<std::size_t>(s.i), ju = static_cast<std::size_t>(s.j);
    const double from = s.vertical ? ys[ju] : xs[iu];
    const double to = s.vertical ? ys[ju + 1] : xs[iu + 1];
    const double at = s.vertical ? xs[iu] : ys[ju];
    const double keep = kWall + 0.02;
    const double side = s.vertical ? h : w;
    wall_with_door(l, r, s.vertical, at, std::max(0.0, from - kWall / 2),
                   std::min(side, to + kWall / 2),
                   door ? door_width(r, body, to - from - 2 * keep) : 0, keep);
  }
  scatter(l, r, nx * ny / 2, 0.15, 0.3, 4.5 * body, 0.0, 0.3);
  return l;
}

// A perfect maze by a randomised depth-first search, then a tenth of the walls left removed.
Layout maze(Random& r, double w, double h, double body) {
  Layout l{w, h, {}, {}, {}};
  const double least = 4.5 * body + kWall + 0.1;
  const int nx = std::max(2, static_cast<int>(w / std::max(least, 0.6)));
  const int ny = std::max(2, static_cast<int>(h / std::max(least, 0.6)));
  const double cw = w / nx, ch = h / ny;
  const auto cell = [&](int i, int j) { return static_cast<std::size_t>(j * nx + i); };
  // open_east[c], open_north[c]: the wall east (north) of cell c is gone.
  std::vector<char> open_east(cell(0, ny)), open_north(cell(0, ny)), seen(cell(0, ny));
  std::vector<std::pair<int, int>> stack{{0, 0}};
  seen[0] = 1;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    std::array<std::pair<int, int>, 4> next{};
    int n = 0;
    for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int a = i + di, b = j + dj;
      if (a >= 0 && b >= 0 && a < nx && b < ny && !seen[cell(a, b)])
        next[static_cast<std::size_t>(n++)] = {a, b};
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const auto [a, b] = next[static_cast<std::size_t>(r.below(n))];
    if (a != i)
      open_east[cell(std::min(a, i), j)] = 1;
    else
      open_north[cell(i, std::min(b, j))] = 1;
    seen[cell(a, b)] = 1;
    stack.push_back({a, b});
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx && !open_east[cell(i, j)] && !r.chance(0.1)) {
        const double x = (i + 1) * cw;
        l.shapes.push_back({{x - kWall / 2, std::max(0.0, j * ch - kWall / 2), x + kWall / 2,
                             std::min(h, (j + 1) * ch + kWall / 2)}});
      }
      if (j + 1 < ny && !open_north[cell(i, j)] && !r.chance(0.1)) {
        const double y = (j + 1) * ch;
        l.shapes.push_back({{std::max(0.0, i * cw - kWall / 2), y - kWall / 2,
                             std::min(w, (i + 1) * cw + kWall / 2), y + kWall / 2}});
      }
    }
  }
  // The start in a corner cell, the target in the opposite half.
  const int si = r.below(2) * (nx - 1), sj = r.below(2) * (ny - 1);
  const double inset = kWall / 2 + body + 0.02;
  l.start_region =
      Box{si * cw + inset, sj * ch + inset, (si + 1) * cw - inset, (sj + 1) * ch - inset};
  const bool east = si == 0, north = sj == 0;
  l.target_region = Box{east ? w / 2 : 0, north ? h / 2 : 0, east ? w : w / 2, north ? h : h / 2};
  return l;
}

Layout layout(WorldKind kind, Random& r, double w, double h, double body) {
  switch (kind) {
    case WorldKind::kPartition:
      return partition(r, w, h, body);
    case WorldKind::kRooms:
      return rooms(r, w, h, body);
    case WorldKind::kMaze:
      return maze(r, w, h, body);
    case WorldKind::kHall: {
      Layout l{w, h, {}, {}, {}};
      const int count = std::max(2, static_cast<int>(std::lround(0.5 * w * h)));
      scatter(l, r, count, 0.2, 0.6, 4.5 * body, 0.0, 0.3);
      return l;
    }
    case WorldKind::kClutter: {
      Layout l{w, h, {}, {}, {}};
      const int count = std::max(4, static_cast<int>(std::lround(2.0 * w * h)));
      scatter(l, r, count, 0.08, 0.3, 4.2 * body, 0.3, 0.3);
      return l;
    }
  }
  return {w, h, {}, {}, {}};
}

std::optional<Vec2> free_point(const World& w, Random& r, const std::optional<Box>& region,
                               double clearance) {
  const Box b = region.value_or(Box{0, 0, w.width(), w.height()});
  for (int k = 0; k < kPlacements; ++k) {
    const Vec2 p{r.uniform(b.x0, b.x1), r.uniform(b.y0, b.y1)};
    if (!w.disk_collides(p, clearance, false)) return p;
  }
  return std::nullopt;
}

// No line of sight from the start to any part of the target (its centre and both sides).
bool hidden(const World& w) {
  const Vec2 s{w.start().x, w.start().y};
  const Vec2 t = w.target().center;
  const Vec2 along = t - s;
  const double n = norm(along);
  if (n <= 0) return false;
  const Vec2 side = (w.target().radius / n) * Vec2{-along.y, along.x};
  return w.blocked(s, t) && w.blocked(s, t + side) && w.blocked(s, t - side);
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

std::string yaml_of(const Layout& l, const GeneratorOptions& o, Vec2 target, Pose start) {
  const std::string kind = world_kind_name(o.kind);
  std::string y = "# Generated by: pfnav world generate --kind " + kind + " --seed " +
                  std::to_string(o.seed) + " --size " + number(l.width) + "x" + number(l.height) +
                  " (docs/navigation.md)\n";
  y += "name: " + kind + "-" + std::to_string(o.seed) + "\n";
  y += "arena: { width: " + number(l.width) + ", height: " + number(l.height) + " }\n";
  y += "obstacles:";
  if (l.shapes.empty()) y += " []";
  y += "\n";
  for (const auto& s : l.shapes) {
    if (!s.wedge) {
      const auto& b = s.bounds;
      y += "  - box: { x: " + number(b.x0) + ", y: " + number(b.y0) +
           ", w: " + number(b.x1 - b.x0) + ", h: " + number(b.y1 - b.y0) + " }\n";
      continue;
    }
    y += "  - polygon: [";
    const auto p = polygon_of(s);
    for (std::size_t k = 0; k < p.size(); ++k)
      y += (k ? ", [" : "[") + number(p[k].x) + ", " + number(p[k].y) + "]";
    y += "]\n";
  }
  y += "target: { x: " + number(target.x) + ", y: " + number(target.y) + " }\n";
  y += "start: { x: " + number(start.x) + ", y: " + number(start.y) +
       ", heading_deg: " + number(start.heading * 180 / std::numbers::pi) + " }\n";
  return y;
}

[[noreturn]] void size_error(const std::string& message) {
  throw UsageError("--size", message);
}

}  // namespace

std::optional<WorldKind> world_kind(const std::string& name) {
  for (const auto k : {WorldKind::kRooms, WorldKind::kPartition, WorldKind::kHall, WorldKind::kMaze,
                       WorldKind::kClutter})
    if (name == world_kind_name(k)) return k;
  return std::nullopt;
}

const char* world_kind_name(WorldKind k) {
  switch (k) {
    case WorldKind::kRooms:
      return "rooms";
    case WorldKind::kPartition:
      return "partition";
    case WorldKind::kHall:
      return "hall";
    case WorldKind::kMaze:
      return "maze";
    case WorldKind::kClutter:
      return "clutter";
  }
  return "?";
}

const char* world_kind_names() {
  return "rooms, partition, hall, maze, clutter";
}

std::string generate_world(const GeneratorOptions& o) {
  const double w = o.width != 0 ? o.width : 2.0, h = o.height != 0 ? o.height : 1.9;
  if (!(w >= kMinSide && h >= kMinSide && w <= kMaxSide && h <= kMaxSide))
    size_error("an arena side is from " + number(kMinSide) + " to " + number(kMaxSide) +
               " m, not " + number(w) + " x " + number(h));
  if (!(o.body_radius > 0.01 && o.body_radius < 0.3))
    size_error("the body's radius is from 0.01 to 0.3 m");
  // Each attempt draws from its own stream: a seed names one world, whatever came before.
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    std::seed_seq mix{static_cast<std::uint32_t>(o.seed), static_cast<std::uint32_t>(o.seed >> 32),
                      static_cast<std::uint32_t>(o.kind), static_cast<std::uint32_t>(attempt)};
    std::array<std::uint32_t, 2> words{};
    mix.generate(words.begin(), words.end());
    Random r((static_cast<std::uint64_t>(words[0]) << 32) | words[1]);
    const Layout l = layout(o.kind, r, w, h, o.body_radius);
    const World bare = world_of(l, Target{}, Pose{});
    const auto start = free_point(bare, r, l.start_region, o.body_radius + 0.08);
    if (!start) continue;
    const Pose pose{start->x, start->y, r.uniform(-std::numbers::pi, std::numbers::pi)};
    for (int k = 0; k < kPlacements / 10; ++k) {
      const auto target = free_point(bare, r, l.target_region, o.body_radius + 0.05);
      if (!target || norm(*target - *start) < 0.3 * std::hypot(w, h)) continue;
      std::string yaml = yaml_of(l, o, *target, pose);
      try {
        const World built = read_world(yaml, "generated", o.body_radius);
        if (hidden(built)) return yaml;
      } catch (const InputError&) {
        break;  // e.g. unreachable: another layout
      }
    }
  }
  size_error(std::string("no valid ") + world_kind_name(o.kind) + " arena of " + number(w) + " x " +
             number(h) + " m found in " + std::to_string(kAttempts) +
             " attempts (too small for the kind?)");
}

}  // namespace pfnav::world
