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
// It binds 127.0.0.1 by default; another address needs a token, and then every API request
// needs `Authorization: Bearer TOKEN` (or `?token=` for the event stream). Every request's Host
// must be a localhost name, an IP address or an allowed name (DNS rebinding); a POST must be
// JSON and same-origin (CSRF); bodies are capped before they are read; event streams are
// capped; worlds are served by name from the shipped ones and those the server was started
// with, never from a path a client names (docs/monitor.md, "Protections").

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "pfnav/monitor/live_mission.hpp"

namespace httplib {
class Server;
struct Response;
}  // namespace httplib

namespace pfnav::monitor {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port
  std::string token;
  // A directory to serve at / (e.g. web/dist after `npm run build`) instead of the dashboard
  // compiled into the binary; empty: the compiled-in one.
  std::string assets;
  // Worlds /api/world?name= and a reset may name besides the shipped ones (and the mission's).
  std::vector<std::string> worlds;
  // Host names a request may carry besides localhost names and IP addresses (--allow-host).
  std::vector<std::string> allowed_hosts;
  int max_streams = 16;  // open event streams; one more gets a 503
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
  void add_read_routes();
  void add_event_stream();
  void add_control_route();
  bool run_command(const std::string& command, const nlohmann::json& body, httplib::Response& res);
  void add_assets();
  void add_error_handlers();
  void protections();
  bool host_allowed(const std::string& host) const;
  bool authorized(const std::string& header, const std::string& query_token) const;
  std::optional<std::string> world_file(const std::string& name) const;

  LiveMission& mission_;
  ServerOptions o_;
  std::unique_ptr<httplib::Server> http_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> streams_{0};
  std::vector<std::string> worlds_;  // the names (or paths) the server was started with
};

}  // namespace pfnav::monitor
