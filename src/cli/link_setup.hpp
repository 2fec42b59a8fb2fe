#pragma once
// The link options `pfnav run --link`, `pfnav batch --link inproc`, `pfnav serve --link` and
// `pfnav robot` share (the settings and the session are the simulation library's:
// pfnav/simulation/linked_run.hpp).

#include <CLI/CLI.hpp>

#include "pfnav/simulation/linked_run.hpp"

namespace pfnav::cli {

using supervisor::emulator_options;
using supervisor::LinkSession;
using supervisor::LinkSetup;
using supervisor::run_linked;
using supervisor::with_faults;

inline void add_link_options(CLI::App& cmd, LinkSetup& s) {
  cmd.add_option("--link-faults", s.faults,
                 "link fault profile on what this side sends (none / flaky / harsh, or a file)")
      ->capture_default_str();
  cmd.add_option("--speed", s.speed, "the emulator runs this many times faster than real time")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  cmd.add_option("--watchdog-ms", s.watchdog_ms,
                 "the robot stops after this long without a command or heartbeat")
      ->check(CLI::Range(50, 60000))
      ->capture_default_str();
  cmd.add_option("--protocol", s.protocol,
                 "pfnav (the full protocol) or rc100 (the stock RC-100 packets a RoboPlus Task "
                 "program understands; no retransmission, see docs/protocol.md)")
      ->check(CLI::IsMember({"pfnav", "rc100"}))
      ->capture_default_str();
  cmd.add_option("--link-key", s.key_file,
                 "authenticate every frame with this pre-shared key (a file of 32 hex digits, "
                 "mode 600; both sides need it; docs/protocol.md)");
}

}  // namespace pfnav::cli
