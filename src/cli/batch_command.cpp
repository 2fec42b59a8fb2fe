// pfnav batch: many simulated missions (seeds seed, seed+1, ...) in parallel. The summary does
// not depend on --jobs; --out appends one JSON line per finished run, so that --resume can skip
// what is done after an interruption; --shard K/N runs every N-th seed only, for spreading a
// batch over machines; `pfnav batch merge FILE...` summarises the --out files of the shards.
// An --out file starts with the batch's parameters ({"pfnav_batch": {...}}): a resume or merge
// of runs made with other ones is refused, saying what differs; a batch holds an exclusive
// lock on its --out file while it writes.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "commands.hpp"
#include "link_setup.hpp"
#include "mission_options.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::cli {

namespace {

struct BatchOptions {
  supervisor::RunOptions run;
  int runs = 100;
  int jobs = 2;
  std::string link;  // "inproc": every run over an in-process link to its own emulator
  LinkSetup link_setup;
  bool json = false, resume = false;
  std::string out, shard;
};

// What a summary needs of one run (as run_json writes it).
struct Row {
  std::uint64_t seed = 0;
  std::string mission, world, outcome;
  bool success = false;
  int motions = 0, collisions = 0, falls = 0;
  double time_s = 0;
  double pose_error_m = -1;  // absent over a link (and in files of older versions)
};

Row row_of(const nlohmann::json& j) {
  return {j.at("seed").get<std::uint64_t>(), j.at("mission").get<std::string>(),
          j.at("world").get<std::string>(),  j.at("outcome").get<std::string>(),
          j.at("success").get<bool>(),       j.at("motions").get<int>(),
          j.at("collisions").get<int>(),     j.at("falls").get<int>(),
          j.at("sim_time_s").get<double>(),  j.value("pose_error_m", -1.0)};
}

bool same_result(const Row& a, const Row& b) {
  return a.mission == b.mission && a.world == b.world && a.outcome == b.outcome &&
         a.success == b.success && a.motions == b.motions && a.collisions == b.collisions &&
         a.falls == b.falls && a.time_s == b.time_s;
}

// What decides a run's result besides its seed: written first in an --out file.
nlohmann::json parameters_of(const BatchOptions& o) {
  nlohmann::json p{{"mission", o.run.mission},
                   {"world", o.run.world},
                   {"body", o.run.body},
                   {"faults", o.run.faults},
                   {"link", o.link}};
  if (o.run.oracle_map) p["oracle_map"] = true;  // (absent: the files of older versions match)
  if (!o.link.empty()) {
    p["link_faults"] = o.link_setup.faults;
    p["protocol"] = o.link_setup.protocol;
    p["speed"] = o.link_setup.speed;
    p["watchdog_ms"] = o.link_setup.watchdog_ms;
  }
  return p;
}

// "world 'config2' here, 'config1' in this batch; ..." — the keys whose values differ.
std::string differences(const nlohmann::json& file, const nlohmann::json& wanted) {
  std::string out;
  for (const auto& [key, value] : wanted.items()) {
    const auto there = file.contains(key) ? file[key] : nlohmann::json();
    if (there == value) continue;
    if (!out.empty()) out += "; ";
    out += key + " " + there.dump() + " there, " + value.dump() + " here";
  }
  for (const auto& [key, value] : file.items())
    if (!wanted.contains(key))
      out += (out.empty() ? "" : "; ") + key + " " + value.dump() + " there";
  return out;
}

struct ResultsFile {
  std::optional<nlohmann::json> parameters;  // none: written before pfnav recorded them
  std::map<std::uint64_t, Row> rows;
};

// An --out file; a line cut short by an interruption is skipped, a seed with two different
// results is an error.
ResultsFile read_results(const std::string& f) {
  std::ifstream in(f);
  if (!in) throw InputError(Diagnostic{f, {}, "batch", "cannot read the results file", {}});
  ResultsFile file;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      continue;
    }
    if (j.is_object() && j.contains("pfnav_batch")) {
      if (!file.parameters) file.parameters = j["pfnav_batch"];
      continue;
    }
    try {
      const auto r = row_of(j);
      const auto [it, fresh] = file.rows.emplace(r.seed, r);
      if (!fresh && !same_result(it->second, r))
        throw InputError(Diagnostic{f,
                                    {number, 1},
                                    "batch",
                                    "seed " + std::to_string(r.seed) +
                                        " appears again with another result (two batches wrote "
                                        "this file at once?)",
                                    {}});
    } catch (const nlohmann::json::exception&) {
    }
  }
  return file;
}

