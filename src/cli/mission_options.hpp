#pragma once
// Options several subcommands share: what to run (mission, world, body, faults, seed), and
// stopping cleanly on Ctrl-C or SIGTERM.

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::cli {

enum class MissionOptions { kAll, kBodyOnly };  // kBodyOnly: the robot's side (no --mission)

inline void add_mission_options(
    CLI::App& cmd, supervisor::RunOptions& o,
    const char* seed_help = "random seed: the same seed gives the same run",
    MissionOptions which = MissionOptions::kAll) {
  if (which == MissionOptions::kAll)
    cmd.add_option("--mission", o.mission,
                   "a mission file, or map (the default: the robust net navigating by its own map) "
                   "/ paper / paper-plus / robust / careful")
        ->capture_default_str();
  cmd.add_option("--world", o.world, "a world file, or a shipped world's name")
      ->capture_default_str();
  cmd.add_option("--body", o.body, "a body file, or bioloid / bioloid-ideal")
      ->capture_default_str();
  cmd.add_option("--faults", o.faults,
                 "a fault profile for the body: none / paper / harsh, or a file")
      ->capture_default_str();
  cmd.add_option("--seed", o.seed, seed_help)->capture_default_str()->check(non_negative_integer());
  if (which == MissionOptions::kAll)
    cmd.add_flag("--oracle-map", o.oracle_map,
                 "give the mission's map the world's true obstacles from the start (the oracle "
                 "that navigation is compared against; a mission with a 'map:' block)");
}

// Installs SIGINT and SIGTERM handlers (once) and tells whether either has come.
bool interrupted();

}  // namespace pfnav::cli
