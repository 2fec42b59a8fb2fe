// pfnav robot: the robot emulator — the simulated body behind the link protocol.

#include <atomic>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "link_setup.hpp"
#include "mission_options.hpp"
#include "pfnav/link/emulator.hpp"
#include "pfnav/link/rc100_link.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/supervisor/simulation.hpp"

namespace pfnav::cli {

void add_robot_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<supervisor::RunOptions>();
  auto link = std::make_shared<LinkSetup>();
  auto listen = std::make_shared<std::string>();
  auto seconds = std::make_shared<double>(0);
  auto* cmd = app.add_subcommand(
      "robot",
      "The robot emulator: the simulated body behind the link protocol, for `pfnav run --link`.");
  cmd->add_option("--listen", *listen, "where to listen: udp://HOST:PORT or serial:///dev/X?baud=N")
      ->required();
  add_mission_options(*cmd, *o, "random seed of the body", MissionOptions::kBodyOnly);
  add_link_options(*cmd, *link);
  cmd->add_option("--for", *seconds, "stop after this many wall seconds (0: until interrupted)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([o, link, listen, seconds, &exit_code] {
    const auto setup = supervisor::load_setup(*o);
    robot::Body body(setup.body, setup.world, o->seed);
    const auto options = emulator_options(*link);  // a bad key file: an error before serving
    auto transport = with_faults(link::open_transport(*listen, link::Role::kRobot), *link, o->seed);
    std::atomic<bool> stop{false};
    std::cerr << "pfnav robot: " << transport->describe() << ", world " << setup.world.name()
              << ", speed " << link->speed << "x; Ctrl-C stops\n";
    const auto start = std::chrono::steady_clock::now();
    std::thread timer([&] {
      while (!stop.load()) {
        const bool expired = *seconds > 0 && std::chrono::steady_clock::now() - start >
                                                 std::chrono::duration<double>(*seconds);
        if (expired || interrupted()) stop.store(true);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    if (link->protocol == "rc100") {
      link::Rc100Emulator emulator(*transport, body, link->speed);
      emulator.serve(stop);
      timer.join();
      std::cerr << "pfnav robot: " << emulator.commands() << " commands, " << emulator.rejected()
                << " packets with a bad complement dropped\n";
    } else {
      link::RobotEmulator emulator(*transport, body, options);
      emulator.serve(stop);
      timer.join();
      const auto s = emulator.stats();
      std::cerr << "pfnav robot: " << s.sessions << " sessions, " << s.commands << " commands ("
                << s.duplicates << " retransmissions, " << s.stale << " late or out of window), "
                << s.watchdog_stops << " watchdog stops, " << s.crc_errors
                << " corrupted frames rejected, " << s.foreign << " frames of other sessions, "
                << s.foreign_sources << " datagrams from other senders, " << s.refused_hellos
                << " session requests refused (a live PC held the robot), " << s.unauthenticated
                << " unauthenticated\n";
    }
    exit_code = kExitOk;
  });
}

}  // namespace pfnav::cli
