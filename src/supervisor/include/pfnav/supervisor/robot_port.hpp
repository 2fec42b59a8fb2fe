#pragma once

#include <string>
#include <utility>
#include <vector>
// What the supervisor drives: a robot that executes motion commands and reports sensor frames.
// The simulated body is one (SimulatedRobot); a robot over a serial or UDP link is another
// (issue 6). The supervisor sees nothing else of the world.

#include "pfnav/robot/body.hpp"

namespace pfnav::supervisor {

class RobotPort {
 public:
  virtual ~RobotPort() = default;
  virtual robot::Outcome execute(const robot::Command& c) = 0;
  virtual robot::SensorFrame sense() = 0;
  virtual double time_s() const = 0;
  // Whether frames and acknowledgements arrive (always, in process).
  virtual bool link_ok() const { return true; }
  // The link's statistics so far, name → value (none in process): logs and the run's JSON.
  virtual std::vector<std::pair<std::string, double>> link_statistics() const { return {}; }
};

class SimulatedRobot final : public RobotPort {
 public:
  explicit SimulatedRobot(robot::Body& body) : body_(body) {}
  robot::Outcome execute(const robot::Command& c) override { return body_.execute(c); }
  robot::SensorFrame sense() override { return body_.sense(); }
  double time_s() const override { return body_.time_s(); }

 private:
  robot::Body& body_;
};

}  // namespace pfnav::supervisor
