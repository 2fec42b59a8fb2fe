// The batch library (pfnav/simulation/batch.hpp): the summary does not depend on the threads,
// shards merge into the whole, a resumed batch equals an uninterrupted one, and a resume or
// merge of another batch's runs is refused.

#include "pfnav/simulation/batch.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"

namespace pfnav::supervisor {
namespace {

BatchSpec spec(int runs, int jobs) {
  BatchSpec s;
  s.run.mission = "robust";
  s.run.world = "config2";
  s.run.seed = 11;
  s.runs = runs;
  s.jobs = jobs;
  return s;
}

std::size_t lines_of(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

TEST(Batch, TheSummaryDoesNotDependOnTheThreads) {
  const auto one = run_batch(spec(12, 1)), two = run_batch(spec(12, 2));
  EXPECT_EQ(summary_json(one), summary_json(two));
  EXPECT_EQ(one.runs, 12);
  EXPECT_EQ(one.mission, "robust");
  EXPECT_EQ(one.world, "config2");
  int outcomes = 0;
  for (const auto& [name, n] : one.outcomes) outcomes += n;
  EXPECT_EQ(outcomes, 12);
  EXPECT_LE(one.wilson95.first, one.success_rate);
  EXPECT_GE(one.wilson95.second, one.success_rate);
  EXPECT_NE(summary_text(one).find("robust in config2: "), std::string::npos);
}

TEST(Batch, ShardsMergeIntoTheWholeAndAResumeEqualsAnUninterruptedBatch) {
  const pfnav::testing::TempDir dir;
  const auto whole = summary_json(run_batch(spec(10, 2)));
  auto a = spec(10, 2), b = spec(10, 2);
  a.shard = 1, a.shards = b.shards = 2, b.shard = 2;
  a.out = dir.path("a.jsonl");
  b.out = dir.path("b.jsonl");
  run_batch(a);
  run_batch(b);
  EXPECT_EQ(lines_of(a.out), 1u + 5u);  // the header and five runs
  EXPECT_EQ(summary_json(merge_batches({a.out, b.out})), whole);
  // Interrupted after four runs, then resumed to ten: the same summary, each run once.
  auto first = spec(4, 2);
  first.out = dir.path("resumed.jsonl");
  run_batch(first);
  auto rest = spec(10, 2);
  rest.out = first.out;
  rest.resume = true;
  std::atomic<int> made{0};
  rest.run_one = [&made](const RunOptions& o) {
    ++made;
    return run_mission(o);
  };
  EXPECT_EQ(summary_json(run_batch(rest)), whole);
  EXPECT_EQ(made.load(), 6);
  EXPECT_EQ(lines_of(first.out), 1u + 10u);
  // Without --resume an out file with runs is not overwritten.
  auto again = spec(10, 2);
  again.out = first.out;
  EXPECT_THROW(run_batch(again), InputError);
}

TEST(Batch, AnotherBatchsRunsAreRefusedSayingWhatDiffers) {
  const pfnav::testing::TempDir dir;
  auto first = spec(3, 1);
  first.out = dir.path("runs.jsonl");
  run_batch(first);
  auto other = spec(6, 1);
  other.run.world = "config1";
  other.out = first.out;
  other.resume = true;
  try {
    run_batch(other);
    ADD_FAILURE();
  } catch (const InputError& e) {
    const auto text = e.diagnostics().front().to_string();
    EXPECT_NE(text.find("world \"config2\" there, \"config1\" here"), std::string::npos) << text;
  }
  auto linked = spec(3, 1);
  linked.extra_parameters = {{"link", "inproc"}, {"speed", 25}};
  linked.out = dir.path("linked.jsonl");
  linked.run_one = [](const RunOptions& o) { return run_mission(o); };
  run_batch(linked);
  try {
    merge_batches({first.out, linked.out});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostics().front().message.find("other parameters"), std::string::npos);
  }
}

// A linked batch from the library alone: every run over its own in-process emulator, the link's
// settings in the out file's header, a resume with other settings refused.
TEST(Batch, ALinkedBatchRunsEachMissionOverItsOwnLinkAndRecordsTheSettings) {
  const pfnav::testing::TempDir dir;
  auto linked = spec(2, 2);
  linked.link = BatchLink{"inproc", {}};
  linked.link->setup.speed = 50;
  linked.out = dir.path("linked.jsonl");
  const auto summary = run_batch(linked);
  EXPECT_EQ(summary.runs, 2);
  EXPECT_FALSE(summary.median_pose_error_m);  // the PC does not know the true pose over a link
  std::ifstream in(linked.out);
  std::string header;
  std::getline(in, header);
  const auto parameters = nlohmann::json::parse(header)["pfnav_batch"];
  EXPECT_EQ(parameters["link"], "inproc");
  EXPECT_EQ(parameters["speed"], 50.0);
  EXPECT_EQ(parameters["protocol"], "pfnav");
  auto slower = linked;
  slower.link->setup.speed = 25;
  slower.resume = true;
  try {
    run_batch(slower);
    ADD_FAILURE() << "a resume with another speed was accepted";
  } catch (const InputError& e) {
    const auto text = e.diagnostics().front().to_string();
    EXPECT_NE(text.find("speed 50.0 there, 25.0 here"), std::string::npos) << text;
  }
}

// Progress after every run: the count goes up by one to the total; a resume starts from the runs
// the file had.
TEST(Batch, ReportsProgressAfterEveryRun) {
  const pfnav::testing::TempDir dir;
  auto first = spec(3, 2);
  first.out = dir.path("runs.jsonl");
  std::vector<BatchProgress> seen;
  first.on_progress = [&](const BatchProgress& p) { seen.push_back(p); };
  run_batch(first);
  ASSERT_EQ(seen.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(seen[static_cast<std::size_t>(k)].done, k + 1);
    EXPECT_EQ(seen[static_cast<std::size_t>(k)].total, 3);
    EXPECT_EQ(seen[static_cast<std::size_t>(k)].resumed, 0);
  }
  EXPECT_GT(seen.back().rate(), 0);
  EXPECT_EQ(seen.back().eta_s(), 0);
  auto more = spec(5, 1);
  more.out = first.out;
  more.resume = true;
  seen.clear();
  more.on_progress = [&](const BatchProgress& p) { seen.push_back(p); };
  run_batch(more);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen.front().done, 4);
  EXPECT_EQ(seen.front().resumed, 3);
  EXPECT_EQ(seen.back().done, 5);
}

TEST(Batch, ARunThatFailsStopsTheBatchWithItsError) {
  auto s = spec(20, 2);
  std::atomic<int> made{0};
  s.run_one = [&made](const RunOptions& o) -> RunResult {
    if (++made == 3) throw std::runtime_error("the robot caught fire");
    return run_mission(o);
  };
  EXPECT_THROW(run_batch(s), std::runtime_error);
  EXPECT_LT(made.load(), 20);
  EXPECT_THROW(summarize({}), InputError);
  auto bad = spec(5, 1);
  bad.shard = 3, bad.shards = 2;
  EXPECT_THROW(run_batch(bad), InputError);
}

TEST(Batch, WilsonIntervalsAreTheTextbooksAnswers) {
  EXPECT_EQ(wilson95(0, 0), std::make_pair(0.0, 1.0));
  const auto half = wilson95(50, 100);
  EXPECT_NEAR(half.first, 0.4038, 1e-4);
  EXPECT_NEAR(half.second, 0.5962, 1e-4);
  const auto all = wilson95(100, 100);
  EXPECT_NEAR(all.first, 0.9630, 1e-4);
  EXPECT_DOUBLE_EQ(all.second, 1.0);
}

}  // namespace
}  // namespace pfnav::supervisor
