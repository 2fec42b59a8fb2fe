#include <gtest/gtest.h>

#include <map>

#include "petri/query_support.hpp"
#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/invariants.hpp"
#include "pfnav/petri/liveness.hpp"
#include "pfnav/petri/marking_codec.hpp"
#include "pfnav/petri/state_store.hpp"
#include "support/net_fixtures.hpp"

namespace pfnav::petri {
namespace {

using pfnav::testing::make_net;

TEST(MarkingCodec, PacksFieldsAndOneHotGroups) {
  const auto net = make_net({{"A", 1}, {"B", 0}, {"C", 0}, {"N", 5}, {"Z", 0}}, {}, {});
  const MarkingCodec codec(net, {1, 1, 1, 7, 0}, {{0, 1, 2}});
  EXPECT_EQ(codec.group_count(), 1u);
  EXPECT_EQ(codec.bits(), 2u + 3u + 0u);  // group of 3 -> 2 bits, N <= 7 -> 3 bits, Z == 0
  std::vector<std::uint64_t> words(codec.words(), 0);
  const Marking m{0, 0, 1, 6, 0};
  ASSERT_TRUE(codec.encode(m.data(), words.data()));
  Marking back(5);
  codec.decode(words.data(), back.data());
  EXPECT_EQ(back, m);
  EXPECT_EQ(codec.get(words.data(), 2), 1u);
  EXPECT_EQ(codec.get(words.data(), 0), 0u);
  const Marking too_big{1, 0, 0, 8, 0};
  EXPECT_FALSE(codec.encode(too_big.data(), words.data()));
  const Marking not_one_hot{1, 1, 0, 0, 0};
  EXPECT_FALSE(codec.encode(not_one_hot.data(), words.data()));
}

TEST(MarkingCodec, FieldsNeverCrossAWord) {
  // 13 places of 5 bits: the 13th would straddle bit 64 and moves to the next word.
  std::vector<std::pair<std::string, Tokens>> places;
  for (int i = 0; i < 13; ++i) places.push_back({"P" + std::to_string(i), 0});
  const auto net = make_net(places, {}, {});
  const MarkingCodec codec(net, std::vector<std::uint64_t>(13, 31), {});
  EXPECT_EQ(codec.bits(), 64u + 5u);
  Marking m(13);
  for (int i = 0; i < 13; ++i) m[i] = static_cast<Tokens>(31 - i);
  std::vector<std::uint64_t> words(codec.words(), 0);
  ASSERT_TRUE(codec.encode(m.data(), words.data()));
  Marking back(13);
  codec.decode(words.data(), back.data());
  EXPECT_EQ(back, m);
}

TEST(MarkingCodec, ZeroWidthFieldAfterAFullWord) {
  // Found by the fuzzer: 64 bits of fields, then an always-empty place.
  std::vector<std::pair<std::string, Tokens>> places;
  for (int i = 0; i < 9; ++i) places.push_back({"P" + std::to_string(i), 0});
  const auto net = make_net(places, {}, {});
  std::vector<std::uint64_t> bounds(8, 255);
  bounds.push_back(0);
  const MarkingCodec codec(net, bounds, {});
  ASSERT_EQ(codec.bits(), 64u);
  ASSERT_EQ(codec.words(), 1u);
  std::vector<std::uint64_t> words(codec.words(), 0);
  const Marking m{1, 2, 3, 4, 5, 6, 7, 255, 0};
  ASSERT_TRUE(codec.encode(m.data(), words.data()));
  Marking back(9);
  codec.decode(words.data(), back.data());
  EXPECT_EQ(back, m);
}

TEST(StateStore, InsertsFindsAndGrows) {
  StateStore store(5);
  std::vector<std::uint8_t> s(16, 0);
  for (std::uint32_t i = 0; i < 10000; ++i) {
    std::memcpy(s.data(), &i, 4);
    s[4] = static_cast<std::uint8_t>(i % 7);
    const auto [index, fresh] = store.insert(s.data());
    EXPECT_TRUE(fresh);
    EXPECT_EQ(index, i);
  }
  EXPECT_EQ(store.size(), 10000u);
  for (std::uint32_t i = 0; i < 10000; i += 97) {
    std::memcpy(s.data(), &i, 4);
    s[4] = static_cast<std::uint8_t>(i % 7);
    EXPECT_EQ(store.find(s.data()), i);
    EXPECT_FALSE(store.insert(s.data()).second);
    EXPECT_EQ(std::memcmp(store[i], s.data(), 5), 0);
  }
  s[4] = 200;
  EXPECT_FALSE(store.find(s.data()));
  EXPECT_LE(store.memory_bytes(), 10000u * 5 + 32768u * 4);
}

// A producer/consumer with a buffer of capacity 3.
Net bounded_buffer() {
  return make_net({{"Ready", 1}, {"Buf", 0}, {"Free", 3}, {"Idle", 1}}, {"Put", "Get"},
                  {{"Ready", "Put"},
                   {"Free", "Put"},
                   {"Put", "Ready"},
                   {"Put", "Buf"},
                   {"Buf", "Get"},
                   {"Idle", "Get"},
                   {"Get", "Idle"},
                   {"Get", "Free"}});
}

TEST(Explore, CountsMarkingsFiringsAndBounds) {
  const auto r = analyse(bounded_buffer());
  EXPECT_EQ(r.method, "reachability");
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.markings, 4u);  // Buf = 0..3
  EXPECT_EQ(r.firings, 6u);
  EXPECT_EQ(r.bound, 3u);
  EXPECT_EQ(r.place_bound, (std::vector<Tokens>{1, 3, 3, 1}));
  EXPECT_EQ(r.max_tokens_in_marking, 5u);
  EXPECT_EQ(r.deadlock_count, 0u);
  EXPECT_EQ(r.live, true);
  EXPECT_EQ(r.reversible, true);
  EXPECT_EQ(r.home_marking_count, 4u);
}

TEST(Explore, DeadlocksAndDeadTransitions) {
  // A -> T -> B; U needs C which is never marked.
  const auto net =
      make_net({{"A", 1}, {"B", 0}, {"C", 0}}, {"T", "U"}, {{"A", "T"}, {"T", "B"}, {"C", "U"}});
  const auto r = analyse(net);
  EXPECT_EQ(r.markings, 2u);
  EXPECT_EQ(r.deadlock_count, 1u);
  ASSERT_EQ(r.deadlocks.size(), 1u);
  EXPECT_EQ(r.deadlocks[0], (Marking{0, 1, 0}));
  EXPECT_EQ(r.quasi_live, false);
  EXPECT_EQ(r.dead_transitions, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(r.live, false);
  EXPECT_EQ(r.reversible, false);
  EXPECT_EQ(r.home_marking_count, 1u);
  EXPECT_EQ(r.markings_reaching_initial, 1u);
}

TEST(Explore, UnboundedNetGoesToCoverability) {
  // T: A -> A + B (B grows without limit); U: B -> C.
  const auto net = make_net({{"A", 1}, {"B", 0}, {"C", 0}}, {"T", "U"},
                            {{"A", "T"}, {"T", "A"}, {"T", "B"}, {"B", "U"}, {"U", "C"}});
  const auto r = analyse(net);
  EXPECT_EQ(r.method, "coverability");
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.bounded, false);
  EXPECT_EQ(r.unbounded_places, (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(r.quasi_live, true);
  EXPECT_FALSE(r.live);
}

TEST(Explore, WidensFieldsWhenNoInvariantBoundsAPlace) {
  // B is bounded (by 6) but no P-invariant shows it; the explorer widens its field.
  const auto net = make_net({{"A", 3}, {"B", 0}}, {"T"}, {{"A", "T"}, {"T", "B", 2}});
  const auto r = analyse(net);
  EXPECT_EQ(r.method, "reachability");
  EXPECT_EQ(r.markings, 4u);
  EXPECT_EQ(r.bound, 6u);
  const auto narrow = explore(net, LayoutHints{{3, 1}, {}, {}}, {});
  EXPECT_GT(narrow.layout_restarts, 0u);
  EXPECT_EQ(narrow.states, 4u);
  EXPECT_EQ(narrow.place_bound, (std::vector<Tokens>{3, 6}));
}

// What a search sees: each marking once, in breadth-first order, with a parent and transition
// that lead to it; everything again after a widening restart; and a stop when it says so.
class RecordingVisitor final : public ExplorationVisitor {
 public:
  explicit RecordingVisitor(std::size_t stop_after) : stop_after_(stop_after) {}
  void restart() override {
    ++restarts;
    seen.clear();
    parents.clear();
    via.clear();
  }
  bool discovered(std::uint32_t index, std::uint32_t parent, std::uint32_t transition,
                  const Tokens* marking) override {
    EXPECT_EQ(index, seen.size());
    seen.emplace_back(marking, marking + 2);
    parents.push_back(parent);
    via.push_back(transition);
    return seen.size() < stop_after_;
  }
  int restarts = 0;
  std::vector<Marking> seen;
  std::vector<std::uint32_t> parents, via;

 private:
  std::size_t stop_after_;
};

TEST(Explore, AVisitorSeesEveryMarkingOnceWithHowItWasReached) {
  const auto net = make_net({{"A", 3}, {"B", 0}}, {"T"}, {{"A", "T"}, {"T", "B", 2}});
  RecordingVisitor all(100);
  const auto space = explore(net, LayoutHints{{3, 1}, {}, {}}, {}, &all);  // B too narrow
  ASSERT_TRUE(space.complete);
  EXPECT_GT(space.layout_restarts, 0u);
  EXPECT_EQ(all.restarts, static_cast<int>(space.layout_restarts) + 1);
  ASSERT_EQ(all.seen.size(), 4u);
  EXPECT_EQ(all.seen[0], net.initial_marking());
  EXPECT_EQ(all.via[0], ExplorationVisitor::kNoTransition);
  for (std::size_t i = 1; i < all.seen.size(); ++i) {
    EXPECT_LT(all.parents[i], i);
    EXPECT_EQ(fire(net, all.seen[all.parents[i]], all.via[i]), all.seen[i]);
  }
  RecordingVisitor two(2);
  const auto stopped = explore(net, {}, {}, &two);
  EXPECT_FALSE(stopped.complete);
  EXPECT_TRUE(stopped.stopped_by_visitor);
  EXPECT_FALSE(stopped.graph);
  EXPECT_EQ(two.seen.size(), 2u);
}

TEST(Explore, ImpliedPlacesGiveTheSameStateSpace) {
  const auto net = bounded_buffer();
  const auto hints = layout_from_invariants(net, p_invariants(net).vectors);
  ASSERT_FALSE(hints.implied.empty());  // Buf + Free = 3 determines one of them
  const auto packed = explore(net, hints, {});
  const auto plain = explore(net, {}, {});
  EXPECT_LT(packed.codec->bits(), plain.codec->bits());
  ASSERT_EQ(packed.states, plain.states);
  EXPECT_EQ(packed.firings, plain.firings);
  EXPECT_EQ(packed.place_bound, plain.place_bound);
  EXPECT_EQ(packed.max_tokens_in_marking, plain.max_tokens_in_marking);
  EXPECT_TRUE(packed.edge_target == plain.edge_target);
  for (std::uint32_t i = 0; i < packed.states; ++i) EXPECT_EQ(packed.marking(i), plain.marking(i));
}

// Random small conservative nets (self-loops, arcs of weight 2, constant places): the explorer
// with every compression the P-invariants prove against the brute-force token game. It once
// fired a transition triggered by one implied place on the previous state's value of another
// (net 164 of seed 29: 3 markings, explored as a hundred million).
TEST(Explore, RandomNetsAgreeWithTheTokenGame) {
  for (const std::uint64_t seed : {1, 2, 3, 4, 5, 6, 29}) {
    std::mt19937_64 rng(seed);
    for (int n = 0; n < 300; ++n) {
      const auto net = random_net(rng);
      const auto brute = all_reachable(net);
      std::uint64_t firings = 0, deadlocks = 0;
      for (const auto& m : brute) {
        const auto enabled = enabled_transitions(net, m).size();
        firings += enabled;
        deadlocks += enabled == 0;
      }
      const auto hints = layout_from_invariants(net, p_invariants(net).vectors);
      ExplorationLimits limits;
      limits.max_states = 100'000;
      const auto space = explore(net, hints, limits);
      ASSERT_TRUE(space.complete) << "seed " << seed << " net " << n;
      EXPECT_EQ(space.states, brute.size()) << "seed " << seed << " net " << n;
      EXPECT_EQ(space.firings, firings) << "seed " << seed << " net " << n;
      EXPECT_EQ(space.deadlock_count, deadlocks) << "seed " << seed << " net " << n;
    }
  }
}

// Liveness, reversibility and home markings straight from their definitions on the brute-force
// token game (every marking's reachable set), against the SCC pass with its sweeps and with
// Tarjan alone (max_sweeps 0). The nets are chosen so that many are not reversible and some
// have several bottom components.
TEST(Components, RandomNetsAgreeWithTheDefinitions) {
  std::mt19937_64 rng(7);
  int irreversible = 0, several_bottoms = 0;
  for (int n = 0; n < 1500; ++n) {
    const auto net = random_net(rng);
    const auto markings = all_reachable(net);
    std::map<Marking, std::size_t> index;
    for (std::size_t i = 0; i < markings.size(); ++i) index[markings[i]] = i;
    const std::size_t N = markings.size(), T = net.transition_count();
    std::vector<std::vector<bool>> reach(N, std::vector<bool>(N, false));
    for (std::size_t i = 0; i < N; ++i) {
      std::vector<std::size_t> frontier{i};
      reach[i][i] = true;
      while (!frontier.empty()) {
        const auto v = frontier.back();
        frontier.pop_back();
        for (std::size_t t = 0; t < T; ++t) {
          if (const auto next = fire(net, markings[v], t)) {
            const auto w = index.at(*next);
            if (!reach[i][w]) {
              reach[i][w] = true;
              frontier.push_back(w);
            }
          }
        }
      }
    }
    std::uint64_t reaching_initial = 0, homes = 0, bottoms = 0;
    for (std::size_t i = 0; i < N; ++i) reaching_initial += reach[i][0];
    for (std::size_t j = 0; j < N; ++j) {
      bool home = true;
      for (std::size_t i = 0; i < N; ++i) home = home && reach[i][j];
      homes += home;
      // j is in a bottom component iff everything it reaches reaches it back; count each
      // component once, by its first member.
      bool bottom = true, first = true;
      for (std::size_t k = 0; k < N; ++k) {
        if (reach[j][k] && !reach[k][j]) bottom = false;
        if (k < j && reach[j][k] && reach[k][j]) first = false;
      }
      bottoms += bottom && first;
    }
    std::vector<bool> live(T, true);
    for (std::size_t t = 0; t < T; ++t) {
      for (std::size_t i = 0; i < N && live[t]; ++i) {
        bool enabled_later = false;
        for (std::size_t j = 0; j < N && !enabled_later; ++j) {
          enabled_later = reach[i][j] && is_enabled(net, markings[j], t);
        }
        live[t] = enabled_later;
      }
    }
    irreversible += reaching_initial < N;
    several_bottoms += bottoms > 1;
    const auto space = explore(net, layout_from_invariants(net, p_invariants(net).vectors), {});
    ASSERT_TRUE(space.graph);
    for (const unsigned sweeps : {64u, 0u}) {
      const auto scc = analyse_components(net, space, 1000, sweeps);
      const auto where = "net " + std::to_string(n) + ", sweeps " + std::to_string(sweeps);
      EXPECT_EQ(scc.states_reaching_initial, reaching_initial) << where;
      EXPECT_EQ(scc.reversible, reaching_initial == N) << where;
      EXPECT_EQ(scc.bottom_component_count, bottoms) << where;
      EXPECT_EQ(scc.home_marking_count, bottoms == 1 ? homes : 0) << where;
      EXPECT_EQ(scc.home_markings.size(), scc.home_marking_count) << where;
      for (const auto v : scc.home_markings) {
        const auto j = index.at(space.marking(v));
        for (std::size_t i = 0; i < N; ++i) EXPECT_TRUE(reach[i][j]) << where;
      }
      EXPECT_EQ(scc.transition_live, live) << where;
    }
  }
  EXPECT_GT(irreversible, 150);
  EXPECT_GT(several_bottoms, 40);
}

TEST(Explore, EdgeCaseNets) {
  // No places, no transitions: one (empty) marking, a deadlock.
  const auto empty = analyse(make_net({}, {}, {}));
  EXPECT_EQ(empty.markings, 1u);
  EXPECT_EQ(empty.deadlock_count, 1u);
  EXPECT_EQ(empty.live, true);  // vacuously: there is no transition
  // A source transition (no input place) makes its output unbounded.
  const auto source = analyse(make_net({{"P", 0}}, {"T"}, {{"T", "P"}}));
  EXPECT_EQ(source.method, "coverability");
  EXPECT_EQ(source.unbounded_places, (std::vector<std::uint32_t>{0}));
  // A sink transition (no output place) consumes the only token.
  const auto sink = analyse(make_net({{"P", 1}}, {"T"}, {{"P", "T"}}));
  EXPECT_EQ(sink.markings, 2u);
  EXPECT_EQ(sink.deadlock_count, 1u);
  // A transition that can never fire: needs two tokens on a one-token place.
  const auto never =
      analyse(make_net({{"A", 1}, {"B", 0}}, {"T", "U"},
                       {{"A", "T"}, {"T", "B"}, {"B", "T"}, {"T", "A"}, {"A", "U", 2}}));
  EXPECT_EQ(never.dead_transitions, (std::vector<std::uint32_t>{0, 1}));
}

TEST(Explore, StateLimitStopsAndSaysIncomplete) {
  AnalysisOptions o;
  o.exploration.max_states = 2;
  const auto r = analyse(bounded_buffer(), o);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.incomplete_reason, "state limit 2 reached");
  EXPECT_FALSE(r.bounded);
  EXPECT_FALSE(r.live);
}

TEST(Explore, SameResultWithAndWithoutGraph) {
  const auto net = bounded_buffer();
  ExplorationLimits with, without;
  without.build_graph = false;
  const auto a = explore(net, {}, with);
  const auto b = explore(net, {}, without);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.firings, b.firings);
  EXPECT_TRUE(a.graph);
  EXPECT_FALSE(b.graph);
  EXPECT_EQ(a.edge_target.size(), a.firings);
  for (std::uint32_t i = 0; i < a.states; ++i) EXPECT_EQ(a.marking(i), b.marking(i));
}

}  // namespace
}  // namespace pfnav::petri
