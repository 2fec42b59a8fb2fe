// pfnav serve: the live monitor — a mission run live, with the dashboard and its API.

#include <sched.h>

#include <atomic>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "mission_options.hpp"
#include "serve_live.hpp"

namespace pfnav::cli {

void add_serve_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<supervisor::RunOptions>();
  auto server = std::make_shared<monitor::ServerOptions>();
  auto speed = std::make_shared<double>(1.0);
  auto start = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "serve", "The live monitor: a mission run live, its dashboard and API (docs/monitor.md).");
  cmd->add_option("--port", server->port, "TCP port (0: any free one, printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--host", server->host, "address to bind (not 127.0.0.1: needs --token)")
      ->capture_default_str();
  cmd->add_option("--token", server->token,
                  "a secret every API request must send as a bearer token (the event stream: "
                  "?token=)");
  cmd->add_option("--allow-host", server->allowed_hosts,
                  "a host name requests may carry besides localhost and IP addresses (a "
                  "reverse proxy's, say); repeatable");
  cmd->add_option("--allow-world", server->worlds,
                  "a world file or name /api/world?name= and a reset may use besides the shipped "
                  "ones; repeatable");
  cmd->add_option("--max-streams", server->max_streams,
                  "open event streams at most (one more is answered 503)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--assets", server->assets,
                  "a directory to serve at / instead of the dashboard built in (e.g. web/dist)");
  add_mission_options(*cmd, *o);
  cmd->add_option("--speed", *speed, "simulated seconds per wall second")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  cmd->add_flag("--start", *start, "start the mission at once (else: the dashboard's start)");
  auto loop_cpu = std::make_shared<int>(-1);
  cmd->add_option("--loop-cpu", *loop_cpu,
                  "run the control loop on this CPU alone and the server on the others "
                  "(keeps the loop's timing whatever the clients do; docs/monitor.md)")
      ->check(CLI::Range(0, CPU_SETSIZE - 1));
  auto uri = std::make_shared<std::string>();
  auto link_setup = std::make_shared<LinkSetup>();
  cmd->add_option("--link", *uri,
                  "drive a robot over a link: udp://HOST:PORT, serial:///dev/X?baud=N or inproc");
  cmd->add_option("--link-faults", link_setup->faults, "link fault profile (with --link)")
      ->capture_default_str();
  cmd->add_option("--protocol", link_setup->protocol, "pfnav or rc100 (with --link)")
      ->check(CLI::IsMember({"pfnav", "rc100"}))
      ->capture_default_str();
  cmd->callback([o, server, speed, start, loop_cpu, uri, link_setup, &exit_code] {
    link_setup->speed = *speed;  // the emulator runs at the monitor's speed
    serve_live(*o, *server, *speed, *start, *uri, link_setup.get(), *loop_cpu);
    exit_code = kExitOk;
  });
}

namespace {
// Every CPU the process may use but `cpu`, for the threads made from now on; InputError when
// `cpu` is not one of them or is the only one.
void leave_cpu_to_the_loop(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0 || !CPU_ISSET(cpu, &set) || CPU_COUNT(&set) < 2)
    throw UsageError("--loop-cpu", "CPU " + std::to_string(cpu) +
                                       " is not one of at least two this process may use");
  CPU_CLR(cpu, &set);
  sched_setaffinity(0, sizeof set, &set);
}
}  // namespace

void serve_live(supervisor::RunOptions run, const monitor::ServerOptions& server, double speed,
                bool start, const std::string& link, const LinkSetup* link_setup, int loop_cpu) {
  if (loop_cpu >= 0) leave_cpu_to_the_loop(loop_cpu);
  std::unique_ptr<LinkSession> session;
  if (!link.empty()) {
    session = std::make_unique<LinkSession>(run, link, link_setup ? *link_setup : LinkSetup{});
    run.robot = &session->port();
  }
  monitor::LiveMission mission(run, speed);
  if (loop_cpu >= 0 && !mission.pin_loop_to_cpu(loop_cpu))
    throw UsageError("--loop-cpu",
                     "cannot run the control loop on CPU " + std::to_string(loop_cpu));
  monitor::MonitorServer http(mission, server);
  const int port = http.bind();
  std::cerr << "pfnav: the live monitor at http://" << server.host << ":" << port
            << "/ (API at /api/); Ctrl-C stops\n";
  if (start) mission.start();
  std::atomic<bool> served{false};
  std::thread watcher([&] {
    while (!interrupted() && !served.load())
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    http.stop();
  });
  http.serve();
  served.store(true);
  watcher.join();
}

}  // namespace pfnav::cli
