#pragma once
// The live monitor for `pfnav serve` and `pfnav run --ui`: serves until Ctrl-C or SIGTERM.

#include <string>

#include "link_setup.hpp"
#include "pfnav/monitor/server.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::cli {

// With `link` non-empty the mission drives a robot over that link (LinkSession); with
// `loop_cpu` >= 0 the control loop runs on that CPU alone (InputError when it cannot).
void serve_live(supervisor::RunOptions run, const monitor::ServerOptions& server, double speed,
                bool start, const std::string& link = "", const LinkSetup* link_setup = nullptr,
                int loop_cpu = -1);

}  // namespace pfnav::cli
