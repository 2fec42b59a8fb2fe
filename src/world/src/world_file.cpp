// World files: YAML as in docs/worlds.md (contract). Parse, then verify (every geometric problem
// is reported), then build.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <filesystem>
#include <numbers>
#include <set>

#include "occupancy_map.hpp"
#include "pfnav/common/data_path.hpp"
#include "pfnav/world/world.hpp"
#include "pfnav/yaml/document.hpp"

namespace pfnav::world {

namespace {

constexpr double kReach = 0.06;    // how close the body must get to the target to knock it down
constexpr double kCell = 0.02;     // reachability grid, finest
constexpr double kMaxCells = 500;  // per side of that grid (coarser cells in large arenas)
constexpr double kMaxArena = 1000;

class WorldReader {
 public:
  WorldReader(std::string file, double clearance) : file_(std::move(file)), clearance_(clearance) {}

  World read(const std::string& text) {
    const YAML::Node root = load(text);
    if (!root.IsMap()) fail(root, "a world file is a mapping (name, arena, obstacles, ...)");
    allow(root, {"name", "arena", "obstacles", "target", "start", "map", "description"}, "");
    const std::string name = root["name"] ? scalar(root["name"], "name") : stem();
    std::vector<Obstacle> obstacles;
    double width = 0, height = 0;
    if (root["map"]) {
      if (root["arena"] || root["obstacles"])
        fail(root["map"], "'map' replaces 'arena' and 'obstacles'; give one or the other");
      auto map = read_occupancy_map(resolve(scalar(root["map"], "map")));
      width = map.width;
      height = map.height;
      obstacles = std::move(map.obstacles);
    } else {
      const auto arena = field(root, "arena", "");
      allow(arena, {"width", "height"}, "arena");
      width = positive(field(arena, "width", "arena"), "arena.width");
      height = positive(field(arena, "height", "arena"), "arena.height");
      if (width > kMaxArena || height > kMaxArena)
        fail(arena, "the arena is at most " + fmt(kMaxArena) + " m on a side");
      if (root["obstacles"]) {
        const auto list = root["obstacles"];
        if (!list.IsSequence()) fail(list, "'obstacles' is a list");
        for (std::size_t i = 0; i < list.size(); ++i) obstacles.push_back(obstacle(list[i], i));
      }
    }
    const auto t = field(root, "target", "");
    allow(t, {"x", "y", "radius", "height", "color"}, "target");
    Target target;
    target.center = {number(field(t, "x", "target"), "target.x"),
                     number(field(t, "y", "target"), "target.y")};
    if (t["radius"]) target.radius = positive(t["radius"], "target.radius");
    if (t["height"]) target.height = positive(t["height"], "target.height");
    if (t["color"]) target.color = scalar(t["color"], "target.color");
    const auto s = field(root, "start", "");
    allow(s, {"x", "y", "heading_deg"}, "start");
    Pose start{number(field(s, "x", "start"), "start.x"), number(field(s, "y", "start"), "start.y"),
               s["heading_deg"]
                   ? number(s["heading_deg"], "start.heading_deg") * std::numbers::pi / 180.0
                   : 0.0};
    World world(name, width, height, std::move(obstacles), target, start);
    verify(world, mark(t), mark(s));
    return world;
  }

