#pragma once
// The supervisor drives a robot::RobotPort (robot_api): the simulated body, a robot over a link,
// or a program's own. Named here too, as the supervisor's code has always called it.

#include "pfnav/robot_api/robot_port.hpp"

namespace pfnav::supervisor {

using RobotPort = robot::RobotPort;

}  // namespace pfnav::supervisor
