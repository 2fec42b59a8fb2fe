#pragma once
// What the query tests share: the contest models copied into tests/data/mcc with their oracle,
// replaying a firing sequence, random small nets and state formulas, the brute-force space.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/net.hpp"
#include "pfnav/petri/query.hpp"

namespace pfnav::petri {

inline const std::string kData = std::string(PFNAV_SOURCE_DIR) + "/tests/data/mcc";

#ifdef PFNAV_SANITIZED
constexpr std::uint64_t kMaxStates = 60'000;  // the larger models' properties may stay undecided
#else
constexpr std::uint64_t kMaxStates = 400'000;
#endif

inline std::vector<std::string> models() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(kData))
    if (e.is_directory()) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// The oracle's verdicts by id, the year in the property files' ids dropped ("-2025-").
inline std::map<std::string, std::string> oracle(const std::string& model) {
  std::map<std::string, std::string> out;
  std::ifstream in(kData + "/" + model + "/oracle-formulas.txt");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string kind, id, verdict;
    if (w >> kind >> id >> verdict && kind == "FORMULA") out[id] = verdict;
  }
  return out;
}

// The oracle's name for a property: its id without the year ("-2025-").
inline std::string oracle_id(const std::string& property_id) {
  return std::regex_replace(property_id, std::regex("-20[0-9][0-9]-"), "-");
}

// Replays a trace from the initial marking; the marking it ends in.
inline std::optional<Marking> replay(const Net& net, const std::vector<std::uint32_t>& trace) {
  Marking m = net.initial_marking();
  for (const auto t : trace) {
    auto next = fire(net, m, t);
    if (!next) return std::nullopt;
    m = std::move(*next);
  }
  return m;
}

// How large random_net draws a net: counts from `fewest` to `fewest + range - 1`.
struct RandomNetShape {
  std::uint64_t fewest_places = 2, place_range = 5;
  std::uint64_t fewest_transitions = 1, transition_range = 6;
  std::uint64_t token_range = 3;         // initial tokens per place: 0 to this - 1
  std::uint64_t heaviest_input_arc = 1;  // input arc weights 1 to this
};

// A random net, conservative-ish so that its state space stays finite (small by default).
inline Net random_net(std::mt19937_64& rng, const RandomNetShape& shape = {}) {
  NetBuilder b;
  const auto places = shape.fewest_places + rng() % shape.place_range;
  const auto transitions = shape.fewest_transitions + rng() % shape.transition_range;
  for (std::uint64_t p = 0; p < places; ++p)
    b.add_place({"p" + std::to_string(p), "p" + std::to_string(p), {}},
                static_cast<Tokens>(rng() % shape.token_range));
  for (std::uint64_t t = 0; t < transitions; ++t) {
    const auto id = b.add_transition({"t" + std::to_string(t), "t" + std::to_string(t), {}});
    // Conservative-ish: as many tokens in as out, so the space stays finite.
    const auto arcs = 1 + rng() % 2;
    for (std::uint64_t k = 0; k < arcs; ++k) {
      const auto weight = shape.heaviest_input_arc > 1 ? 1 + rng() % shape.heaviest_input_arc : 1;
      b.add_input_arc(static_cast<std::uint32_t>(rng() % places), id, static_cast<Tokens>(weight));
      b.add_output_arc(id, static_cast<std::uint32_t>(rng() % places), 1);
    }
  }
  return std::move(b).build();
}

inline StateFormula random_formula(std::mt19937_64& rng, const Net& net, int depth) {
  StateFormula f;
  const auto pick = rng() % (depth > 2 ? 2 : 5);
  if (pick == 0) {
    f.kind = StateFormula::Kind::kLessEqual;
    f.left.places = {static_cast<std::uint32_t>(rng() % net.place_count())};
    if (rng() % 2) f.left.places.push_back(static_cast<std::uint32_t>(rng() % net.place_count()));
    f.right.constant = static_cast<std::int64_t>(rng() % 4);
    if (rng() % 2) std::swap(f.left, f.right);
  } else if (pick == 1) {
    f.kind = StateFormula::Kind::kFireable;
    f.transitions = {static_cast<std::uint32_t>(rng() % net.transition_count())};
  } else {
    f.kind = pick == 2   ? StateFormula::Kind::kNot
             : pick == 3 ? StateFormula::Kind::kAnd
                         : StateFormula::Kind::kOr;
    const int n = pick == 2 ? 1 : 2;
    for (int k = 0; k < n; ++k) f.children.push_back(random_formula(rng, net, depth + 1));
  }
  return f;
}

inline std::vector<Marking> all_reachable(const Net& net) {
  std::set<Marking> seen{net.initial_marking()};
  std::vector<Marking> order{net.initial_marking()};
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t t = 0; t < net.transition_count(); ++t) {
      auto next = fire(net, order[i], t);
      if (next && seen.insert(*next).second) order.push_back(*next);
    }
  }
  return order;
}

}  // namespace pfnav::petri
