// The paper's wall follower (models/wall-follower.fll, docs/fis-design.md): coverage of the 36
// input combinations, and the behaviour in situations the design names.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>
#include <utility>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/fuzzy/plot.hpp"

namespace pfnav::fuzzy {
namespace {

enum Action { kTurnAround = 0, kTurnLeft = 1, kTurnRight = 2, kForward = 3 };

class WallFollower : public ::testing::Test {
 protected:
  WallFollower()
      : ev_(read_fll_file(std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll")) {}

  Action act(double front, double left, double right) {
    ev_.set_input(0, front);
    ev_.set_input(1, left);
    ev_.set_input(2, right);
    ev_.process();
    return static_cast<Action>(static_cast<int>(std::floor(ev_.output(0))));
  }
  double walk() const { return ev_.output(1); }

  Evaluator ev_;
};

TEST_F(WallFollower, HasExactlyOneRuleForEachOfThe36Combinations) {
  const auto& e = ev_.engine();
  ASSERT_EQ(e.inputs.size(), 3u);
  EXPECT_EQ(e.inputs[0].terms.size(), 4u);  // front: four sets
  EXPECT_EQ(e.inputs[1].terms.size(), 3u);
  EXPECT_EQ(e.inputs[2].terms.size(), 3u);
  ASSERT_EQ(e.rule_blocks.size(), 1u);
  const auto& rules = e.rule_blocks[0].rules;
  ASSERT_EQ(rules.size(), 36u);
  std::set<std::tuple<std::size_t, std::size_t, std::size_t>> seen;
  for (const auto& r : rules) {
    // if front is F and left is L and right is R: three propositions under two ANDs.
    std::vector<std::size_t> term_of(3, 99);
    for (const auto& node : r.antecedent) {
      if (node.kind != Expression::Kind::kProposition) {
        EXPECT_EQ(node.kind, Expression::Kind::kAnd) << r.text;
        continue;
      }
      EXPECT_TRUE(node.proposition.hedges.empty()) << r.text;
      term_of[node.proposition.variable] = node.proposition.term;
    }
    EXPECT_TRUE(seen.insert({term_of[0], term_of[1], term_of[2]}).second)
        << "duplicate: " << r.text;
  }
  EXPECT_EQ(seen.size(), 36u);
}

TEST_F(WallFollower, ClearPathWithAWallOnTheRightWalksLong) {
  EXPECT_EQ(act(130, 60, 55), kForward);
  EXPECT_DOUBLE_EQ(walk(), 30.0);
}

TEST_F(WallFollower, KeepsOffAWallThatIsTooClose) {
  EXPECT_EQ(act(130, 80, 22), kTurnLeft);
  EXPECT_EQ(act(130, 22, 80), kTurnRight);
}

TEST_F(WallFollower, TurnsAwayFromAnObstacleTowardTheFreerSide) {
  EXPECT_EQ(act(45, 110, 30), kTurnLeft);
  EXPECT_EQ(act(45, 30, 110), kTurnRight);
  EXPECT_LT(walk(), 10.0);  // short steps near obstacles
}

TEST_F(WallFollower, TurnsAroundWhenBoxedIn) {
  EXPECT_EQ(act(25, 25, 25), kTurnAround);
  EXPECT_EQ(act(20, 20, 20), kTurnAround);
  EXPECT_NE(act(25, 25, 120), kTurnAround);  // a free side is taken instead
}

TEST_F(WallFollower, ObstacleAheadWithBothSidesClearIsATieForTheNavigator) {
  // §3.4: the FIS cannot choose; both turns get the same strength, and the navigator reuses
  // the last turn. The defuzzified default of a tie is TurnLeft (the lower category).
  EXPECT_EQ(act(50, 120, 120), kTurnLeft);
  const double left = ev_.term_activation(0, kTurnLeft);
  const double right = ev_.term_activation(0, kTurnRight);
  EXPECT_GT(left, 0.5);
  EXPECT_DOUBLE_EQ(left, right);
}

TEST_F(WallFollower, OutOfRangeReadingsAreClipped) {
  EXPECT_EQ(act(500, 60, 55), kForward);   // beyond 130 cm: as far as the sensor sees
  EXPECT_EQ(act(5, 25, 25), kTurnAround);  // below 20 cm: as close as it sees
}

TEST_F(WallFollower, PlotDrawsEverySetAndTheRuleTable) {
  const auto svg = plot_svg(ev_.engine());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("input front"), std::string::npos);
  EXPECT_NE(svg.find("output walk"), std::string::npos);
  std::size_t curves = 0;
  for (auto at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1))
    ++curves;
  EXPECT_EQ(curves,
            4u + 3u + 3u + 4u);  // front, left, right, action (walk's singletons are spikes)
  EXPECT_NE(svg.find("rules — front is VeryClose (rows: left, columns: right)"), std::string::npos);
  EXPECT_NE(svg.find(">TurnAround, Short<"), std::string::npos);
  // A title, each axis named by its variable's description (which says the unit), round ticks.
  EXPECT_NE(svg.find("class=\"heading\">WallFollower</text>"), std::string::npos);
  EXPECT_NE(svg.find(">front IR distance, cm</text>"), std::string::npos);
  for (const char* tick : {">20</text>", ">40</text>", ">60</text>", ">120</text>"})
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  EXPECT_EQ(svg.find(">31</text>"), std::string::npos);  // not tenths of 20..130
}

// The careful mission's variant (models/wall-follower-near.fll): the same 36 rules, the side
// sets narrower. A wall 30 cm from the right sensor (the body's edge 14 cm from it), the front
// clear: the paper's design turns away from it, round in circles in a 0.7 m corridor; the
// variant walks on beside it.
TEST(WallFollowerNear, WalksOnBesideAWallThePapersDesignTurnsAwayFrom) {
  const auto decide = [](const std::string& file) {
    Evaluator ev(read_fll_file(std::string(PFNAV_SOURCE_DIR) + "/models/" + file), file);
    ev.set_input(0, 120);
    ev.set_input(1, 55);
    ev.set_input(2, 30);
    ev.process();
    return std::pair{static_cast<Action>(static_cast<int>(std::floor(ev.output(0)))), ev.output(1)};
  };
  EXPECT_EQ(decide("wall-follower.fll").first, kTurnLeft);
  const auto [action, walk] = decide("wall-follower-near.fll");
  EXPECT_EQ(action, kForward);
  EXPECT_GT(walk, 15);
  const auto near = read_fll_file(std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower-near.fll");
  const auto paper = read_fll_file(std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll");
  ASSERT_EQ(near.rule_blocks.size(), 1u);
  ASSERT_EQ(near.rule_blocks[0].rules.size(), paper.rule_blocks[0].rules.size());
  for (std::size_t r = 0; r < near.rule_blocks[0].rules.size(); ++r)
    EXPECT_EQ(near.rule_blocks[0].rules[r].text, paper.rule_blocks[0].rules[r].text);
}

TEST(WeightedSemantics, PerRuleAndPerTermDifferWhenTwoRulesShareATerm) {
  // front 130 (Far), left 40 (Close 0.32, Medium 0.68), right 70 (Medium 0.68, Far 0.32):
  // two rules conclude "walk is Short" (0.32 each) and two "walk is Long" (0.68 and 0.32).
  const auto model = read_fll_file(std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll");
  const auto walk_with = [&](WeightedSemantics semantics) {
    Evaluator ev(model, "wall-follower.fll", semantics);
    ev.set_input(0, 130);
    ev.set_input(1, 40);
    ev.set_input(2, 70);
    ev.process();
    return ev.output(1);
  };
  // fuzzylite 6: every rule counts: (0.32·5 + 0.32·5 + 0.68·30 + 0.32·30) / 1.64.
  EXPECT_NEAR(walk_with(WeightedSemantics::kPerRule), (0.64 * 5 + 1.0 * 30) / 1.64, 1e-9);
  // The paper's MAX per set first: (0.32·5 + 0.68·30) / 1.0.
  EXPECT_NEAR(walk_with(WeightedSemantics::kPerTerm), 0.32 * 5 + 0.68 * 30, 1e-9);
}

}  // namespace
}  // namespace pfnav::fuzzy
