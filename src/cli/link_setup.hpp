#pragma once
// The link options `pfnav run --link` and `pfnav robot` share: fault profile, speed, watchdog.

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "pfnav/link/emulator.hpp"
#include "pfnav/link/link_faults.hpp"
#include "pfnav/link/link_key.hpp"
#include "pfnav/link/transport.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::cli {

struct LinkSetup {
  std::string faults = "none";  // a link fault profile (models/link-NAME.yaml) or file
  double speed = 1;             // the emulator: simulated seconds per wall second
  int watchdog_ms = 500;
  std::string protocol = "pfnav";  // or rc100: the stock Robotis packets (docs/protocol.md)
  std::string key_file;            // the authenticated mode's pre-shared key; empty: off
  std::optional<link::LinkKey> key() const {
    if (key_file.empty()) return std::nullopt;
    return link::read_link_key(key_file);
  }
};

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

inline std::unique_ptr<link::Transport> with_faults(std::unique_ptr<link::Transport> t,
                                                    const LinkSetup& s, std::uint64_t seed) {
  const auto faults = link::read_link_faults(s.faults);
  if (!faults.any()) return t;
  return std::make_unique<link::FaultyTransport>(std::move(t), faults, seed, s.speed);
}

inline link::EmulatorOptions emulator_options(const LinkSetup& s) {
  link::EmulatorOptions o;
  o.speed = s.speed;
  o.watchdog = std::chrono::milliseconds(s.watchdog_ms);
  o.key = s.key();
  return o;
}

// A robot over a link: at `uri` (the real one, or `pfnav robot`), or, for "inproc", an emulator
// on a thread of this process with the run's world, body, faults and seed. Connects (InputError
// when nothing answers within 3 s); the emulator stops with the session.
class LinkSession {
 public:
  LinkSession(const supervisor::RunOptions& run, const std::string& uri, const LinkSetup& setup);
  ~LinkSession();
  LinkSession(const LinkSession&) = delete;
  LinkSession& operator=(const LinkSession&) = delete;
  supervisor::RobotPort& port();

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

// A mission over a link (a LinkSession); the run's result carries the link statistics.
supervisor::RunResult run_linked(supervisor::RunOptions o, const std::string& uri,
                                 const LinkSetup& setup);

}  // namespace pfnav::cli
