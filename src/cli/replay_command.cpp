// pfnav replay LOG: re-executes a run log's inputs through the supervisor.

#include <memory>

#include "commands.hpp"
#include "pfnav/simulation/replay.hpp"

namespace pfnav::cli {

void add_replay_command(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Feed a run log (pfnav run --log) back through the supervisor and check that every "
      "decision comes out the same.");
  cmd->add_option("log", *path, "the run log")->required()->check(CLI::ExistingFile);
  cmd->callback([path, &exit_code] {
    const auto r = supervisor::replay_log(*path);
    if (r.matches) {
      std::printf("%s: %d cycles of the %s mission replayed, every decision the same (%s)\n",
                  path->c_str(), r.cycles, r.mission.c_str(), r.outcome.c_str());
      exit_code = kExitOk;
    } else {
      std::printf("%s: %s\n", path->c_str(), r.mismatch.c_str());
      exit_code = kExitIncomplete;
    }
  });
}

}  // namespace pfnav::cli
