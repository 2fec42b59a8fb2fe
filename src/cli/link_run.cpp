// A mission over a link (pfnav run --link, pfnav batch --link inproc).

#include <atomic>
#include <thread>

#include "link_setup.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/linked_robot.hpp"
#include "pfnav/link/rc100_link.hpp"
#include "pfnav/robot/body.hpp"

namespace pfnav::cli {

// A mission over a link: to a robot (or `pfnav robot`) at `uri`, or, for "inproc", to an
// emulator on a thread of this process with the run's world, body, faults and seed.
supervisor::RunResult run_linked(supervisor::RunOptions o, const std::string& uri,
                                 const LinkSetup& setup) {
  std::unique_ptr<link::Transport> pc, robot_end;
  if (link::parse_uri(uri).scheme == "inproc") {
    auto [a, b] = link::make_inproc_pair();
    pc = std::move(a);
    robot_end = with_faults(std::move(b), setup, o.seed + 1);
  } else {
    pc = link::open_transport(uri, link::Role::kPc);
  }
  pc = with_faults(std::move(pc), setup, o.seed);
  std::atomic<bool> stop{false};
  std::thread emulator_thread;
  std::unique_ptr<robot::Body> body;
  const auto arena = supervisor::load_setup(o);
  if (robot_end) {
    body = std::make_unique<robot::Body>(arena.body, arena.world, o.seed);
    emulator_thread = std::thread([&] {
      if (setup.protocol == "rc100") {
        link::Rc100Emulator emulator(*robot_end, *body, setup.speed);
        emulator.serve(stop);
      } else {
        link::RobotEmulator emulator(*robot_end, *body, emulator_options(setup));
        emulator.serve(stop);
      }
    });
  }
  struct Join {  // the emulator stops however the run ends
    std::atomic<bool>& stop;
    std::thread& t;
    ~Join() {
      stop.store(true);
      if (t.joinable()) t.join();
    }
  } join{stop, emulator_thread};
  const auto no_answer = [&] {
    return InputError(Diagnostic{
        uri, {}, "link", "no robot answers (is `pfnav robot --listen " + uri + "` running?)", {}});
  };
  supervisor::RunResult r;
  if (setup.protocol == "rc100") {
    link::Rc100Robot rc100(*pc, arena.body.motion, setup.speed);
    if (!rc100.connect(std::chrono::seconds(3))) throw no_answer();
    o.robot = &rc100;
    r = supervisor::run_mission(o);
  } else {
    link::LinkedRobot linked(*pc, link::LinkOptions{}.scaled(setup.speed));
    if (!linked.connect(std::chrono::seconds(3))) throw no_answer();
    o.robot = &linked;
    r = supervisor::run_mission(o);
  }
  return r;
}

}  // namespace pfnav::cli
