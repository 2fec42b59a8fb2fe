#include "pfnav/fault_handling/fault_proof.hpp"

#include <chrono>
#include <numeric>

#include "pfnav/petri/invariants.hpp"
#include "pfnav/petri/structure.hpp"

namespace pfnav::fault_handling {

namespace {

using petri::Query;
using petri::QueryAnswer;
using petri::StateFormula;
using petri::TemporalFormula;

StateFormula at_most(std::vector<std::uint32_t> places, std::int64_t bound) {
  StateFormula f;
  f.kind = StateFormula::Kind::kLessEqual;
  f.left.places = std::move(places);
  f.right.constant = bound;
  return f;
}

StateFormula at_least_one(std::vector<std::uint32_t> places) {
  StateFormula f;
  f.kind = StateFormula::Kind::kLessEqual;
  f.left.constant = 1;
  f.right.places = std::move(places);
  return f;
}

StateFormula combined(StateFormula::Kind kind, std::vector<StateFormula> children) {
  StateFormula f;
  f.kind = kind;
  f.children = std::move(children);
  return f;
}

TemporalFormula temporal(TemporalFormula::Kind kind, std::vector<TemporalFormula> children) {
  TemporalFormula f;
  f.kind = kind;
  f.children = std::move(children);
  return f;
}

TemporalFormula state(StateFormula s) {
  TemporalFormula f;
  f.state = std::move(s);
  return f;
}

Query always(std::string id, StateFormula f) {
  Query q;
  q.id = std::move(id);
  q.kind = Query::Kind::kAllGlobally;
  q.formula = std::move(f);
  return q;
}

std::string ids_of(const petri::Net& net, const std::vector<std::uint32_t>& places) {
  std::string out;
  for (const auto p : places) out += (out.empty() ? "" : ", ") + net.place(p).id;
  return out.empty() ? "none" : out;
}

std::string firings(const petri::Net& net, const std::vector<std::uint32_t>& trace) {
  std::string out;
  for (const auto t : trace) out += (out.empty() ? "" : " ") + net.transition(t).id;
  return out.empty() ? "(the initial marking)" : out;
}

class Prover {
 public:
  Prover(const FaultNet& f, const petri::QueryLimits& limits) : f_(f), limits_(limits) {}

  FaultProof run() {
    const auto start = std::chrono::steady_clock::now();
    FaultProof proof;
    proof.claims.push_back(conservative());
    std::vector<Query> queries = behavioural_queries();
    const auto answers = petri::check_queries(f_.net, queries, limits_);
    for (std::size_t i = 0; i < answers.size(); ++i) {
      proof.markings = std::max(proof.markings, answers[i].states);
      if (i < claims_.size()) proof.claims.push_back(judge(claims_[i], answers[i]));
    }
    proof.claims.push_back(added_transitions_fire(answers));
    proof.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return proof;
  }

 private:
  const petri::Net& net() const { return f_.net; }

  Claim conservative() const {
    Claim c{"conservative",
            "a positive P-invariant covers every place (tokens are neither made "
            "nor lost: one activity at a time)",
            Claim::Verdict::kUndecided,
            {}};
    const auto p = petri::p_invariants(net());
    // Conservativeness needs only the P-invariants (the T-invariants decide consistency, which
    // no claim is about: their enumeration can be the slowest part of the proof).
    const auto s = petri::structural_properties(net(), p, petri::InvariantSet{});
    if (!s.conservative_known) {
      c.evidence = "the P-invariants were not all found (" + p.incomplete_reason + ")";
      return c;
    }
    std::vector<bool> covered(net().place_count(), false);
    for (const auto& v : p.vectors)
      for (std::size_t i = 0; i < v.size(); ++i) covered[i] = covered[i] || v[i] > 0;
    std::vector<std::uint32_t> outside;
    for (std::uint32_t i = 0; i < covered.size(); ++i)
      if (!covered[i]) outside.push_back(i);
    c.verdict = s.conservative ? Claim::Verdict::kHolds : Claim::Verdict::kFails;
    c.evidence = s.conservative
                     ? std::to_string(p.vectors.size()) + " minimal P-invariant(s)" +
                           (s.strictly_conservative ? "; strictly conservative (every transition "
                                                      "moves one token)"
                                                    : "")
                     : "no P-invariant covers " + ids_of(net(), outside);
    return c;
  }