// The rows of several --out files, which must be of one batch (the same parameters, and the
// same result wherever they share a seed).
std::map<std::uint64_t, Row> merge_results(const std::vector<std::string>& files) {
  std::map<std::uint64_t, Row> rows;
  std::optional<nlohmann::json> parameters;
  std::string first;
  for (const auto& f : files) {
    const auto file = read_results(f);
    if (file.parameters) {
      if (parameters && *parameters != *file.parameters)
        throw InputError(Diagnostic{f,
                                    {},
                                    "batch",
                                    "its runs were made with other parameters than " + first +
                                        "'s: " + differences(*file.parameters, *parameters),
                                    {}});
      if (!parameters) first = f;
      parameters = file.parameters;
    }
    for (const auto& [seed, r] : file.rows) {
      if (!rows.empty() &&
          (rows.begin()->second.mission != r.mission || rows.begin()->second.world != r.world))
        throw InputError(Diagnostic{f,
                                    {},
                                    "batch",
                                    "mixes mission '" + r.mission + "' in world '" + r.world +
                                        "' with '" + rows.begin()->second.mission + "' in '" +
                                        rows.begin()->second.world + "'",
                                    {}});
      const auto [it, fresh] = rows.emplace(seed, r);
      if (!fresh && !same_result(it->second, r))
        throw InputError(Diagnostic{
            f,
            {},
            "batch",
            "seed " + std::to_string(seed) + " has another result than in the files before it",
            {}});
    }
  }
  return rows;
}

// An exclusive lock on the --out file for as long as the batch writes it.
class FileLock {
 public:
  explicit FileLock(const std::string& path)
      : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0) throw InputError(Diagnostic{path, {}, "io", "cannot open the file", {}});
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError(Diagnostic{path,
                                  {},
                                  "batch",
                                  "another pfnav batch is writing this file; wait for it, or "
                                  "use another --out",
                                  {}});
    }
  }
  ~FileLock() { ::close(fd_); }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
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

void print_summary(const std::map<std::uint64_t, Row>& rows, bool json) {
  if (rows.empty())
    throw InputError(Diagnostic{"<batch>", {}, "batch", "no runs to summarise", {}});
  int successes = 0, collisions = 0, falls = 0, collision_free = 0;
  std::map<std::string, int> outcomes;
  std::vector<int> motions;
  std::vector<double> times, pose_errors;
  for (const auto& [seed, r] : rows) {
    if (r.pose_error_m >= 0) pose_errors.push_back(r.pose_error_m);
    successes += r.success;
    collision_free += r.success && r.collisions == 0;
    collisions += r.collisions;
    falls += r.falls;
    ++outcomes[r.outcome];
    motions.push_back(r.motions);
    times.push_back(r.time_s);
  }
  std::sort(motions.begin(), motions.end());
  std::sort(times.begin(), times.end());
  std::sort(pose_errors.begin(), pose_errors.end());
  // The nearest-rank percentile of the end-of-mission pose errors.
  const auto pose_error = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(pose_errors.size())));
    return pose_errors[std::clamp<std::size_t>(k, 1, pose_errors.size()) - 1];
  };
  const int n = static_cast<int>(rows.size());
  const auto [lo, hi] = wilson95(successes, n);
  const double rate = static_cast<double>(successes) / n;
  const auto& first = rows.begin()->second;
  if (json) {
    nlohmann::ordered_json j;
    j["mission"] = first.mission;
    j["world"] = first.world;
    j["runs"] = n;
    j["successes"] = successes;
    j["success_rate"] = std::round(rate * 1e4) / 1e4;
    j["wilson95"] = {std::round(lo * 1e4) / 1e4, std::round(hi * 1e4) / 1e4};
    j["collision_free_successes"] = collision_free;
    j["collisions"] = collisions;
    j["falls"] = falls;
    j["median_motions"] = motions[motions.size() / 2];
    j["median_time_s"] = times[times.size() / 2];
    if (!pose_errors.empty()) {
      j["median_pose_error_m"] = std::round(pose_error(0.5) * 1000) / 1000;
      j["p95_pose_error_m"] = std::round(pose_error(0.95) * 1000) / 1000;
    }
    j["outcomes"] = outcomes;
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf(
      "%s in %s: %d of %d succeeded (%.1f %%, Wilson 95 %% [%.1f, %.1f]), %d without a "
      "collision; %d collisions, %d falls; median %d motions, %.1f s\n",
      first.mission.c_str(), first.world.c_str(), successes, n, 100 * rate, 100 * lo, 100 * hi,
      collision_free, collisions, falls, motions[motions.size() / 2], times[times.size() / 2]);
  if (!pose_errors.empty())
    std::printf("  pose error at the end: median %.3f m, p95 %.3f m\n", pose_error(0.5),
                pose_error(0.95));
  for (const auto& [k, v] : outcomes) std::printf("  %-22s %d\n", k.c_str(), v);
}

