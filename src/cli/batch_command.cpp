// pfnav batch: many simulated missions (seeds seed, seed+1, ...) in parallel
// (supervisor::run_batch, pfnav/simulation/batch.hpp; this file parses and prints). The summary
// does not depend on --jobs; --out appends one JSON line per finished run, so that --resume can
// skip what is done after an interruption; --shard K/N runs every N-th seed only, for spreading a
// batch over machines; `pfnav batch merge FILE...` summarises the --out files of the shards.
// An --out file starts with the batch's parameters ({"pfnav_batch": {...}}): a resume or merge
// of runs made with other ones is refused, saying what differs; a batch holds an exclusive
// lock on its --out file while it writes.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "link_setup.hpp"
#include "mission_options.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/simulation/batch.hpp"
#include "written_file.hpp"

namespace pfnav::cli {

namespace {

struct BatchOptions {
  supervisor::RunOptions run;
  int runs = 100;
  int jobs = 2;
  std::string link;  // "inproc": every run over an in-process link to its own emulator
  LinkSetup link_setup;
  bool json = false, resume = false, progress = false;
  std::string out, shard;
};

void print_summary(const supervisor::BatchSummary& s, bool json) {
  if (json)
    std::cout << supervisor::summary_json(s) << "\n";
  else
    std::fputs(supervisor::summary_text(s).c_str(), stdout);
}

// "K/N" with 1 <= K <= N.
std::pair<int, int> parse_shard(const std::string& s) {
  int k = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 ||
      k < 1 || k > n)
    throw UsageError("--shard", "expected K/N with 1 <= K <= N, not '" + s + "'");
  return {k, n};
}

// "37/100 runs, 52.1/s, 1 s left" on stderr: over itself on a terminal (at most ten times a
// second), else a line a second; the last always, then a new line.
class ProgressLine {
 public:
  explicit ProgressLine(bool terminal) : terminal_(terminal) {}
  void operator()(const supervisor::BatchProgress& p) {
    const bool last = p.done >= p.total;
    const double every = terminal_ ? 0.1 : 1.0;
    if (!last && p.elapsed_s - shown_s_ < every) return;
    shown_s_ = p.elapsed_s;
    std::fprintf(stderr, "%sbatch: %d/%d runs, %.1f/s, %s%s", terminal_ ? "\r" : "", p.done,
                 p.total, p.rate(), left(p).c_str(), terminal_ ? "\033[K" : "\n");
    if (last && terminal_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  static std::string left(const supervisor::BatchProgress& p) {
    if (p.done >= p.total) return "done in " + seconds(p.elapsed_s);
    if (p.rate() <= 0) return "";
    return seconds(p.eta_s()) + " left";
  }
  static std::string seconds(double s) {
    char text[32];
    if (s < 120)
      std::snprintf(text, sizeof text, "%.0f s", s);
    else
      std::snprintf(text, sizeof text, "%.0f min %02.0f s", std::floor(s / 60), std::fmod(s, 60));
    return text;
  }

  bool terminal_;
  double shown_s_ = -1;
};

supervisor::BatchSpec spec_of(const BatchOptions& o) {
  supervisor::BatchSpec spec;
  spec.run = o.run;
  spec.runs = o.runs;
  spec.jobs = o.jobs;
  std::tie(spec.shard, spec.shards) = o.shard.empty() ? std::pair{1, 1} : parse_shard(o.shard);
  spec.out = o.out;
  spec.resume = o.resume;
  if (!o.link.empty()) spec.link = supervisor::BatchLink{o.link, o.link_setup};
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  if (o.progress || terminal) spec.on_progress = ProgressLine(terminal);
  return spec;
}

}  // namespace

void add_batch_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BatchOptions>();
  auto* cmd = app.add_subcommand("batch", "Run many simulated missions (Monte Carlo over seeds).");
  add_mission_options(*cmd, o->run, "the first seed; run k uses seed + k");
  cmd->add_option("--runs", o->runs, "how many missions")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--jobs", o->jobs, "threads")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--link", o->link,
                  "inproc: run every mission over an in-process link to its own robot emulator "
                  "(in real time divided by --speed)")
      ->check(CLI::IsMember({"inproc"}));
  add_link_options(*cmd, o->link_setup);
  cmd->add_option("--out", o->out, "append one JSON line per finished run to FILE");
  cmd->add_flag("--resume", o->resume, "skip the seeds FILE (--out) already has, and count them");
  cmd->add_option("--shard", o->shard, "K/N: run only seeds seed+k with k % N == K-1");
  cmd->add_flag("--json", o->json, "print the summary as JSON");
  cmd->add_flag("--progress", o->progress,
                "show runs done, rate and time left on stderr (the default when it is a terminal)");
  auto merge_files = std::make_shared<std::vector<std::string>>();
  auto merge_json = std::make_shared<bool>(false);
  auto* merge =
      cmd->add_subcommand("merge", "Summarise the --out files of several batches or shards.");
  merge->add_option("files", *merge_files, "--out files")->required()->check(CLI::ExistingFile);
  merge->add_flag("--json", *merge_json, "print the summary as JSON");
  merge->callback([merge_files, merge_json, &exit_code] {
    print_summary(supervisor::merge_batches(*merge_files), *merge_json);
    exit_code = kExitOk;
  });
  cmd->callback([o, cmd, &exit_code] {
    if (cmd->got_subcommand("merge")) return;
    print_summary(supervisor::run_batch(spec_of(*o)), o->json);
    say_written(o->out);
    exit_code = kExitOk;
  });
}

}  // namespace pfnav::cli
