#include "pfnav/simulation/batch.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav::supervisor {

namespace {

BatchRow row_of(const nlohmann::json& j) {
  return {j.at("seed").get<std::uint64_t>(), j.at("mission").get<std::string>(),
          j.at("world").get<std::string>(),  j.at("outcome").get<std::string>(),
          j.at("success").get<bool>(),       j.at("motions").get<int>(),
          j.at("collisions").get<int>(),     j.at("falls").get<int>(),
          j.at("sim_time_s").get<double>(),  j.value("pose_error_m", -1.0)};
}

bool same_result(const BatchRow& a, const BatchRow& b) {
  return a.mission == b.mission && a.world == b.world && a.outcome == b.outcome &&
         a.success == b.success && a.motions == b.motions && a.collisions == b.collisions &&
         a.falls == b.falls && a.time_s == b.time_s;
}

// What decides a run's result besides its seed: written first in an out file.
nlohmann::json parameters_of(const BatchSpec& s) {
  nlohmann::json p{{"mission", s.run.mission},
                   {"world", s.run.world},
                   {"body", s.run.body},
                   {"faults", s.run.faults},
                   {"link", ""}};
  if (s.run.oracle_map) p["oracle_map"] = true;  // (absent: the files of older versions match)
  if (s.link) {
    p["link"] = s.link->uri;
    p["link_faults"] = s.link->setup.faults;
    p["protocol"] = s.link->setup.protocol;
    p["speed"] = s.link->setup.speed;
    p["watchdog_ms"] = s.link->setup.watchdog_ms;
  }
  for (const auto& [key, value] : s.extra_parameters.items()) p[key] = value;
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
  std::map<std::uint64_t, BatchRow> rows;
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
std::map<std::uint64_t, BatchRow> merge_results(const std::vector<std::string>& files) {
  std::map<std::uint64_t, BatchRow> rows;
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

// The seeds a spec's shard holds.
std::vector<std::uint64_t> seeds_of(const BatchSpec& s) {
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < s.runs; ++k)
    if (k % s.shards == s.shard - 1) seeds.push_back(s.run.seed + static_cast<std::uint64_t>(k));
  return seeds;
}

// The out file opened for appending, its header written when it is new; the rows it already
// holds when the batch resumes it.
std::map<std::uint64_t, BatchRow> open_out(const BatchSpec& s, std::ofstream& out) {
  std::map<std::uint64_t, BatchRow> rows;
  const auto parameters = parameters_of(s);
  bool write_parameters = true;
  std::error_code error;
  const bool written = std::filesystem::file_size(s.out, error) > 0 && !error;
  if (written && !s.resume)
    throw InputError(Diagnostic{
        s.out, {}, "batch", "already has runs: --resume to go on with them, or another --out", {}});
  if (written) {
    auto file = read_results(s.out);
    if (!file.parameters)
      throw InputError(Diagnostic{s.out,
                                  {},
                                  "batch",
                                  "written without the batch's parameters (an older pfnav): it "
                                  "cannot be resumed safely; start another --out",
                                  {}});
    if (*file.parameters != parameters)
      throw InputError(Diagnostic{
          s.out,
          {},
          "batch",
          "its runs were made with other parameters: " + differences(*file.parameters, parameters),
          {}});
    rows = std::move(file.rows);
    write_parameters = false;
  }
  // A line cut short by an interruption must not swallow the next one.
  bool needs_newline = false;
  if (std::ifstream tail(s.out, std::ios::binary | std::ios::ate); tail && tail.tellg() > 0) {
    tail.seekg(-1, std::ios::end);
    needs_newline = tail.get() != '\n';
  }
  out.open(s.out, std::ios::app);
  if (needs_newline) out << '\n';
  if (write_parameters) out << nlohmann::json{{"pfnav_batch", parameters}}.dump() << '\n';
  out << std::flush;
  if (!out) throw InputError(Diagnostic{s.out, {}, "io", "cannot append to the file", {}});
  return rows;
}

double rounded(double v, double scale) {
  return std::round(v * scale) / scale;
}

}  // namespace

// Wilson score interval for a proportion, 95 %.
std::pair<double, double> wilson95(int successes, int n) {
  if (n == 0) return {0, 1};
  const double z = 1.959963984540054, p = static_cast<double>(successes) / n;
  const double denom = 1 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

BatchSummary summarize(const std::map<std::uint64_t, BatchRow>& rows) {
  if (rows.empty())
    throw InputError(Diagnostic{"<batch>", {}, "batch", "no runs to summarise", {}});
  BatchSummary s;
  std::vector<int> motions;
  std::vector<double> times, pose_errors;
  for (const auto& [seed, r] : rows) {
    if (r.pose_error_m >= 0) pose_errors.push_back(r.pose_error_m);
    s.successes += r.success;
    s.collision_free_successes += r.success && r.collisions == 0;
    s.collisions += r.collisions;
    s.falls += r.falls;
    ++s.outcomes[r.outcome];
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
  s.mission = rows.begin()->second.mission;
  s.world = rows.begin()->second.world;
  s.runs = static_cast<int>(rows.size());
  s.success_rate = static_cast<double>(s.successes) / s.runs;
  s.wilson95 = wilson95(s.successes, s.runs);
  s.median_motions = motions[motions.size() / 2];
  s.median_time_s = times[times.size() / 2];
  if (!pose_errors.empty()) {
    s.median_pose_error_m = pose_error(0.5);
    s.p95_pose_error_m = pose_error(0.95);
  }
  return s;
}

std::string summary_json(const BatchSummary& s) {
  nlohmann::ordered_json j;
  j["mission"] = s.mission;
  j["world"] = s.world;
  j["runs"] = s.runs;
  j["successes"] = s.successes;
  j["success_rate"] = rounded(s.success_rate, 1e4);
  j["wilson95"] = {rounded(s.wilson95.first, 1e4), rounded(s.wilson95.second, 1e4)};
  j["collision_free_successes"] = s.collision_free_successes;
  j["collisions"] = s.collisions;
  j["falls"] = s.falls;
  j["median_motions"] = s.median_motions;
  j["median_time_s"] = s.median_time_s;
  if (s.median_pose_error_m) {
    j["median_pose_error_m"] = rounded(*s.median_pose_error_m, 1000);
    j["p95_pose_error_m"] = rounded(*s.p95_pose_error_m, 1000);
  }
  j["outcomes"] = s.outcomes;
  return j.dump();
}

std::string summary_text(const BatchSummary& s) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s in %s: %d of %d succeeded (%.1f %%, Wilson 95 %% [%.1f, %.1f]), %d without a "
                "collision; %d collisions, %d falls; median %d motions, %.1f s\n",
                s.mission.c_str(), s.world.c_str(), s.successes, s.runs, 100 * s.success_rate,
                100 * s.wilson95.first, 100 * s.wilson95.second, s.collision_free_successes,
                s.collisions, s.falls, s.median_motions, s.median_time_s);
  std::string text = line;
  if (s.median_pose_error_m) {
    std::snprintf(line, sizeof line, "  pose error at the end: median %.3f m, p95 %.3f m\n",
                  *s.median_pose_error_m, *s.p95_pose_error_m);
    text += line;
  }
  for (const auto& [k, v] : s.outcomes) {
    std::snprintf(line, sizeof line, "  %-22s %d\n", k.c_str(), v);
    text += line;
  }
  return text;
}

BatchSummary merge_batches(const std::vector<std::string>& files) {
  return summarize(merge_results(files));
}

BatchSummary run_batch(BatchSpec spec) {
  if (spec.resume && spec.out.empty()) throw UsageError("--resume", "--resume needs --out FILE");
  if (spec.shards < 1 || spec.shard < 1 || spec.shard > spec.shards || spec.runs < 1 ||
      spec.jobs < 1)
    throw InputError(Diagnostic{
        "<batch>", {}, "batch", "runs and jobs are at least 1, and 1 <= shard <= shards", {}});
  std::optional<FileLock> out_lock;
  if (!spec.out.empty()) out_lock.emplace(spec.out);
  std::ofstream out;
  auto rows = spec.out.empty() ? std::map<std::uint64_t, BatchRow>{} : open_out(spec, out);
  const auto seeds = seeds_of(spec);
  const std::set<std::uint64_t> mine(seeds.begin(), seeds.end());
  for (auto it = rows.begin(); it != rows.end();)  // only this batch's seeds count
    it = mine.count(it->first) ? std::next(it) : rows.erase(it);
  std::vector<std::uint64_t> to_run;
  for (const auto seed : seeds)
    if (!rows.count(seed)) to_run.push_back(seed);
  if (!spec.run_one && spec.link) {
    spec.run_one = [link = *spec.link](const RunOptions& r) {
      return run_linked(r, link.uri, link.setup);
    };
  } else if (!spec.run_one) {
    // The files are read once for the whole batch (a bad one fails here, before any run).
    if (!to_run.empty()) spec.run.inputs = load_inputs(spec.run);
    spec.run_one = [](const RunOptions& o) { return run_mission(o); };
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex mutex;
  const auto started = std::chrono::steady_clock::now();
  BatchProgress progress;
  progress.total = static_cast<int>(seeds.size());
  progress.done = progress.resumed = static_cast<int>(rows.size());
  const auto worker = [&] {
    for (std::size_t k; (k = next++) < to_run.size();) {
      try {
        auto opts = spec.run;
        opts.seed = to_run[k];
        const auto r = spec.run_one(opts);
        const auto line = run_json(r);
        std::lock_guard lock(mutex);
        rows[r.seed] = row_of(nlohmann::json::parse(line));
        if (out.is_open()) out << line << '\n' << std::flush;
        if (spec.on_progress) {
          ++progress.done;
          progress.elapsed_s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
          spec.on_progress(progress);
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        next = to_run.size();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(spec.jobs, static_cast<int>(to_run.size())); ++j)
    threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return summarize(rows);
}

}  // namespace pfnav::supervisor
