#include <gtest/gtest.h>

#include "pfnav/petri/firing.hpp"
#include "support/net_fixtures.hpp"

namespace pfnav::petri {
namespace {

using pfnav::testing::make_net;

Net producer_consumer() {
  // P1 -T1-> P2 (weight 2 out), P2 -2-> T2 -> P1
  return make_net({{"P1", 1}, {"P2", 0}}, {"T1", "T2"},
                  {{"P1", "T1"}, {"T1", "P2", 2}, {"P2", "T2", 2}, {"T2", "P1"}});
}

TEST(Net, IncidenceIsPostMinusPre) {
  const auto net = producer_consumer();
  EXPECT_EQ(net.incidence(0, 0), -1);
  EXPECT_EQ(net.incidence(1, 0), 2);
  EXPECT_EQ(net.incidence(1, 1), -2);
  EXPECT_EQ(net.incidence(0, 1), 1);
  EXPECT_EQ(net.pre_weight(1, 1), 2u);
  EXPECT_EQ(net.post_weight(1, 1), 0u);
}

TEST(Net, ParallelArcsAddUp) {
  const auto net = make_net({{"P", 3}}, {"T"}, {{"P", "T"}, {"P", "T", 2}});
  ASSERT_EQ(net.pre(0).size(), 1u);
  EXPECT_EQ(net.pre(0)[0].weight, 3u);
}

TEST(Net, SelfLoopHasNoEffectEntry) {
  const auto net = make_net({{"P", 1}, {"Q", 0}}, {"T"}, {{"P", "T"}, {"T", "P"}, {"T", "Q"}});
  ASSERT_EQ(net.effect(0).size(), 1u);
  EXPECT_EQ(net.effect(0)[0].place, 1u);
}

TEST(Net, DuplicateIdsAreRejectedByTheBuilder) {
  NetBuilder b;
  b.add_place({"X", "", std::nullopt}, 0);
  b.add_transition({"X", "", std::nullopt});
  EXPECT_THROW(std::move(b).build(), std::invalid_argument);
}

TEST(Firing, EnabledAndFire) {
  const auto net = producer_consumer();
  const Marking& m0 = net.initial_marking();
  EXPECT_TRUE(is_enabled(net, m0, 0));
  EXPECT_FALSE(is_enabled(net, m0, 1));
  const auto m1 = fire(net, m0, 0);
  ASSERT_TRUE(m1);
  EXPECT_EQ(*m1, (Marking{0, 2}));
  EXPECT_EQ(enabled_transitions(net, *m1), (std::vector<std::uint32_t>{1}));
  EXPECT_FALSE(fire(net, m0, 1));
}

TEST(Firing, StateEquationMatchesFiring) {
  const auto net = producer_consumer();
  const auto ws = incidence_times(net, {1, 1});
  EXPECT_EQ(ws, (std::vector<std::int64_t>{0, 0}));
  const auto w1 = incidence_times(net, {1, 0});
  EXPECT_EQ(w1, (std::vector<std::int64_t>{-1, 2}));
}

TEST(Firing, SequenceReportsTheFirstProblem) {
  const auto net = producer_consumer();
  const auto ok = fire_sequence(net, {"T1", "T2", "T1"});
  EXPECT_FALSE(ok.error);
  ASSERT_EQ(ok.steps.size(), 3u);
  EXPECT_EQ(ok.steps[2].marking, (Marking{0, 2}));
  const auto bad = fire_sequence(net, {"T2"});
  ASSERT_TRUE(bad.error);
  EXPECT_EQ(*bad.error, "transition 'T2' is not enabled in marking {P1: 1}");
  const auto unknown = fire_sequence(net, {"T9"});
  ASSERT_TRUE(unknown.error);
  EXPECT_EQ(*unknown.error, "unknown transition 'T9'");
}

TEST(Firing, TokenOverflowIsRefused) {
  const auto net = make_net({{"P", 0xFFFFFFFFu}}, {"T"}, {{"T", "P"}});
  EXPECT_FALSE(fire(net, net.initial_marking(), 0));
}

}  // namespace
}  // namespace pfnav::petri
