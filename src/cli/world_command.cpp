// pfnav world show WORLD --svg FILE: a scaled drawing of an arena (and its validation).

#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/world/svg.hpp"
#include "pfnav/world/world.hpp"

namespace pfnav::cli {

void add_world_command(CLI::App& app, int& exit_code) {
  auto* world = app.add_subcommand("world", "Arenas: world files (YAML) and ROS maps.");
  world->require_subcommand(1);
  auto name = std::make_shared<std::string>();
  auto svg = std::make_shared<std::string>();
  auto* show = world->add_subcommand(
      "show", "Check a world file and draw it: prints a summary; --svg writes the drawing.");
  show->add_option("world", *name, "a world file, or a shipped world's name (e.g. config1)")
      ->required();
  show->add_option("--svg", *svg, "the SVG file to write");
  show->callback([name, svg, &exit_code] {
    const auto path = world::resolve_world(*name);
    const auto w = world::read_world_file(path);
    std::printf(
        "%s: %s, %.2f m x %.2f m, %zu obstacles, target at (%.2f, %.2f), start (%.2f, "
        "%.2f) heading %.0f deg\n",
        path.c_str(), w.name().c_str(), w.width(), w.height(), w.obstacles().size(),
        w.target().center.x, w.target().center.y, w.start().x, w.start().y,
        w.start().heading * 180.0 / 3.14159265358979323846);
    if (!svg->empty()) {
      std::ofstream out(*svg, std::ios::binary);
      out << world::world_svg(w);
      if (!out) throw InputError(Diagnostic{*svg, {}, "io", "cannot write file", {}});
    }
    exit_code = kExitOk;
  });
}

}  // namespace pfnav::cli