// "K/N" with 1 <= K <= N.
std::pair<int, int> parse_shard(const std::string& s) {
  int k = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 ||
      k < 1 || k > n)
    throw InputError(
        Diagnostic{"--shard", {}, "batch", "expected K/N with 1 <= K <= N, not '" + s + "'", {}});
  return {k, n};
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
  auto merge_files = std::make_shared<std::vector<std::string>>();
  auto merge_json = std::make_shared<bool>(false);
  auto* merge =
      cmd->add_subcommand("merge", "Summarise the --out files of several batches or shards.");
  merge->add_option("files", *merge_files, "--out files")->required()->check(CLI::ExistingFile);
  merge->add_flag("--json", *merge_json, "print the summary as JSON");
  merge->callback([merge_files, merge_json, &exit_code] {
    print_summary(merge_results(*merge_files), *merge_json);
    exit_code = kExitOk;
  });
  cmd->callback([o, cmd, &exit_code] {
    if (cmd->got_subcommand("merge")) return;
    if (o->resume && o->out.empty())
      throw InputError(Diagnostic{"--resume", {}, "batch", "--resume needs --out FILE", {}});
    const auto [shard, shards] = o->shard.empty() ? std::pair{1, 1} : parse_shard(o->shard);
    std::map<std::uint64_t, Row> rows;
    std::optional<FileLock> out_lock;
    if (!o->out.empty()) out_lock.emplace(o->out);
    const auto parameters = parameters_of(*o);
    bool write_parameters = true;
    if (!o->out.empty()) {
      std::error_code error;
      const bool written = std::filesystem::file_size(o->out, error) > 0 && !error;
      if (written && !o->resume)
        throw InputError(Diagnostic{o->out,
                                    {},
                                    "batch",
                                    "already has runs: --resume to go on with them, or another "
                                    "--out",
                                    {}});
      if (written) {
        auto file = read_results(o->out);
        if (!file.parameters)
          throw InputError(Diagnostic{o->out,
                                      {},
                                      "batch",
                                      "written without the batch's parameters (an older pfnav): "
                                      "it cannot be resumed safely; start another --out",
                                      {}});
        if (*file.parameters != parameters)
          throw InputError(Diagnostic{o->out,
                                      {},
                                      "batch",
                                      "its runs were made with other parameters: " +
                                          differences(*file.parameters, parameters),
                                      {}});
        rows = std::move(file.rows);
        write_parameters = false;
      }
    }
    std::vector<std::uint64_t> to_run;
    std::set<std::uint64_t> mine;
    for (int k = 0; k < o->runs; ++k) {
      if (k % shards != shard - 1) continue;
      const auto seed = o->run.seed + static_cast<std::uint64_t>(k);
      mine.insert(seed);
      if (!rows.count(seed)) to_run.push_back(seed);
    }
    for (auto it = rows.begin(); it != rows.end();)  // only this batch's seeds count
      it = mine.count(it->first) ? std::next(it) : rows.erase(it);
    std::ofstream out;
    if (!o->out.empty()) {
      // A line cut short by an interruption must not swallow the next one.
      bool needs_newline = false;
      if (std::ifstream tail(o->out, std::ios::binary | std::ios::ate); tail && tail.tellg() > 0) {
        tail.seekg(-1, std::ios::end);
        needs_newline = tail.get() != '\n';
      }
      out.open(o->out, std::ios::app);
      if (needs_newline) out << '\n';
      if (write_parameters) out << nlohmann::json{{"pfnav_batch", parameters}}.dump() << '\n';
      out << std::flush;
      if (!out) throw InputError(Diagnostic{o->out, {}, "io", "cannot append to the file", {}});
    }
    // The files are read once for the whole batch (a bad one fails here, before any run).
    if (o->link.empty() && !to_run.empty()) o->run.inputs = supervisor::load_inputs(o->run);
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex mutex;
    const auto worker = [&] {
      for (std::size_t k; (k = next++) < to_run.size();) {
        try {
          auto opts = o->run;
          opts.seed = to_run[k];
          const auto r = o->link.empty() ? supervisor::run_mission(opts)
                                         : run_linked(opts, o->link, o->link_setup);
          const auto line = supervisor::run_json(r);
          std::lock_guard lock(mutex);
          rows[r.seed] = row_of(nlohmann::json::parse(line));
          if (out.is_open()) out << line << '\n' << std::flush;
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!error) error = std::current_exception();
          next = to_run.size();
        }
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < std::min<int>(o->jobs, static_cast<int>(to_run.size())); ++j)
      threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (error) std::rethrow_exception(error);
    print_summary(rows, o->json);
    exit_code = kExitOk;
  });
}

}  // namespace pfnav::cli
