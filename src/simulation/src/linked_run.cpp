#include "pfnav/simulation/linked_run.hpp"

#include <atomic>
#include <optional>
#include <thread>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/linked_robot.hpp"
#include "pfnav/link/rc100_link.hpp"
#include "pfnav/robot/body.hpp"

namespace pfnav::supervisor {

std::unique_ptr<link::Transport> with_faults(std::unique_ptr<link::Transport> t, const LinkSetup& s,
                                             std::uint64_t seed) {
  const auto faults = link::read_link_faults(s.faults);
  if (!faults.any()) return t;
  return std::make_unique<link::FaultyTransport>(std::move(t), faults, seed, s.speed);
}

link::EmulatorOptions emulator_options(const LinkSetup& s) {
  link::EmulatorOptions o;
  o.speed = s.speed;
  o.watchdog = std::chrono::milliseconds(s.watchdog_ms);
  o.key = s.key();
  return o;
}

struct LinkSession::Parts {
  std::unique_ptr<link::Transport> pc, robot_end;
  std::optional<SimulationSetup> arena;  // the emulator's body refers to its world
  std::unique_ptr<robot::Body> body;
  std::atomic<bool> stop{false};
  std::thread emulator;
  std::unique_ptr<RobotPort> port;
  ~Parts() {  // the emulator stops however the session ends
    stop.store(true);
    if (emulator.joinable()) emulator.join();
  }
};

LinkSession::LinkSession(const RunOptions& o, const std::string& uri, const LinkSetup& setup)
    : parts_(std::make_unique<Parts>()) {
  auto& p = *parts_;
  if (link::parse_uri(uri).scheme == "inproc") {
    auto [a, b] = link::make_inproc_pair();
    p.pc = std::move(a);
    p.robot_end = with_faults(std::move(b), setup, o.seed + 1);
  } else {
    p.pc = link::open_transport(uri, link::Role::kPc);
  }
  p.pc = with_faults(std::move(p.pc), setup, o.seed);
  p.arena = load_setup(o);
  const auto& arena = *p.arena;
  if (p.robot_end) {
    p.body = std::make_unique<robot::Body>(arena.body, arena.world, o.seed);
    const auto options = emulator_options(setup);  // here: a bad key file throws in this thread
    p.emulator = std::thread([&p, setup, options] {
      if (setup.protocol == "rc100") {
        link::Rc100Emulator emulator(*p.robot_end, *p.body, setup.speed);
        emulator.serve(p.stop);
      } else {
        link::RobotEmulator emulator(*p.robot_end, *p.body, options);
        emulator.serve(p.stop);
      }
    });
  }
  bool connected = false;
  if (setup.protocol == "rc100") {
    auto rc100 = std::make_unique<link::Rc100Robot>(*p.pc, arena.body.motion, setup.speed);
    connected = rc100->connect(std::chrono::seconds(3));
    p.port = std::move(rc100);
  } else {
    auto options = link::LinkOptions{}.scaled(setup.speed);
    options.key = setup.key();
    auto linked = std::make_unique<link::LinkedRobot>(*p.pc, options);
    connected = linked->connect(std::chrono::seconds(3));
    p.port = std::move(linked);
  }
  if (!connected)
    throw InputError(Diagnostic{
        uri,
        {},
        "link",
        "no robot opened a session within 3 s",
        "is `pfnav robot --listen " + uri +
            "` running, with the same --link-key? A robot serves one PC at a time: it takes a new "
            "one once the last has been silent for its watchdog time"});
}

LinkSession::~LinkSession() = default;

RobotPort& LinkSession::port() {
  return *parts_->port;
}

RunResult run_linked(RunOptions o, const std::string& uri, const LinkSetup& setup) {
  LinkSession session(o, uri, setup);
  o.robot = &session.port();
  return run_mission(o);
}

}  // namespace pfnav::supervisor
