#pragma once
// Many missions over consecutive seeds (Monte Carlo), on a pool of threads: the summary (success
// rate with its Wilson interval, collisions, falls, median motions and time, pose error
// percentiles, outcomes) does not depend on the thread count. An --out file gets one JSON line
// per finished run after a header with the batch's parameters, so that a batch can resume after
// an interruption and shards of one batch can be merged; a resume or merge of runs made with
// other parameters is refused, saying what differs. `pfnav batch` is this, parsed and printed.

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pfnav/simulation/linked_run.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::supervisor {

// What a summary keeps of one run (as run_json writes it).
struct BatchRow {
  std::uint64_t seed = 0;
  std::string mission, world, outcome;
  bool success = false;
  int motions = 0, collisions = 0, falls = 0;
  double time_s = 0;
  double pose_error_m = -1;  // absent over a link (and in files of older versions)
};

struct BatchSummary {
  std::string mission, world;
  int runs = 0, successes = 0, collision_free_successes = 0, collisions = 0, falls = 0;
  double success_rate = 0;
  std::pair<double, double> wilson95{0, 1};
  int median_motions = 0;
  double median_time_s = 0;
  std::optional<double> median_pose_error_m, p95_pose_error_m;  // none over a link
  std::map<std::string, int> outcomes;
};

// Every run of a batch over a link to its own robot (`pfnav batch --link inproc`).
struct BatchLink {
  std::string uri = "inproc";  // each run a LinkSession at this URI (run_linked)
  LinkSetup setup;
};

// How far a batch has got: called after each finished run, from the thread that ran it (one
// call at a time).
struct BatchProgress {
  int done = 0;     // runs finished, those an --out file had already included
  int total = 0;    // runs in this batch (this shard's)
  int resumed = 0;  // of `done`, those the --out file had
  double elapsed_s = 0;
  // Runs a second since the batch started, and the seconds left at that rate (0 before a run).
  double rate() const { return elapsed_s > 0 ? (done - resumed) / elapsed_s : 0; }
  double eta_s() const { return rate() > 0 ? (total - done) / rate() : 0; }
};

struct BatchSpec {
  RunOptions run;  // seed: the first; run k uses seed + k
  int runs = 100;
  int jobs = 2;
  int shard = 1, shards = 1;  // run only the seeds seed + k with k % shards == shard - 1
  std::string out;            // append one JSON line per finished run ("": none)
  bool resume = false;        // skip the seeds `out` has already, and count them
  // Every run over a link (run_linked); its settings are recorded in the out file's header and
  // compared on resume and merge, as the RunOptions are.
  std::optional<BatchLink> link;
  // How one run is made (default: run_linked with `link`, or run_mission, its files read once
  // for the batch). Called from several threads at once.
  std::function<RunResult(const RunOptions&)> run_one;
  // What else decides a run_one's results: recorded in the out file's header and compared on
  // resume (the link's settings are added to it).
  nlohmann::json extra_parameters = nlohmann::json::object();
  std::function<void(const BatchProgress&)> on_progress;  // none: quiet
};

// Runs the batch (InputError for a bad file, a refused resume, an out file another batch
// writes; the first run's exception otherwise).
BatchSummary run_batch(BatchSpec spec);

// The runs of several out files of one batch (its shards), summarised; InputError when they
// are not of one batch.
BatchSummary merge_batches(const std::vector<std::string>& files);

// InputError "no runs to summarise" when empty.
BatchSummary summarize(const std::map<std::uint64_t, BatchRow>& rows);

// Wilson score interval for a proportion, 95 %.
std::pair<double, double> wilson95(int successes, int n);

std::string summary_json(const BatchSummary& s);  // one line, `pfnav batch --json`'s contract
std::string summary_text(const BatchSummary& s);  // what `pfnav batch` prints

}  // namespace pfnav::supervisor
