#include <exception>
#include <iostream>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pfnav: a Petri net supervisor with fuzzy navigation for humanoid robots"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pfnav 0.1.0");
  int exit_code = pfnav::cli::kExitOk;
  pfnav::cli::add_analyze_command(app, exit_code);
  pfnav::cli::add_fire_command(app, exit_code);
  pfnav::cli::add_fis_command(app, exit_code);
  pfnav::cli::add_world_command(app, exit_code);
  pfnav::cli::add_calibrate_command(app, exit_code);
  pfnav::cli::add_run_command(app, exit_code);
  pfnav::cli::add_batch_command(app, exit_code);
  pfnav::cli::add_replay_command(app, exit_code);
  pfnav::cli::add_robot_command(app, exit_code);
  pfnav::cli::add_serve_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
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
