// The paper's supervisor (Furlan et al. 2017, Fig. 9, Table 1, eq. 2) and every claim of its
// §3.5–3.6, checked against what the analyzer computes. The expected values below are the
// paper's data (eq. 2, the markings of §3.5) or our corrections of it (docs/paper-analysis.md).

#include <gtest/gtest.h>

#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/liveness.hpp"
#include "pfnav/petri/pnml.hpp"
#include "support/net_fixtures.hpp"

namespace pfnav::petri {
namespace {

using V = std::vector<std::int64_t>;

const Net& paper_net() {
  static const Net net = read_pnml_file(pfnav::testing::paper_net_path());
  return net;
}

const AnalysisReport& paper_report() {
  static const AnalysisReport report = analyse(paper_net());
  return report;
}

// Eq. 2 of the paper, row by row (places P1..P10, transitions T1..T14).
const std::vector<V> kEquation2 = {
    {-1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},  {1, -1, 0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 1},
    {0, 1, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},  {0, 0, 1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0},
    {0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 0, 0, 0},  {0, 0, 0, 0, 0, 0, 1, -1, -1, 0, 0, 0, 0, 0},
    {0, 0, 0, 0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0},  {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0},
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, -1, 1, -1}, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, -1, 0},
};

TEST(PaperNet, IncidenceMatrixIsEquation2) {
  const auto& net = paper_net();
  ASSERT_EQ(net.place_count(), 10u);
  ASSERT_EQ(net.transition_count(), 14u);
  for (std::size_t p = 0; p < 10; ++p) {
    EXPECT_EQ(net.place(p).id, "P" + std::to_string(p + 1));
    for (std::size_t t = 0; t < 14; ++t)
      EXPECT_EQ(net.incidence(p, t), kEquation2[p][t]) << p << "," << t;
  }
  EXPECT_EQ(net.transition(9).id, "T10");
  EXPECT_EQ(net.transition(0).name, "Instruction received");
  EXPECT_EQ(net.place(8).name, "Robot exploring (FIS)");
  EXPECT_EQ(net.initial_marking(), (Marking{1, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
}

TEST(PaperNet, StateEquationReproducesSection35) {
  // s_T1 from m0 gives m1 = P2; then s_T2 gives P3, or s_T11 gives P9.
  const auto& net = paper_net();
  const auto t1 = fire_sequence(net, {"T1"});
  ASSERT_FALSE(t1.error);
  EXPECT_EQ(t1.steps[0].w_times_s, (V{-1, 1, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(t1.steps[0].marking, (Marking{0, 1, 0, 0, 0, 0, 0, 0, 0, 0}));
  const auto t2 = fire_sequence(net, {"T1", "T2"});
  EXPECT_EQ(t2.steps[1].w_times_s, (V{0, -1, 1, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(t2.steps[1].marking, (Marking{0, 0, 1, 0, 0, 0, 0, 0, 0, 0}));
  const auto t11 = fire_sequence(net, {"T1", "T11"});
  EXPECT_EQ(t11.steps[1].w_times_s, (V{0, -1, 0, 0, 0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(t11.steps[1].marking, (Marking{0, 0, 0, 0, 0, 0, 0, 0, 1, 0}));
  // The characteristic vector s has one entry per transition (14), not per place as §3.5 says.
  EXPECT_EQ(incidence_times(net, V(14, 0)).size(), 10u);
}

TEST(PaperNet, StructuralClaimsHold) {
  const auto& s = paper_report().structure;
  EXPECT_TRUE(s.pure);      // "PN-pure, since it has no loops"
  EXPECT_TRUE(s.ordinary);  // "all the arcs have unitary weight"
  EXPECT_TRUE(s.conservative);
  EXPECT_TRUE(s.strictly_conservative);
  EXPECT_TRUE(s.state_machine);  // not stated by the paper; it is why the net is sequential
  EXPECT_TRUE(s.free_choice);
  EXPECT_FALSE(s.marked_graph);
  EXPECT_FALSE(s.consistent);  // T1, T9, T10 lie on no cycle
}

TEST(PaperNet, BehaviouralClaims) {
  const auto& r = paper_report();
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.markings, 10u);
  EXPECT_EQ(r.firings, 14u);
  EXPECT_EQ(r.bound, 1u);  // safe
  EXPECT_EQ(r.max_tokens_in_marking, 1u);
  EXPECT_EQ(r.quasi_live, true);  // every transition fires at least once
  EXPECT_TRUE(r.dead_transitions.empty());
  EXPECT_EQ(r.live, false);
  EXPECT_EQ(r.not_live_transitions.size(), 14u);  // all die once T10 fires
  EXPECT_EQ(r.deadlock_count, 1u);                // "when T10 is fired the PN is blocked"
  ASSERT_EQ(r.deadlocks.size(), 1u);
  EXPECT_EQ(r.deadlocks[0], (Marking{0, 0, 0, 0, 0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(r.reversible, false);
  // m0 (P1) has no input transition: no other marking returns to it.
  EXPECT_EQ(r.markings_reaching_initial, 1u);
  // "Task done" (P8) is reachable from every reachable marking: the only home marking.
  EXPECT_EQ(r.home_marking_count, 1u);
  ASSERT_EQ(r.home_markings.size(), 1u);
  EXPECT_EQ(r.home_markings[0], r.deadlocks[0]);
}

TEST(PaperNet, ReturnToM1UnlessT9Fired) {
  // "The PN can return to the initial marking m1 from any other place in case T9 did not
  // fire": true for the paper's m1 (P2 marked, after T1), false for m0.
  const auto& net = paper_net();
  ExplorationLimits limits;
  const auto space = explore(net, {}, limits);
  std::uint32_t m1 = 0;
  for (std::uint32_t v = 0; v < space.states; ++v) {
    if (space.marking(v)[1] == 1) m1 = v;
  }
  const auto reach = states_reaching(space, m1);
  for (std::uint32_t v = 0; v < space.states; ++v) {
    const auto m = space.marking(v);
    const bool after_t9 = m[6] == 1 || m[7] == 1;  // P7 or P8
    EXPECT_EQ(reach[v], !after_t9) << format_marking(net, m);
  }
}

TEST(PaperNet, PInvariantIsEquation6) {
  const auto& inv = paper_report().p_invariants;
  ASSERT_TRUE(inv.complete);
  ASSERT_EQ(inv.vectors.size(), 1u);
  EXPECT_EQ(inv.vectors[0], V(10, 1));
}

TEST(PaperNet, TInvariantsExistContraryToThePaper) {
  const auto& inv = paper_report().t_invariants;
  ASSERT_TRUE(inv.complete);
  const std::vector<V> expected = {
      // T2 T3 T5: search, turn, goal lost.
      {0, 1, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0},
      // T2 T3 T6 T7 T8: search, turn, centred, distance, one step, search again.
      {0, 1, 1, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0},
      // T3 T4: turn, not centred, turn again.
      {0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
      // T11 T14: explore, new search.
      {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1},
      // T12 T13: FIS action, new direction.
      {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0},
  };
  EXPECT_EQ(inv.vectors, expected);
  for (const auto& y : inv.vectors) EXPECT_EQ(incidence_times(paper_net(), y), V(10, 0));
}

TEST(PaperNet, Equation8IsASolutionOfWyEqualsZero) {
  // The paper's eq. 8 vector, which it says is "not a T-invariant": W·y = 0 holds, but y has a
  // negative entry (T5), so it is an integer kernel vector, not a semi-positive T-invariant.
  const V y = {0, 0, 1, 1, -1, 1, 1, 1, 0, 0, 1, 1, 1, 1};
  EXPECT_EQ(incidence_times(paper_net(), y), V(10, 0));
  // It is (T3+T4) + (T11+T14) + (T12+T13) + (T2+T3+T6+T7+T8) - (T2+T3+T5).
  const auto& inv = paper_report().t_invariants.vectors;
  V combination(14, 0);
  for (std::size_t t = 0; t < 14; ++t) {
    combination[t] = inv[2][t] + inv[3][t] + inv[4][t] + inv[1][t] - inv[0][t];
  }
  EXPECT_EQ(combination, y);
}

TEST(PaperNet, Equation7Row2IsMisprinted) {
  // Row P2 of W·y is y1 - y2 + y5 + y8 - y11 + y14; eq. 7 prints "+ y2".
  V y(14, 0);
  y[1] = 1;  // y2 alone
  EXPECT_EQ(incidence_times(paper_net(), y)[1], -1);
}

}  // namespace
}  // namespace pfnav::petri
