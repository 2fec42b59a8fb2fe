#pragma once
// The live monitor for `pfnav serve` and `pfnav run --ui`: serves until Ctrl-C or SIGTERM.

#include <string>

#include "pfnav/monitor/server.hpp"
#include "pfnav/supervisor/simulation.hpp"

namespace pfnav::cli {

std::string default_assets();  // the built dashboard, web/dist
void serve_live(const supervisor::RunOptions& run, const monitor::ServerOptions& server,
                double speed, bool start);

}  // namespace pfnav::cli