  std::vector<Query> behavioural_queries() {
    std::vector<Query> queries;
    std::vector<StateFormula> each_at_most_one;
    for (std::uint32_t p = 0; p < net().place_count(); ++p)
      each_at_most_one.push_back(at_most({p}, 1));
    queries.push_back(always("safe", combined(StateFormula::Kind::kAnd, each_at_most_one)));
    claims_.push_back({"safe", "no reachable marking puts two tokens in one place", {}, {}});

    std::vector<std::uint32_t> every_transition(net().transition_count());
    std::iota(every_transition.begin(), every_transition.end(), 0u);
    StateFormula live_here;
    live_here.kind = StateFormula::Kind::kFireable;
    live_here.transitions = every_transition;
    queries.push_back(always(
        "deadlocks", combined(StateFormula::Kind::kOr, {live_here, at_least_one(f_.end_places)})));
    claims_.push_back(
        {"deadlocks only at end places",
         "every dead reachable marking marks an end place (" + ids_of(net(), f_.end_places) + ")",
         {},
         {}});

    std::vector<std::uint32_t> added;
    for (auto p = static_cast<std::uint32_t>(f_.nominal_places); p < net().place_count(); ++p)
      added.push_back(p);
    for (const auto p : f_.returning_places) {
      // AG (p -> EF no added place marked)
      const auto back =
          temporal(TemporalFormula::Kind::kExistsPath,
                   {temporal(TemporalFormula::Kind::kFinally, {state(at_most(added, 0))})});
      StateFormula not_here = at_most({p}, 0);
      const auto body = temporal(TemporalFormula::Kind::kOr, {state(not_here), back});
      const auto ag = temporal(TemporalFormula::Kind::kAllPaths,
                               {temporal(TemporalFormula::Kind::kGlobally, {body})});
      std::string why;
      auto q = petri::classify_formula("returns " + net().place(p).id, ag, why);
      queries.push_back(std::move(*q));
      claims_.push_back({net().place(p).id + " returns",
                         net().place(p).id + " (" + net().place(p).name +
                             ") can always lead back to the nominal net",
                         {},
                         {}});
    }
    for (auto t = static_cast<std::uint32_t>(f_.nominal_transitions); t < net().transition_count();
         ++t) {
      StateFormula fires;
      fires.kind = StateFormula::Kind::kFireable;
      fires.transitions = {t};
      Query q;
      q.id = net().transition(t).id;
      q.kind = Query::Kind::kExistsFinally;
      q.formula = fires;
      queries.push_back(std::move(q));
    }
    return queries;
  }

  Claim judge(Claim c, const QueryAnswer& a) const {
    switch (a.verdict) {
      case QueryAnswer::Verdict::kTrue:
        c.verdict = Claim::Verdict::kHolds;
        c.evidence = std::to_string(a.states) + " reachable markings searched";
        break;
      case QueryAnswer::Verdict::kFalse:
        c.verdict = Claim::Verdict::kFails;
        c.evidence = "counterexample: " + firings(net(), a.trace);
        break;
      default:
        c.verdict = Claim::Verdict::kUndecided;
        c.evidence = "undecided: " + a.unknown_reason;
    }
    return c;
  }

  Claim added_transitions_fire(const std::vector<QueryAnswer>& answers) const {
    Claim c{"every added transition can fire",
            "each transition the faults add is enabled in some reachable marking (no fault is "
            "dead code)",
            Claim::Verdict::kHolds,
            {}};
    std::string dead, undecided;
    for (std::size_t i = claims_.size(); i < answers.size(); ++i) {
      const auto id = net().transition(f_.nominal_transitions + i - claims_.size()).id;
      if (answers[i].verdict == QueryAnswer::Verdict::kFalse)
        dead += (dead.empty() ? "" : ", ") + id;
      if (answers[i].verdict == QueryAnswer::Verdict::kUnknown)
        undecided += (undecided.empty() ? "" : ", ") + id;
    }
    const auto added = net().transition_count() - f_.nominal_transitions;
    if (!dead.empty()) {
      c.verdict = Claim::Verdict::kFails;
      c.evidence = "never enabled: " + dead;
    } else if (!undecided.empty()) {
      c.verdict = Claim::Verdict::kUndecided;
      c.evidence = "undecided within the limits: " + undecided;
    } else {
      c.evidence = std::to_string(added) + " of " + std::to_string(added) + " enabled somewhere";
    }
    return c;
  }

  const FaultNet& f_;
  petri::QueryLimits limits_;
  std::vector<Claim> claims_;  // one per query before the per-transition ones
};

}  // namespace

bool FaultProof::holds() const {
  for (const auto& c : claims)
    if (c.verdict != Claim::Verdict::kHolds) return false;
  return true;
}

bool FaultProof::decided() const {
  for (const auto& c : claims)
    if (c.verdict == Claim::Verdict::kUndecided) return false;
  return true;
}

FaultProof prove(const FaultNet& faulty, const petri::QueryLimits& limits) {
  return Prover(faulty, limits).run();
}

}  // namespace pfnav::fault_handling