 private:
  YAML::Node load(const std::string& text) const { return yaml::load(text, file_, "world"); }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    throw InputError(Diagnostic{file_, mark(at), "world", message, {}});
  }
  static SourcePosition mark(const YAML::Node& n) {
    const auto m = n.Mark();
    return {m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
  }
  std::string stem() const { return std::filesystem::path(file_).stem().string(); }
  std::string resolve(const std::string& relative) const {
    const std::filesystem::path p(relative);
    return p.is_absolute() ? relative : (std::filesystem::path(file_).parent_path() / p).string();
  }

  void allow(const YAML::Node& map, std::initializer_list<const char*> keys,
             const std::string& where) const {
    if (!map.IsMap()) fail(map, (where.empty() ? "the file" : "'" + where + "'") + " is a mapping");
    for (const auto& kv : map) {
      const auto key = kv.first.as<std::string>();
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; })) {
        std::string expected;
        for (const char* k : keys) expected += (expected.empty() ? "" : ", ") + std::string(k);
        fail(kv.first, "unknown key '" + (where.empty() ? "" : where + ".") + key + "' (expected " +
                           expected + ")");
      }
    }
  }
  YAML::Node field(const YAML::Node& map, const char* key, const std::string& where) const {
    if (!map.IsMap()) fail(map, "'" + where + "' is a mapping");
    const auto n = map[key];
    if (!n) fail(map, "missing '" + (where.empty() ? "" : where + ".") + key + "'");
    return n;
  }
  std::string scalar(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, "'" + what + "' is a single value");
    return n.as<std::string>();
  }
  double number(const YAML::Node& n, const std::string& what) const {
    const auto text = scalar(n, what);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
      fail(n, "'" + what + "' must be a number, not '" + text + "'");
    return v;
  }
  double positive(const YAML::Node& n, const std::string& what) const {
    const double v = number(n, what);
    if (v <= 0) fail(n, "'" + what + "' must be positive");
    return v;
  }

  Obstacle obstacle(const YAML::Node& n, std::size_t i) const {
    const std::string where = "obstacles[" + std::to_string(i) + "]";
    if (!n.IsMap() || n.size() != 1) fail(n, where + " is one of 'box: {...}' or 'polygon: [...]'");
    Obstacle o;
    o.position = mark(n);
    if (const auto b = n["box"]) {
      allow(b, {"x", "y", "w", "h"}, where + ".box");
      const double x = number(field(b, "x", where + ".box"), where + ".box.x");
      const double y = number(field(b, "y", where + ".box"), where + ".box.y");
      const double w = positive(field(b, "w", where + ".box"), where + ".box.w");
      const double h = positive(field(b, "h", where + ".box"), where + ".box.h");
      o.kind = "box";
      o.polygon = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
      return o;
    }
    if (const auto p = n["polygon"]) {
      if (!p.IsSequence() || p.size() < 3)
        fail(p, where + ".polygon needs at least 3 [x, y] points");
      for (std::size_t k = 0; k < p.size(); ++k) {
        const auto& pt = p[k];
        if (!pt.IsSequence() || pt.size() != 2) fail(pt, where + ".polygon points are [x, y]");
        o.polygon.push_back(
            {number(pt[0], where + ".polygon x"), number(pt[1], where + ".polygon y")});
      }
      for (std::size_t a = 0; a < o.polygon.size(); ++a) {
        for (std::size_t b = a + 2; b < o.polygon.size(); ++b) {
          if (a == 0 && b + 1 == o.polygon.size()) continue;  // neighbours through the wrap
          const Segment s{o.polygon[a], o.polygon[a + 1]};
          const Segment t{o.polygon[b], o.polygon[(b + 1) % o.polygon.size()]};
          if (segments_intersect(s, t)) fail(p, where + ".polygon crosses itself");
        }
      }
      const double area = polygon_area(o.polygon);
      if (std::fabs(area) < 1e-9) fail(p, where + ".polygon has no area");
      if (area < 0) std::reverse(o.polygon.begin(), o.polygon.end());
      o.kind = "polygon";
      return o;
    }
    fail(n, where + " is one of 'box: {...}' or 'polygon: [...]'");
  }

  // Every problem of the built world, reported together.
  void verify(const World& w, SourcePosition target_at, SourcePosition start_at) const {
    std::vector<Diagnostic> problems;
    const auto problem = [&](SourcePosition at, std::string message) {
      problems.push_back(Diagnostic{file_, at, "world", std::move(message), {}});
    };
    for (std::size_t i = 0; i < w.obstacles().size(); ++i) {
      const auto& o = w.obstacles()[i];
      if (o.kind == "map") continue;
      for (const auto& p : o.polygon) {
        if (p.x < 0 || p.y < 0 || p.x > w.width() || p.y > w.height()) {
          problem(o.position, "obstacle " + std::to_string(i) + " lies outside the " +
                                  fmt(w.width()) + " x " + fmt(w.height()) + " m arena");
          break;
        }
      }
    }
    const Vec2 s{w.start().x, w.start().y};
    const Vec2 t = w.target().center;
    if (t.x - w.target().radius < 0 || t.y - w.target().radius < 0 ||
        t.x + w.target().radius > w.width() || t.y + w.target().radius > w.height())
      problem(target_at, "the target lies outside the arena");
    else if (const int k = w.obstacle_at(t); k >= 0)
      problem(target_at, "the target is inside obstacle " + std::to_string(k));
    if (s.x < 0 || s.y < 0 || s.x > w.width() || s.y > w.height())
      problem(start_at, "the start lies outside the arena");
    else if (const int k = w.obstacle_at(s); k >= 0)
      problem(start_at, "the start is inside obstacle " + std::to_string(k));
    else if (w.disk_collides(s, clearance_, true))
      problem(start_at, "the start is closer than the robot's radius (" + fmt(clearance_) +
                            " m) to a wall, an obstacle or the target");
    if (problems.empty() && !reachable(w))
      problem(target_at, "the target cannot be reached from the start by a body of radius " +
                             fmt(clearance_) + " m");
    if (!problems.empty()) throw InputError(std::move(problems));
  }
  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
  }

  // Breadth-first search over a grid of body positions that touch nothing.
  bool reachable(const World& w) const {
    const double cell = std::max(kCell, std::max(w.width(), w.height()) / kMaxCells);
    const int nx = std::max(1, static_cast<int>(std::ceil(w.width() / cell)));
    const int ny = std::max(1, static_cast<int>(std::ceil(w.height() / cell)));
    const auto center = [&](int i, int j) { return Vec2{(i + 0.5) * cell, (j + 0.5) * cell}; };
    std::vector<char> seen(static_cast<std::size_t>(nx) * ny, 0);
    const auto index = [&](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
    int si = std::clamp(static_cast<int>(w.start().x / cell), 0, nx - 1);
    int sj = std::clamp(static_cast<int>(w.start().y / cell), 0, ny - 1);
    std::deque<std::pair<int, int>> queue{{si, sj}};
    seen[index(si, sj)] = 1;
    const double goal = clearance_ + w.target().radius + kReach;
    while (!queue.empty()) {
      const auto [i, j] = queue.front();
      queue.pop_front();
      if (norm(center(i, j) - w.target().center) <= goal) return true;
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx || b >= ny || seen[index(a, b)]) continue;
        seen[index(a, b)] = 1;
        if (!w.disk_collides(center(a, b), clearance_, true)) queue.push_back({a, b});
      }
    }
    return false;
  }

  std::string file_;
  double clearance_;
};

}  // namespace

World read_world(const std::string& yaml_text, const std::string& file, double clearance) {
  try {
    return WorldReader(file, clearance).read(yaml_text);
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a plain value
    throw InputError(Diagnostic{file, {e.mark.line + 1, e.mark.column + 1}, "world", e.msg, {}});
  }
}

World read_world_file(const std::string& path, double clearance) {
  return read_world(read_text_file(path), path, clearance);
}

std::string shipped_world(const std::string& name) {
  const bool plain =
      !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
      });
  if (!plain) return {};
  const auto local = std::filesystem::path("worlds") / (name + ".yaml");
  if (std::filesystem::is_regular_file(local)) return local.string();
  return find_data_file(local.string()).string();
}

std::string resolve_world(const std::string& name_or_path) {
  const auto local = std::filesystem::path("worlds") / (name_or_path + ".yaml");
  if (!std::filesystem::exists(name_or_path) && std::filesystem::is_regular_file(local))
    return local.string();
  return resolve_named_file(name_or_path,
                            {"worlds", "", "world", "world",
                             "config1, config2, empty, corridor, u-trap, cluttered, or generate "
                             "one: pfnav world generate"});
}

}  // namespace pfnav::world
