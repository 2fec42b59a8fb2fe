#pragma once
// The monitor's HTTP server (docs/monitor.md, the monitor API contract of ../shared/DESIGN.md):
//   GET  /api/net      the net: places, transitions, arcs, names, positions
//   GET  /api/world    the arena: size, obstacles, target, start
//   GET  /api/state    the newest cycle (marking, poses, frames, variables, FIS, commands,
//                      link statistics), the run's summary, running, speed, world
//   GET  /api/events   Server-Sent Events, one `data:` JSON object per cycle; a client that
//                      falls behind gets the newest cycle and skips the rest
//   POST /api/control  {"command": "start" | "pause" | "step" | "reset" | "fire" | "fault" |
//                      "speed", "transition": "T2", "fault": "fall", "world": "config2",
//                      "speed": 5}
// It binds 127.0.0.1 by default; another address needs a token, and then every control needs
// `Authorization: Bearer TOKEN`. A bad request gets a 4xx with {"error": reason}.

#include <atomic>
#include <memory>
#include <string>

#include "pfnav/monitor/live_mission.hpp"

namespace httplib {
class Server;
}

namespace pfnav::monitor {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port
  std::string token;
  // A directory to serve at / (e.g. web/dist after `npm run build`) instead of the dashboard
  // compiled into the binary; empty: the compiled-in one.
  std::string assets;
};

class MonitorServer {
 public:
  // InputError when the host is not a loopback address and there is no token, or the assets
  // directory does not exist.
  MonitorServer(LiveMission& mission, ServerOptions options);
  ~MonitorServer();
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  // Binds the socket (InputError when it cannot); returns the port.
  int bind();
  // Serves until stop(); call bind() first.
  void serve();
  void stop();

 private:
  void routes();

  LiveMission& mission_;
  ServerOptions o_;
  std::unique_ptr<httplib::Server> http_;
  std::atomic<bool> stopping_{false};
};

}  // namespace pfnav::monitor
