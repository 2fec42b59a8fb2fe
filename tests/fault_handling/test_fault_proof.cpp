// The proof on the transformed net: holds where the design is right (the robust net, random
// state-machine supervisors), fails with a counterexample where it is not.

#include <gtest/gtest.h>

#include <random>

#include "pfnav/fault_handling/fault_proof.hpp"
#include "pfnav/petri/pnml.hpp"
#include "shipped_models.hpp"
#include "support/net_fixtures.hpp"

namespace pfnav::fault_handling {
namespace {

using shipped::paper_net;
using shipped::robust;

const Claim& claim(const FaultProof& proof, const std::string& name) {
  for (const auto& c : proof.claims)
    if (c.name == name) return c;
  throw std::runtime_error("no claim " + name);
}

TEST(FaultProof, TheRobustNetHoldsEveryClaim) {
  const auto f = robust();
  const auto proof = prove(f);
  EXPECT_TRUE(proof.holds());
  EXPECT_EQ(proof.markings, 22u);
  // conservative, safe, deadlocks, 11 returning places, the added transitions
  EXPECT_EQ(proof.claims.size(), 15u);
  EXPECT_EQ(claim(proof, "every added transition can fire").evidence, "39 of 39 enabled somewhere");
  EXPECT_EQ(claim(proof, "deadlocks only at end places").statement,
            "every dead reachable marking marks an end place (P8, P12)");
}

// A random supervisor: one token walking a strongly connected-enough state machine whose places
// are all reachable from the start, with some end places; faults on random activities.
struct RandomCase {
  petri::Net net;
  std::string spec;
};

RandomCase random_case(std::mt19937& random) {
  const int places = 2 + static_cast<int>(random() % 12);
  std::vector<std::pair<std::string, petri::Tokens>> p;
  for (int i = 1; i <= places; ++i) p.push_back({"P" + std::to_string(i), i == 1 ? 1u : 0u});
  std::vector<std::string> t;
  std::vector<testing::ArcSpec> arcs;
  const auto connect = [&](int from, int to) {
    const auto id = "T" + std::to_string(t.size() + 1);
    t.push_back(id);
    arcs.push_back({"P" + std::to_string(from), id});
    arcs.push_back({id, "P" + std::to_string(to)});
  };
  for (int i = 2; i <= places; ++i) connect(1 + static_cast<int>(random() % (i - 1)), i);
  const int extra = static_cast<int>(random() % (2 * places));
  for (int k = 0; k < extra; ++k)
    connect(1 + static_cast<int>(random() % places), 1 + static_cast<int>(random() % places));
  std::string spec = "activities:\n";
  std::vector<int> activities;
  for (int i = 1; i <= places; ++i)
    if (random() % 3 != 0) {
      spec += "  P" + std::to_string(i) + ": doing " + std::to_string(i) + "\n";
      activities.push_back(i);
    }
  if (activities.empty()) spec += "  P1: doing 1\n";
  spec += "faults:\n";
  const auto resume = 1 + random() % places;
  if (random() % 2)
    spec +=
        "  - {name: fall, kind: recover, from: all, place: {name: fallen, activity: up}, "
        "enter: 'fell {activity}', leave: up, resume: P" +
        std::to_string(resume) + "}\n";
  if (random() % 2)
    spec +=
        "  - {name: link, kind: hold, from: all, place: 'held {activity}', enter: 'lost "
        "{id}', leave: 'back {id}'}\n";
  spec += "  - {name: stop, kind: stop, from: all, place: {name: stopped}, enter: 'stop {id}'}\n";
  return {testing::make_net(p, t, arcs), spec};
}

TEST(FaultProof, RandomStateMachineSupervisorsStayProvable) {
  std::mt19937 random(1222);
  for (int round = 0; round < 200; ++round) {
    const auto c = random_case(random);
    const auto f = add_faults(c.net, parse_fault_spec(c.spec, "random.yaml"));
    const auto proof = prove(f);
    for (const auto& claim : proof.claims)
      EXPECT_EQ(claim.verdict, Claim::Verdict::kHolds)
          << "round " << round << ": " << claim.name << ": " << claim.evidence << "\n"
          << c.spec;
    // Every added transition leaves a place the nominal net can reach, so nothing added is
    // dead; and the written net says the same.
    const auto again = petri::read_pnml(petri::write_pnml(f.net), "again.pnml");
    ASSERT_EQ(again.transition_count(), f.net.transition_count());
  }
}

TEST(FaultProof, ARecoveryIntoTheStopFailsToReturnWithACounterexample) {
  const auto paper = paper_net();
  const auto spec = parse_fault_spec(
      "activities: {P2: searching}\n"
      "faults:\n"
      "  - {name: stop, kind: stop, from: [P2], place: {id: S, name: stopped}, enter: low}\n"
      "  - {name: fall, kind: recover, from: [P2], place: {id: F, name: fallen}, enter: fell,\n"
      "     leave: up, resume: S}\n",
      "s.yaml");
  const auto proof = prove(add_faults(paper, spec));
  EXPECT_FALSE(proof.holds());
  const auto& returns = claim(proof, "F returns");
  EXPECT_EQ(returns.verdict, Claim::Verdict::kFails);
  // Start (T1), then fall while searching (T16): F is marked and only the stop follows.
  EXPECT_EQ(returns.evidence, "counterexample: T1 T16");
  EXPECT_EQ(claim(proof, "safe").verdict, Claim::Verdict::kHolds);
}

TEST(FaultProof, TwoTokensAreNotSafeAndAGeneratorIsNotConservative) {
  // P1 (2 tokens) -> T1 -> P2; P2 -> T2 -> P1 + P3: T2 makes a token.
  const auto net =
      testing::make_net({{"P1", 2}, {"P2", 0}, {"P3", 0}}, {"T1", "T2"},
                        {{"P1", "T1"}, {"T1", "P2"}, {"P2", "T2"}, {"T2", "P1"}, {"T2", "P3"}});
  const auto spec = parse_fault_spec(
      "activities: {P2: working}\n"
      "faults:\n"
      "  - {name: stop, kind: stop, from: all, place: {name: stopped}, enter: low}\n",
      "s.yaml");
  petri::QueryLimits limits;
  limits.max_states = 10000;
  const auto proof = prove(add_faults(net, spec), limits);
  EXPECT_EQ(claim(proof, "safe").verdict, Claim::Verdict::kFails);
  EXPECT_EQ(claim(proof, "safe").evidence, "counterexample: (the initial marking)");
  EXPECT_EQ(claim(proof, "conservative").verdict, Claim::Verdict::kFails);
  EXPECT_EQ(claim(proof, "conservative").evidence, "no P-invariant covers P3");
}

TEST(FaultProof, AFaultOnAnUnreachableActivityIsDeadCode) {
  // P3 is never marked: its fault can never happen.
  const auto net = testing::make_net({{"P1", 1}, {"P2", 0}, {"P3", 0}}, {"T1", "T2"},
                                     {{"P1", "T1"}, {"T1", "P2"}, {"P3", "T2"}, {"T2", "P1"}});
  const auto spec = parse_fault_spec(
      "activities: {P1: idle, P3: lost}\n"
      "faults:\n"
      "  - {name: stop, kind: stop, from: all, place: {name: stopped}, enter: 'low {id}'}\n",
      "s.yaml");
  const auto proof = prove(add_faults(net, spec));
  const auto& fires = claim(proof, "every added transition can fire");
  EXPECT_EQ(fires.verdict, Claim::Verdict::kFails);
  EXPECT_EQ(fires.evidence, "never enabled: T4");
}

TEST(FaultProof, LimitsLeaveItUndecided) {
  const auto f = robust();
  petri::QueryLimits limits;
  limits.max_states = 3;
  const auto proof = prove(f, limits);
  EXPECT_FALSE(proof.decided());
  EXPECT_FALSE(proof.holds());
  // The returns need the whole graph; 3 markings are not enough.
  const auto& returns = claim(proof, "P11 returns");
  EXPECT_EQ(returns.verdict, Claim::Verdict::kUndecided);
  EXPECT_EQ(returns.evidence.rfind("undecided: ", 0), 0u) << returns.evidence;
}

}  // namespace
}  // namespace pfnav::fault_handling
