// pfnav run: one simulated mission.

#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "link_setup.hpp"
#include "mission_options.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "serve_live.hpp"
#include "written_file.hpp"

namespace pfnav::cli {

void add_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<supervisor::RunOptions>();
  auto json = std::make_shared<bool>(false);
  auto svg = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "run", "Run one simulated mission: the Petri net supervisor drives the simulated robot.");
  add_mission_options(*cmd, *o);
  cmd->add_option("--log", o->log_path, "write one JSON line per control cycle to FILE");
  cmd->add_option("--svg", *svg, "draw the trajectory, coloured by Petri net place");
  cmd->add_flag("--json", *json, "print the result as JSON");
  auto uri = std::make_shared<std::string>();
  auto link_setup = std::make_shared<LinkSetup>();
  cmd->add_option("--link", *uri,
                  "drive a robot over a link instead: udp://HOST:PORT, serial:///dev/X?baud=N, "
                  "or inproc (an emulator in this process)");
  add_link_options(*cmd, *link_setup);
  auto ui = std::make_shared<bool>(false);
  auto ui_port = std::make_shared<int>(8080);
  cmd->add_flag("--ui", *ui, "run it live in the monitor's dashboard instead (pfnav serve)");
  cmd->add_option("--ui-port", *ui_port, "the dashboard's port with --ui (0: any free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->callback([o, json, svg, uri, link_setup, ui, ui_port, &exit_code] {
    o->map_picture = !svg->empty();
    if (*ui) {
      monitor::ServerOptions server;
      server.port = *ui_port;
      serve_live(*o, server, link_setup->speed, true, *uri, link_setup.get());
      exit_code = kExitOk;
      return;
    }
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
      write_text_file(
          *svg, supervisor::run_svg(r, world::read_world_file(world::resolve_world(o->world))));
      say_written(*svg);
    }
    say_written(o->log_path);
    exit_code = r.success ? kExitOk : kExitIncomplete;
  });
}

}  // namespace pfnav::cli
