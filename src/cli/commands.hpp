#pragma once
// Each subcommand registers its options on the app and stores its outcome in `exit_code`.

#include <CLI/CLI.hpp>

namespace pfnav::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitIncomplete = 3;

void add_analyze_command(CLI::App& app, int& exit_code);
void add_fire_command(CLI::App& app, int& exit_code);
void add_fis_command(CLI::App& app, int& exit_code);
void add_world_command(CLI::App& app, int& exit_code);
void add_calibrate_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_batch_command(CLI::App& app, int& exit_code);
void add_replay_command(CLI::App& app, int& exit_code);
void add_robot_command(CLI::App& app, int& exit_code);
void add_serve_command(CLI::App& app, int& exit_code);

}  // namespace pfnav::cli
