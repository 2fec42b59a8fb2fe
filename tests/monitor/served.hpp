#pragma once
// A monitor serving a live mission on a free port, on a thread of its own, for the monitor tests.

#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "pfnav/monitor/server.hpp"

namespace pfnav::monitor {

struct Served {
  LiveMission mission;
  MonitorServer server;
  int port;
  std::thread thread;
  explicit Served(ServerOptions o = {}, double speed = 1000, supervisor::RunOptions run = options())
      : mission(run, speed), server(mission, with_port0(std::move(o))), port(server.bind()) {
    thread = std::thread([this] { server.serve(); });
  }
  ~Served() {
    server.stop();
    thread.join();
  }
  static supervisor::RunOptions options() {
    supervisor::RunOptions o;
    o.body = "bioloid-ideal";
    return o;
  }
  static ServerOptions with_port0(ServerOptions o) {
    o.port = 0;
    return o;
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(5, 0);
    return c;
  }
  httplib::Result control(const nlohmann::json& body, const std::string& token = "") const {
    auto c = client();
    httplib::Headers h;
    if (!token.empty()) h.emplace("Authorization", "Bearer " + token);
    return c.Post("/api/control", h, body.dump(), "application/json");
  }
};

}  // namespace pfnav::monitor
