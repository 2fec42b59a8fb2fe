#pragma once
// A clean, scaled SVG drawing of an arena, with optional paths drawn over it (a run's
// trajectory, coloured by segment) and marks (falls, collisions).

#include <string>
#include <vector>

#include "pfnav/world/world.hpp"

namespace pfnav::world {

struct SvgPath {
  std::vector<Vec2> points;
  std::string color = "#1f77b4";
  std::string label;  // for the legend; empty: not listed
};
struct SvgMark {
  Vec2 at;
  std::string symbol;  // "x" (collision), "o" (fall), "end" (a square), "dot"
  std::string color = "#d62728";
  std::string label;
};

// A filled square under everything else (a cell of the robot's map), rotated by `angle`.
struct SvgCell {
  Vec2 at;
  double size_m = 0.04, angle = 0;
  std::string color;
};

std::string world_svg(const World& world, const std::vector<SvgPath>& paths = {},
                      const std::vector<SvgMark>& marks = {}, const std::string& title = "",
                      const std::vector<SvgCell>& cells = {});

}  // namespace pfnav::world
