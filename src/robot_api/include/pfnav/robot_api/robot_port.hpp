#pragma once
// What a supervisor drives: a robot that executes motion commands and reports sensor frames.
// The simulated body is one (robot::SimulatedRobot), a robot over a serial or UDP link another
// (link::LinkedRobot, link::Rc100Robot), a program's own robot a third (docs/extending.md). The
// supervisor sees nothing else of the world.

#include <string>
#include <utility>
#include <vector>

#include "pfnav/robot_api/commands.hpp"
#include "pfnav/robot_api/frames.hpp"

namespace pfnav::robot {

class RobotPort {
 public:
  virtual ~RobotPort() = default;
  virtual Outcome execute(const Command& c) = 0;
  virtual SensorFrame sense() = 0;
  virtual double time_s() const = 0;
  // Whether frames and acknowledgements arrive (always, in process).
  virtual bool link_ok() const { return true; }
  // The link's statistics so far, name → value (none in process): logs and the run's JSON.
  virtual std::vector<std::pair<std::string, double>> link_statistics() const { return {}; }
};

}  // namespace pfnav::robot
