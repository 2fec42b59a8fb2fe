// Every Model Checking Contest net in tests/data/mcc-state-space against the contest's answers.
// Nets larger than the build can explore in CI time are left to bench/petri_bench, which checks
// the same answers.

#include <gtest/gtest.h>

#include <filesystem>

#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/pnml.hpp"
#include "support/mcc_oracle.hpp"
#include "support/param_names.hpp"

namespace pfnav::petri {
namespace {

#ifdef PFNAV_SANITIZED
constexpr std::uint64_t kMaxStates = 100'000;
constexpr std::uint64_t kInvariantWork = 200'000'000;
#else
constexpr std::uint64_t kMaxStates = 4'000'000;
constexpr std::uint64_t kInvariantWork = InvariantLimits{}.max_work;
#endif

std::vector<std::string> models_in_budget() {
  std::vector<std::string> names;
  const auto dir = pfnav::testing::mcc_dir();
  if (!std::filesystem::exists(dir)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!std::filesystem::exists(entry.path() / "oracle.txt")) continue;
    const auto oracle = pfnav::testing::read_mcc_oracle((entry.path() / "oracle.txt").string());
    if (oracle.value("STATES").value_or(0) <= kMaxStates) names.push_back(entry.path().filename());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class MccModel : public ::testing::TestWithParam<std::string> {};

TEST_P(MccModel, MatchesTheContestOracle) {
  const auto dir = pfnav::testing::mcc_dir() + "/" + GetParam();
  const auto net = read_pnml_file(dir + "/model.pnml");
  const auto oracle = pfnav::testing::read_mcc_oracle(dir + "/oracle.txt");
  AnalysisOptions options;
  options.invariants.max_work = kInvariantWork;  // invariants only serve the layout here
  const auto r = analyse(net, options);
  ASSERT_TRUE(r.complete) << r.incomplete_reason;
  ASSERT_EQ(r.method, "reachability");
  EXPECT_EQ(r.markings, oracle.value("STATES"));
  EXPECT_EQ(r.firings, oracle.value("TRANSITIONS"));
  EXPECT_EQ(r.bound, oracle.value("MAX_TOKEN_IN_PLACE"));
  EXPECT_EQ(r.max_tokens_in_marking, oracle.value("MAX_TOKEN_PER_MARKING"));
  ASSERT_TRUE(r.deadlock_count && r.live && r.quasi_live && r.bound);
  if (auto v = oracle.formula("ReachabilityDeadlock")) {
    EXPECT_EQ(*r.deadlock_count > 0, *v) << "ReachabilityDeadlock";
  }
  if (auto v = oracle.formula("Liveness")) {
    EXPECT_EQ(*r.live, *v) << "Liveness";
  }
  if (auto v = oracle.formula("QuasiLiveness")) {
    EXPECT_EQ(*r.quasi_live, *v) << "QuasiLiveness";
  }
  if (auto v = oracle.formula("OneSafe")) {
    EXPECT_EQ(*r.bound <= 1, *v) << "OneSafe";
  }
}

INSTANTIATE_TEST_SUITE_P(Contest, MccModel, ::testing::ValuesIn(models_in_budget()),
                         pfnav::testing::sanitized_param_name);

TEST(MccModels, AreAllPresentAndLoad) {
  const auto dir = pfnav::testing::mcc_dir();
  ASSERT_TRUE(std::filesystem::exists(dir)) << dir;
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_directory()) continue;
    const auto net = read_pnml_file((entry.path() / "model.pnml").string());
    EXPECT_GT(net.place_count(), 0u) << entry.path();
    ++count;
  }
  EXPECT_EQ(count, 24u);
}

}  // namespace
}  // namespace pfnav::petri
