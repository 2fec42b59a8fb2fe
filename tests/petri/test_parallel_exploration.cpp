// The parallel explorer against the sequential one: the same markings with the same numbers, the
// same graph, bounds, deadlocks, and the same discoveries shown to a search, for any thread count.

#include <gtest/gtest.h>

#include <random>

#include "petri/query_support.hpp"
#include "pfnav/petri/invariants.hpp"
#include "pfnav/petri/pnml.hpp"
#include "pfnav/petri/state_space.hpp"
#include "support/net_fixtures.hpp"

namespace pfnav::petri {
namespace {

using pfnav::testing::make_net;

ExplorationLimits with_jobs(unsigned jobs) {
  ExplorationLimits limits;
  limits.jobs = jobs;
  limits.max_states = 2'000'000;
  return limits;
}

void expect_same_space(const StateSpace& a, const StateSpace& b, const std::string& what) {
  ASSERT_EQ(a.complete, b.complete) << what;
  ASSERT_EQ(a.states, b.states) << what;
  EXPECT_EQ(a.firings, b.firings) << what;
  EXPECT_EQ(a.place_bound, b.place_bound) << what;
  EXPECT_EQ(a.max_tokens_in_marking, b.max_tokens_in_marking) << what;
  EXPECT_EQ(a.deadlock_count, b.deadlock_count) << what;
  EXPECT_EQ(a.deadlocks, b.deadlocks) << what;
  EXPECT_EQ(a.transition_enabled, b.transition_enabled) << what;
  EXPECT_EQ(a.layout_restarts, b.layout_restarts) << what;
  EXPECT_EQ(a.graph, b.graph) << what;
  EXPECT_TRUE(a.edge_start == b.edge_start) << what;
  EXPECT_TRUE(a.edge_target == b.edge_target) << what;
  const std::size_t bytes = a.codec->bytes();
  for (std::uint32_t i = 0; i < a.states; ++i) {
    if (std::memcmp((*a.store)[i], (*b.store)[i], bytes) != 0) {
      ADD_FAILURE() << what << ": marking " << i << " differs";
      return;
    }
  }
  // The tables agree too: every marking is found under its own number.
  const auto step = static_cast<std::uint32_t>(1 + b.states / 1000);
  for (std::uint32_t i = 0; i < b.states; i += step)
    EXPECT_EQ(b.store->find((*b.store)[i]), i) << what;
}

// Random nets with more tokens than the token-game tests use: thousands of markings, so that
// the rounds are full and the threads race for the same new markings.
constexpr RandomNetShape kLarger{4, 6, 3, 8, 5, 2};

TEST(ParallelExplore, RandomNetsGiveTheSequentialNumberingAndGraph) {
  std::mt19937_64 rng(7);
  std::uint64_t largest = 0;
  for (int n = 0; n < 60; ++n) {
    const auto net = n % 2 ? random_net(rng, kLarger) : random_net(rng);
    const auto hints = layout_from_invariants(net, p_invariants(net).vectors);
    const auto one = explore(net, hints, with_jobs(1));
    if (!one.complete) continue;
    largest = std::max(largest, one.states);
    for (const unsigned jobs : {2u, 3u}) {
      expect_same_space(one, explore(net, hints, with_jobs(jobs)),
                        "net " + std::to_string(n) + ", " + std::to_string(jobs) + " threads");
    }
  }
  EXPECT_GT(largest, 10'000u);  // some nets need many rounds
}

TEST(ParallelExplore, ContestModelsGiveTheSequentialNumberingAndGraph) {
  for (const auto* model : {"Philosophers-PT-000010", "Peterson-PT-2", "CSRepetitions-PT-02",
                            "RobotManipulation-PT-00005", "Railroad-PT-005"}) {
    const auto net = read_pnml_file(kData + "/" + model + "/model.pnml");
    const auto hints = layout_from_invariants(net, p_invariants(net).vectors);
    const auto one = explore(net, hints, with_jobs(1));
    ASSERT_TRUE(one.complete) << model;
    for (const unsigned jobs : {2u, 3u})
      expect_same_space(one, explore(net, hints, with_jobs(jobs)),
                        std::string(model) + ", " + std::to_string(jobs) + " threads");
  }
}

TEST(ParallelExplore, WidensFieldsAsTheSequentialExplorerDoes) {
  // B is bounded (by 6) but the hints say 1: the fields widen and the exploration restarts.
  const auto net = make_net({{"A", 3}, {"B", 0}}, {"T"}, {{"A", "T"}, {"T", "B", 2}});
  const LayoutHints narrow{{3, 1}, {}, {}};
  const auto one = explore(net, narrow, with_jobs(1));
  const auto two = explore(net, narrow, with_jobs(2));
  EXPECT_GT(two.layout_restarts, 0u);
  expect_same_space(one, two, "widened");
}

class RecordingVisitor final : public ExplorationVisitor {
 public:
  explicit RecordingVisitor(std::size_t stop_after) : stop_after_(stop_after) {}
  void restart() override { seen.clear(); }
  bool discovered(std::uint32_t index, std::uint32_t parent, std::uint32_t transition,
                  const Tokens* marking) override {
    EXPECT_EQ(index, seen.size());
    seen.push_back({parent, transition, Marking(marking, marking + places)});
    return seen.size() < stop_after_;
  }
  struct Discovery {
    std::uint32_t parent, transition;
    Marking marking;
    bool operator==(const Discovery&) const = default;
  };
  std::vector<Discovery> seen;
  std::size_t places = 0;

 private:
  std::size_t stop_after_;
};

TEST(ParallelExplore, ASearchSeesTheSameDiscoveriesAndStopsWhereItSays) {
  const auto net = read_pnml_file(kData + "/Philosophers-PT-000010/model.pnml");
  const auto hints = layout_from_invariants(net, p_invariants(net).vectors);
  for (const std::size_t stop_after :
       {std::size_t{1}, std::size_t{7}, std::size_t{5000}, std::size_t{1'000'000}}) {
    RecordingVisitor one(stop_after), two(stop_after);
    one.places = two.places = net.place_count();
    auto limits = with_jobs(1);
    limits.build_graph = false;
    const auto a = explore(net, hints, limits, &one);
    limits.jobs = 2;
    const auto b = explore(net, hints, limits, &two);
    EXPECT_EQ(a.stopped_by_visitor, b.stopped_by_visitor) << stop_after;
    EXPECT_EQ(b.stopped_by_visitor, stop_after < 59'049) << stop_after;
    EXPECT_TRUE(one.seen == two.seen) << "stopping after " << stop_after;
  }
}

TEST(ParallelExplore, LimitsStopItAndSaySo) {
  const auto net = read_pnml_file(kData + "/Philosophers-PT-000010/model.pnml");
  auto limits = with_jobs(2);
  limits.max_states = 1000;
  const auto space = explore(net, {}, limits);
  EXPECT_FALSE(space.complete);
  EXPECT_NE(space.incomplete_reason.find("state limit 1000"), std::string::npos);
  EXPECT_FALSE(space.graph);
  EXPECT_GT(space.states, 1000u);
  EXPECT_LT(space.states, 59'049u);
}

}  // namespace
}  // namespace pfnav::petri
