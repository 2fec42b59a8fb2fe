#pragma once
// Each subcommand registers its options on the app and stores its outcome in `exit_code`.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <thread>

namespace pfnav::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitIncomplete = 3;
inline constexpr int kExitPropertyFails = 4;  // pfnav verify: a property does not hold

// An unsigned option's text: digits only (CLI11 reads "-1" into an unsigned as 2^64 - 1).
inline CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](const std::string& text) {
        if (text.empty() || text.size() > 19 ||
            text.find_first_not_of("0123456789") != std::string::npos)
          return std::string("a whole number from 0 to 9999999999999999999, not '" + text + "'");
        return std::string();
      },
      "UINT");
}

// --max-states and --max-seconds of the commands that search a state space (check, verify).
// Threads for a state-space exploration: the cores this process may use.
inline unsigned available_cores() {
  return std::max(1u, std::thread::hardware_concurrency());
}
// `--jobs`. `analyze` explores on every core by default; `check` and `verify` on one, because
// their search shows each new marking to the queries on one thread, which a second thread does
// not make faster (bench/RESULTS.md).
inline void add_jobs_option(CLI::App& cmd, unsigned& jobs, const std::string& default_text) {
  cmd.add_option("--jobs", jobs,
                 "threads that explore the state space (default: " + default_text +
                     "); the markings, their numbering and every answer are the same for any")
      ->check(CLI::Range(1u, 256u));
}

inline void add_search_limits(CLI::App& cmd, std::uint64_t& max_states, double& max_seconds) {
  cmd.add_option("--max-states", max_states, "stop a search after this many markings")
      ->check(non_negative_integer())
      ->capture_default_str();
  cmd.add_option("--max-seconds", max_seconds, "stop a search after this long")
      ->check(CLI::Range(0.001, 1e7))
      ->capture_default_str();
}

void add_analyze_command(CLI::App& app, int& exit_code);
void add_fire_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_verify_command(CLI::App& app, int& exit_code);
void add_fis_command(CLI::App& app, int& exit_code);
void add_world_command(CLI::App& app, int& exit_code);
void add_calibrate_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_batch_command(CLI::App& app, int& exit_code);
void add_replay_command(CLI::App& app, int& exit_code);
void add_robot_command(CLI::App& app, int& exit_code);
void add_serve_command(CLI::App& app, int& exit_code);
void add_mission_command(CLI::App& app, int& exit_code);
void add_net_command(CLI::App& app, int& exit_code);

}  // namespace pfnav::cli
