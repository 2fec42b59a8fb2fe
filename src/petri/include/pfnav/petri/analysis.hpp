#pragma once
// The whole analysis of a net, as `pfnav analyze` reports it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pfnav/petri/coverability.hpp"
#include "pfnav/petri/invariants.hpp"
#include "pfnav/petri/liveness.hpp"
#include "pfnav/petri/net.hpp"
#include "pfnav/petri/state_space.hpp"
#include "pfnav/petri/structure.hpp"

namespace pfnav::petri {

struct AnalysisOptions {
  ExplorationLimits exploration;
  InvariantLimits invariants;
  std::uint64_t max_coverability_nodes = 100'000;
};

struct AnalysisReport {
  StructuralProperties structure;
  InvariantSet p_invariants, t_invariants;
  std::vector<std::uint64_t> structural_bound;  // UINT64_MAX: no P-invariant bounds the place

  // "reachability" when the state space was explored, "coverability" when the net is
  // unbounded (then only the coverability graph was built).
  std::string method = "reachability";
  bool complete = false;
  std::string incomplete_reason;
  std::uint64_t markings = 0;
  std::uint64_t firings = 0;
  std::optional<bool> bounded;
  std::optional<std::uint64_t> bound;  // max tokens in one place
  std::vector<Tokens> place_bound;
  std::vector<std::uint32_t> unbounded_places;
  std::optional<std::uint64_t> max_tokens_in_marking;
  std::optional<std::uint64_t> deadlock_count;
  std::vector<Marking> deadlocks;
  std::optional<bool> reversible;
  std::optional<std::uint64_t> home_marking_count;
  std::vector<Marking> home_markings;  // the first few
  std::optional<std::uint64_t> markings_reaching_initial;

  std::optional<bool> quasi_live;
  std::optional<bool> live;
  std::vector<std::uint32_t> dead_transitions;      // never enabled
  std::vector<std::uint32_t> not_live_transitions;  // can be disabled forever

  // How the state space was stored.
  std::size_t state_bits = 0;
  std::size_t state_bytes = 0;
  std::size_t one_hot_groups = 0;
  std::size_t store_bytes = 0;
  std::size_t graph_bytes = 0;
  double exploration_seconds = 0;
  double components_seconds = 0;  // the SCC pass: liveness, reversibility, home markings
  double seconds = 0;             // the whole analysis, invariants included
};

AnalysisReport analyse(const Net& net, const AnalysisOptions& options = {});

// The JSON of the `pfnav analyze --json` contract (docs/cli.md).
std::string report_json(const Net& net, const AnalysisReport& report);
// A readable report.
std::string report_text(const Net& net, const AnalysisReport& report);
// W as a matrix, places as rows and transitions as columns, like eq. 2 of the paper.
std::string incidence_matrix_text(const Net& net);

}  // namespace pfnav::petri
