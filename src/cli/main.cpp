#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/common/text.hpp"

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t k = 0; k <= b.size(); ++k) row[k] = k;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0]++;
    for (std::size_t k = 1; k <= b.size(); ++k) {
      const std::size_t above = row[k];
      row[k] = std::min({row[k] + 1, row[k - 1] + 1, diagonal + (a[i - 1] == b[k - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// "pfnav anlyze": the subcommand it was probably meant to be, or nothing.
std::string suggestion(const CLI::App& app, const std::string& word) {
  std::string best;
  std::size_t best_distance = 3;  // at most two edits away
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const auto d = edit_distance(word, sub->get_name());
    if (d < best_distance) {
      best_distance = d;
      best = sub->get_name();
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pfnav: a Petri net supervisor with fuzzy navigation for humanoid robots"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pfnav 0.1.0");
  int exit_code = pfnav::cli::kExitOk;
  pfnav::cli::add_analyze_command(app, exit_code);
  pfnav::cli::add_fire_command(app, exit_code);
  pfnav::cli::add_net_command(app, exit_code);
  pfnav::cli::add_check_command(app, exit_code);
  pfnav::cli::add_verify_command(app, exit_code);
  pfnav::cli::add_fis_command(app, exit_code);
  pfnav::cli::add_world_command(app, exit_code);
  pfnav::cli::add_calibrate_command(app, exit_code);
  pfnav::cli::add_run_command(app, exit_code);
  pfnav::cli::add_batch_command(app, exit_code);
  pfnav::cli::add_replay_command(app, exit_code);
  pfnav::cli::add_robot_command(app, exit_code);
  pfnav::cli::add_serve_command(app, exit_code);
  pfnav::cli::add_mission_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const auto known = [&](const std::string& name) {
      const auto subs =
          app.get_subcommands([&](const CLI::App* sub) { return sub->check_name(name); });
      return !subs.empty();
    };
    if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
      const auto near = suggestion(app, argv[1]);
      std::cerr << "pfnav: error: unknown command '" << pfnav::printable(argv[1]) << "'"
                << (near.empty() ? "" : "; did you mean '" + near + "'?") << "\n"
                << "Run with --help for the commands.\n";
      return pfnav::cli::kExitBadInput;
    }
    return app.exit(e) == 0 ? 0 : pfnav::cli::kExitBadInput;
  } catch (const pfnav::InputError& e) {
    std::cerr << e.what() << "\n";
    return pfnav::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pfnav: internal error: " << e.what() << "\n";
    return pfnav::cli::kExitInternal;
  }
  return exit_code;
}
