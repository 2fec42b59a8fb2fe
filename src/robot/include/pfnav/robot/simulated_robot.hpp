#pragma once
// The simulated body as a RobotPort: what a supervisor drives in a simulated run.

#include "pfnav/robot/body.hpp"
#include "pfnav/robot_api/robot_port.hpp"

namespace pfnav::robot {

class SimulatedRobot final : public RobotPort {
 public:
  explicit SimulatedRobot(Body& body) : body_(body) {}
  Outcome execute(const Command& c) override { return body_.execute(c); }
  SensorFrame sense() override { return body_.sense(); }
  double time_s() const override { return body_.time_s(); }

 private:
  Body& body_;
};

}  // namespace pfnav::robot
