// pfnav robot: the robot emulator — the simulated body behind the link protocol.

#include <atomic>
#include <cmath>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "link_setup.hpp"
#include "mission_options.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/body_bus.hpp"
#include "pfnav/link/emulator.hpp"
#include "pfnav/link/rc100_link.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::cli {

namespace {

void report_body_bus(const link::BodyBusServer& server) {
  const auto& s = server.stats();
  std::cerr << "pfnav robot: the body bus carried " << s.packets << " packets ("
            << s.checksum_errors << " with a bad checksum, " << s.errors << " refused); "
            << s.motions << " motions, " << s.watchdog_stops << " watchdog stops, " << s.sessions
            << " sessions\n";
  if (!s.firmware_reported) return;
  const auto& f = s.firmware;
  std::cerr << "pfnav robot: the firmware says: " << f[BODY_FW_FRAMES] << " frames from the PC, "
            << f[BODY_FW_CRC_ERRORS] << " with a bad CRC and " << f[BODY_FW_HEADER_ERRORS]
            << " with a bad header rejected, " << f[BODY_FW_DROPPED_BYTES] << " bytes dropped, "
            << f[BODY_FW_COMMANDS] << " commands executed, " << f[BODY_FW_DUPLICATES]
            << " retransmissions, " << f[BODY_FW_STALE] << " late or malformed commands, "
            << f[BODY_FW_WATCHDOG_STOPS] << " watchdog stops, " << f[BODY_FW_SESSIONS]
            << " sessions, " << f[BODY_FW_FOREIGN] << " frames of other sessions, "
            << f[BODY_FW_REFUSED_HELLOS] << " session requests refused, " << f[BODY_FW_BUS_ERRORS]
            << " body-bus errors, " << f[BODY_FW_RX_OVERRUNS] << " received bytes lost\n";
  std::cerr << "pfnav robot: firmware counters:";
  for (std::size_t i = 0; i < f.size(); ++i)
    std::cerr << ' ' << link::kFirmwareStatNames[i] << '=' << f[i];
  std::cerr << '\n';
}

void report_emulator(const link::RobotEmulator& emulator) {
  const auto s = emulator.stats();
  std::cerr << "pfnav robot: " << s.sessions << " sessions, " << s.commands << " commands ("
            << s.duplicates << " retransmissions, " << s.stale << " late or out of window), "
            << s.watchdog_stops << " watchdog stops, " << s.crc_errors
            << " corrupted frames rejected, " << s.foreign << " frames of other sessions, "
            << s.foreign_sources << " datagrams from other senders, " << s.refused_hellos
            << " session requests refused (a live PC held the robot), " << s.unauthenticated
            << " unauthenticated\n";
}

struct RobotCommandOptions {
  supervisor::RunOptions run;
  LinkSetup link;
  std::string listen, body_bus;
  double seconds = 0;
};

// Serves the body until interrupted or `--for` seconds have passed.
void serve_robot(const RobotCommandOptions& c) {
  const auto& link = c.link;
  if (c.listen.empty() && c.body_bus.empty())
    throw UsageError("robot",
                     "say where the PC is (--listen URI) or where the firmware's body "
                     "bus is (--body-bus URI)");
  if (!c.body_bus.empty() && link.speed != std::round(link.speed))
    throw UsageError("--speed",
                     "the body bus needs a whole speed (the firmware's clock is "
                     "SysTick's milliseconds times it)");
  const auto setup = supervisor::load_setup(c.run);
  robot::Body body(setup.body, setup.world, c.run.seed);
  const auto options = emulator_options(link);  // a bad key file: an error before serving
  const auto& where = c.body_bus.empty() ? c.listen : c.body_bus;
  auto transport = with_faults(link::open_transport(where, link::Role::kRobot), link, c.run.seed);
  std::atomic<bool> stop{false};
  std::cerr << "pfnav robot: " << transport->describe() << ", world " << setup.world.name()
            << ", speed " << link.speed << "x; Ctrl-C stops\n";
  const auto start = std::chrono::steady_clock::now();
  std::thread timer([&] {
    while (!stop.load()) {
      const bool expired = c.seconds > 0 && std::chrono::steady_clock::now() - start >
                                                std::chrono::duration<double>(c.seconds);
      if (expired || interrupted()) stop.store(true);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  if (!c.body_bus.empty()) {
    link::BodyBusServer server(*transport, body, static_cast<int>(link.speed), &std::cerr);
    server.serve(stop);
    timer.join();
    report_body_bus(server);
  } else if (link.protocol == "rc100") {
    link::Rc100Emulator emulator(*transport, body, link.speed);
    emulator.serve(stop);
    timer.join();
    std::cerr << "pfnav robot: " << emulator.commands() << " commands, " << emulator.rejected()
              << " packets with a bad complement dropped\n";
  } else {
    link::RobotEmulator emulator(*transport, body, options);
    emulator.serve(stop);
    timer.join();
    report_emulator(emulator);
  }
}

}  // namespace

void add_robot_command(CLI::App& app, int& exit_code) {
  auto c = std::make_shared<RobotCommandOptions>();
  auto* cmd = app.add_subcommand(
      "robot",
      "The robot emulator: the simulated body behind the link protocol, for `pfnav run --link`.");
  auto* listen_option = cmd->add_option(
      "--listen", c->listen, "where to listen: udp://HOST:PORT or serial:///dev/X?baud=N");
  cmd->add_option(
         "--body-bus", c->body_bus,
         "serve the body to the robot's firmware instead (QEMU's UART, serial:///dev/pts/N; "
         "docs/body-bus.md); --speed must then be a whole number")
      ->excludes(listen_option);
  add_mission_options(*cmd, c->run, "random seed of the body", MissionOptions::kBodyOnly);
  add_link_options(*cmd, c->link);
  cmd->add_option("--for", c->seconds, "stop after this many wall seconds (0: until interrupted)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([c, &exit_code] {
    serve_robot(*c);
    exit_code = kExitOk;
  });
}

}  // namespace pfnav::cli
