#include <gtest/gtest.h>

#include <limits>

#include "pfnav/petri/invariants.hpp"
#include "pfnav/petri/structure.hpp"
#include "support/net_fixtures.hpp"

namespace pfnav::petri {
namespace {

using pfnav::testing::make_net;
using V = std::vector<std::int64_t>;

// Two processes sharing a mutex: idle_i -> crit_i takes the mutex, back gives it.
Net mutex_net() {
  return make_net({{"I1", 1}, {"C1", 0}, {"I2", 1}, {"C2", 0}, {"M", 1}}, {"E1", "X1", "E2", "X2"},
                  {{"I1", "E1"},
                   {"M", "E1"},
                   {"E1", "C1"},
                   {"C1", "X1"},
                   {"X1", "I1"},
                   {"X1", "M"},
                   {"I2", "E2"},
                   {"M", "E2"},
                   {"E2", "C2"},
                   {"C2", "X2"},
                   {"X2", "I2"},
                   {"X2", "M"}});
}

TEST(Invariants, MutexHasThreeMinimalPInvariants) {
  const auto inv = p_invariants(mutex_net());
  ASSERT_TRUE(inv.complete);
  ASSERT_EQ(inv.vectors.size(), 3u);
  EXPECT_EQ(inv.vectors[0], (V{1, 1, 0, 0, 0}));
  EXPECT_EQ(inv.vectors[1], (V{0, 1, 0, 1, 1}));
  EXPECT_EQ(inv.vectors[2], (V{0, 0, 1, 1, 0}));
}

TEST(Invariants, MutexTInvariantsAreTheTwoCycles) {
  const auto inv = t_invariants(mutex_net());
  ASSERT_TRUE(inv.complete);
  ASSERT_EQ(inv.vectors.size(), 2u);
  EXPECT_EQ(inv.vectors[0], (V{1, 1, 0, 0}));
  EXPECT_EQ(inv.vectors[1], (V{0, 0, 1, 1}));
}

TEST(Invariants, WeightedInvariantIsScaledToGcdOne) {
  // T: 2 A -> 3 B; U: 3 B -> 2 A. Invariant 3A + 2B.
  const auto net = make_net({{"A", 2}, {"B", 0}}, {"T", "U"},
                            {{"A", "T", 2}, {"T", "B", 3}, {"B", "U", 3}, {"U", "A", 2}});
  const auto inv = p_invariants(net);
  ASSERT_EQ(inv.vectors.size(), 1u);
  EXPECT_EQ(inv.vectors[0], (V{3, 2}));
  const auto bounds = structural_bounds(net, inv);
  EXPECT_EQ(bounds, (std::vector<std::uint64_t>{2, 3}));
}

TEST(Invariants, NoneWhenTokensAreCreated) {
  const auto net = make_net({{"A", 1}}, {"T"}, {{"A", "T"}, {"T", "A", 2}});
  EXPECT_TRUE(p_invariants(net).vectors.empty());
  EXPECT_EQ(structural_bounds(net, p_invariants(net))[0],
            std::numeric_limits<std::uint64_t>::max());
}

TEST(Invariants, OverflowIsDetectedNotWrapped) {
  // Coefficients multiply along a chain: x_{k+1} = 2^31 x_k quickly leaves int64.
  std::vector<std::vector<std::int64_t>> m;
  const std::int64_t big = std::int64_t{1} << 31;
  m.push_back({big, 0, 0});
  m.push_back({-1, big, 0});
  m.push_back({0, -1, big});
  m.push_back({0, 0, -1});
  const auto r = minimal_semiflows(m, 3, {});
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.incomplete_reason, "integer overflow in exact arithmetic");
}

TEST(Invariants, WorkLimitStopsCleanly) {
  InvariantLimits tight;
  tight.max_work = 10;
  const auto r = p_invariants(mutex_net(), tight);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.incomplete_reason, "work limit 10 reached");
  EXPECT_TRUE(r.vectors.empty());
}

TEST(Invariants, RowLimitStopsCleanly) {
  InvariantLimits tight;
  tight.max_rows = 1;
  const auto r = p_invariants(mutex_net(), tight);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.incomplete_reason, "row limit 1 reached");
}

TEST(Structure, ClassesOfSmallNets) {
  const auto mutex = mutex_net();
  const auto s = structural_properties(mutex, p_invariants(mutex), t_invariants(mutex));
  EXPECT_TRUE(s.pure);
  EXPECT_TRUE(s.ordinary);
  EXPECT_FALSE(s.state_machine);
  EXPECT_FALSE(s.marked_graph);
  EXPECT_FALSE(s.free_choice);  // M is shared by E1 and E2, which have other inputs
  EXPECT_TRUE(s.conservative);
  EXPECT_TRUE(s.consistent);
  EXPECT_FALSE(s.strictly_conservative);  // E1 takes two tokens and makes one

  const auto loop = make_net({{"P", 1}, {"Q", 0}}, {"T"}, {{"P", "T"}, {"T", "P"}, {"T", "Q", 2}});
  const auto l = structural_properties(loop, p_invariants(loop), t_invariants(loop));
  EXPECT_FALSE(l.pure);
  ASSERT_EQ(l.self_loops.size(), 1u);
  EXPECT_FALSE(l.ordinary);
  EXPECT_FALSE(l.conservative);
  EXPECT_FALSE(l.strictly_conservative);

  const auto ring =
      make_net({{"A", 1}, {"B", 0}}, {"T", "U"}, {{"A", "T"}, {"T", "B"}, {"B", "U"}, {"U", "A"}});
  const auto r = structural_properties(ring, p_invariants(ring), t_invariants(ring));
  EXPECT_TRUE(r.state_machine);
  EXPECT_TRUE(r.marked_graph);
  EXPECT_TRUE(r.free_choice);
}

}  // namespace
}  // namespace pfnav::petri
