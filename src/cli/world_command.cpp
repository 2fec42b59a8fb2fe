// pfnav world show WORLD --svg FILE: a scaled drawing of an arena (and its validation);
// pfnav world generate --kind K --seed N [--size WxH]: a random arena of a kind.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <tuple>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/world/generator.hpp"
#include "pfnav/world/svg.hpp"
#include "pfnav/world/world.hpp"
#include "written_file.hpp"

namespace pfnav::cli {

namespace {

// "4x3", "2.5X1.9": width and height in metres.
std::pair<double, double> parse_size(const std::string& text) {
  double w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X'))
    throw UsageError("--size", "a size is WIDTHxHEIGHT in metres (e.g. 4x3), not '" + text + "'");
  return {w, h};
}

void add_generate_command(CLI::App& world, int& exit_code) {
  struct Options {
    std::string kind, size, out;
    std::uint64_t seed = 1;
  };
  auto o = std::make_shared<Options>();
  auto* generate = world.add_subcommand(
      "generate",
      "Write a random arena of a kind: valid (start free, target reachable), doorways at least "
      "twice the body's width, the target hidden from the start; the same seed, the same world.");
  generate
      ->add_option("--kind", o->kind, std::string("the arena's kind: ") + world::world_kind_names())
      ->required();
  generate->add_option("--seed", o->seed, "which world of the kind")->check(non_negative_integer());
  generate->add_option("--size", o->size,
                       "WIDTHxHEIGHT in metres (default 2x1.9, the paper's arena)");
  generate->add_option("--out", o->out, "the world file to write (default: standard output)");
  generate->callback([o, &exit_code] {
    const auto kind = world::world_kind(o->kind);
    if (!kind)
      throw UsageError("--kind",
                       "unknown kind '" + o->kind + "' (known: " + world::world_kind_names() + ")");
    world::GeneratorOptions g;
    g.kind = *kind;
    g.seed = o->seed;
    if (!o->size.empty()) std::tie(g.width, g.height) = parse_size(o->size);
    const std::string yaml = world::generate_world(g);
    if (o->out.empty()) {
      std::fwrite(yaml.data(), 1, yaml.size(), stdout);
    } else {
      write_text_file(o->out, yaml);
      say_written(o->out);
    }
    exit_code = kExitOk;
  });
}

}  // namespace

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
      write_text_file(*svg, world::world_svg(w));
      say_written(*svg);
    }
    exit_code = kExitOk;
  });
  add_generate_command(*world, exit_code);
}

}  // namespace pfnav::cli
