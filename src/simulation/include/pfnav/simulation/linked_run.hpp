#pragma once
// A mission over a link (`pfnav run --link`, `pfnav batch --link inproc`, `pfnav serve --link`):
// the link's settings (fault profile, speed, watchdog, protocol, key), a session with a robot at
// a URI — the real one, `pfnav robot`, or, for "inproc", an emulator on a thread of this process
// with the run's world, body, faults and seed — and a run through it.

#include <memory>
#include <optional>
#include <string>

#include "pfnav/link/emulator.hpp"
#include "pfnav/link/link_faults.hpp"
#include "pfnav/link/link_key.hpp"
#include "pfnav/link/transport.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::supervisor {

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

// The transport with the setup's link faults on what it sends (none: as it is).
std::unique_ptr<link::Transport> with_faults(std::unique_ptr<link::Transport> t, const LinkSetup& s,
                                             std::uint64_t seed);
link::EmulatorOptions emulator_options(const LinkSetup& s);

// A robot over a link: at `uri` (the real one, or `pfnav robot`), or, for "inproc", an emulator
// on a thread of this process with the run's world, body, faults and seed. Connects (InputError
// when nothing answers within 3 s); the emulator stops with the session.
class LinkSession {
 public:
  LinkSession(const RunOptions& run, const std::string& uri, const LinkSetup& setup);
  ~LinkSession();
  LinkSession(const LinkSession&) = delete;
  LinkSession& operator=(const LinkSession&) = delete;
  RobotPort& port();

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

// A mission over a link (a LinkSession); the run's result carries the link statistics.
RunResult run_linked(RunOptions o, const std::string& uri, const LinkSetup& setup);

}  // namespace pfnav::supervisor
