// pfnav run: one simulated mission.

#include <fstream>
#include <iostream>
#include <memory>

#include <atomic>
#include <thread>

#include "commands.hpp"
#include "link_setup.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/linked_robot.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/supervisor/simulation.hpp"

namespace pfnav::cli {

namespace {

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
      link::RobotEmulator emulator(*robot_end, *body, emulator_options(setup));
      emulator.serve(stop);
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
  link::LinkedRobot linked(*pc, link::LinkOptions{}.scaled(setup.speed));
  if (!linked.connect(std::chrono::seconds(3)))
    throw InputError(Diagnostic{
        uri, {}, "link", "no robot answers (is `pfnav robot --listen " + uri + "` running?)", {}});
  o.robot = &linked;
  auto r = supervisor::run_mission(o);
  r.link = linked.stats().named();
  return r;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<supervisor::RunOptions>();
  auto json = std::make_shared<bool>(false);
  auto svg = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "run", "Run one simulated mission: the Petri net supervisor drives the simulated robot.");
  cmd->add_option("--mission", o->mission, "a mission file, or paper / robust / careful")
      ->capture_default_str();
  cmd->add_option("--world", o->world, "a world file, or a shipped world's name")
      ->capture_default_str();
  cmd->add_option("--body", o->body, "a body file, or bioloid / bioloid-ideal")
      ->capture_default_str();
  cmd->add_option("--faults", o->faults, "a fault profile file, or none / paper / harsh")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "random seed: the same seed gives the same run")
      ->capture_default_str();
  cmd->add_option("--log", o->log_path, "write one JSON line per control cycle to FILE");
  cmd->add_option("--svg", *svg, "draw the trajectory, coloured by Petri net place");
  cmd->add_flag("--json", *json, "print the result as JSON");
  auto uri = std::make_shared<std::string>();
  auto link_setup = std::make_shared<LinkSetup>();
  cmd->add_option("--link", *uri,
                  "drive a robot over a link instead: udp://HOST:PORT, serial:///dev/X?baud=N, "
                  "or inproc (an emulator in this process)");
  add_link_options(*cmd, *link_setup);
  cmd->callback([o, json, svg, uri, link_setup, &exit_code] {
    const auto r = uri->empty() ? supervisor::run_mission(*o) : run_linked(*o, *uri, *link_setup);
    if (*json) {
      std::cout << supervisor::run_json(r) << "\n";
    } else {
      std::printf(
          "%s in %s, seed %llu: %s after %d motions, %.1f s, %.2f m walked, %d collisions, "
          "%d falls, %zu transitions fired\n",
          r.mission.c_str(), r.world.c_str(), static_cast<unsigned long long>(r.seed),
          r.outcome.c_str(), r.motions, r.sim_time_s, r.path_m, r.collisions, r.falls,
          r.fired.size());
    }
    if (!svg->empty()) {
      std::ofstream out(*svg, std::ios::binary);
      out << supervisor::run_svg(r, world::read_world_file(world::resolve_world(o->world)));
      if (!out) throw InputError(Diagnostic{*svg, {}, "io", "cannot write file", {}});
    }
    exit_code = r.success ? kExitOk : kExitIncomplete;
  });
}

}  // namespace pfnav::cli
