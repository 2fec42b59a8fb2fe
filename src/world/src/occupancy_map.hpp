#pragma once
// ROS map_server maps (a YAML header and a PGM image) as arena obstacles: occupied cells become
// boxes, merged along rows and then across identical rows.

#include <string>
#include <vector>

#include "pfnav/world/world.hpp"

namespace pfnav::world {

struct OccupancyMap {
  double width = 0, height = 0;  // metres
  std::vector<Obstacle> obstacles;
};

OccupancyMap read_occupancy_map(const std::string& yaml_path);

}  // namespace pfnav::world
