// pfnav batch: many simulated missions (seeds seed, seed+1, ...) in parallel; the summary does
// not depend on --jobs.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/supervisor/simulation.hpp"

namespace pfnav::cli {

namespace {

struct BatchOptions {
  supervisor::RunOptions run;
  int runs = 100;
  int jobs = 2;
  bool json = false;
};

// Wilson score interval for a proportion, 95 %.
std::pair<double, double> wilson95(int successes, int n) {
  if (n == 0) return {0, 1};
  const double z = 1.959963984540054, p = static_cast<double>(successes) / n;
  const double denom = 1 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace

void add_batch_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BatchOptions>();
  auto* cmd = app.add_subcommand("batch", "Run many simulated missions (Monte Carlo over seeds).");
  cmd->add_option("--mission", o->run.mission, "a mission file, or paper / robust")
      ->capture_default_str();
  cmd->add_option("--world", o->run.world, "a world file, or a shipped world's name")
      ->capture_default_str();
  cmd->add_option("--body", o->run.body, "a body file, or bioloid / bioloid-ideal")
      ->capture_default_str();
  cmd->add_option("--faults", o->run.faults, "a fault profile file, or none / paper / harsh")
      ->capture_default_str();
  cmd->add_option("--seed", o->run.seed, "the first seed; run k uses seed + k")
      ->capture_default_str();
  cmd->add_option("--runs", o->runs, "how many missions")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--jobs", o->jobs, "threads")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_flag("--json", o->json, "print the summary as JSON");
  cmd->callback([o, &exit_code] {
    std::vector<supervisor::RunResult> results(static_cast<std::size_t>(o->runs));
    std::atomic<int> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    const auto worker = [&] {
      for (int k; (k = next++) < o->runs;) {
        try {
          auto opts = o->run;
          opts.seed = o->run.seed + static_cast<std::uint64_t>(k);
          auto r = supervisor::run_mission(opts);
          r.trajectory.clear();
          r.marks.clear();
          results[static_cast<std::size_t>(k)] = std::move(r);
        } catch (...) {
          std::lock_guard lock(error_mutex);
          if (!error) error = std::current_exception();
          next = o->runs;
        }
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < std::min(o->jobs, o->runs); ++j) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (error) std::rethrow_exception(error);
    int successes = 0, collisions = 0, falls = 0, collision_free = 0;
    std::map<std::string, int> outcomes;
    std::vector<int> motions;
    std::vector<double> times;
    for (const auto& r : results) {
      successes += r.success;
      collision_free += r.success && r.collisions == 0;
      collisions += r.collisions;
      falls += r.falls;
      ++outcomes[r.outcome];
      motions.push_back(r.motions);
      times.push_back(r.sim_time_s);
    }
    std::sort(motions.begin(), motions.end());
    std::sort(times.begin(), times.end());
    const auto [lo, hi] = wilson95(successes, o->runs);
    const double rate = static_cast<double>(successes) / o->runs;
    if (o->json) {
      std::printf(
          "{ \"mission\": \"%s\", \"world\": \"%s\", \"runs\": %d, \"successes\": %d, "
          "\"success_rate\": %.4f, \"wilson95\": [%.4f, %.4f], \"collision_free_successes\": %d, "
          "\"collisions\": %d, \"falls\": %d, \"median_motions\": %d, \"median_time_s\": %.1f, "
          "\"outcomes\": {",
          results[0].mission.c_str(), results[0].world.c_str(), o->runs, successes, rate, lo, hi,
          collision_free, collisions, falls, motions[motions.size() / 2], times[times.size() / 2]);
      bool first = true;
      for (const auto& [k, v] : outcomes) {
        std::printf("%s\"%s\": %d", first ? "" : ", ", k.c_str(), v);
        first = false;
      }
      std::printf("} }\n");
    } else {
      std::printf(
          "%s in %s: %d of %d succeeded (%.1f %%, Wilson 95 %% [%.1f, %.1f]), %d without a "
          "collision; %d collisions, %d falls; median %d motions, %.1f s\n",
          results[0].mission.c_str(), results[0].world.c_str(), successes, o->runs, 100 * rate,
          100 * lo, 100 * hi, collision_free, collisions, falls, motions[motions.size() / 2],
          times[times.size() / 2]);
      for (const auto& [k, v] : outcomes) std::printf("  %-22s %d\n", k.c_str(), v);
    }
    exit_code = kExitOk;
  });
}

}  // namespace pfnav::cli
