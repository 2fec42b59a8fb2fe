#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/firing.hpp"

namespace pfnav::petri {

namespace {

using nlohmann::ordered_json;

template <class T>
ordered_json optional_json(const std::optional<T>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}

ordered_json marking_json(const Net& net, const Marking& m) {
  ordered_json j = ordered_json::object();
  for (std::size_t p = 0; p < m.size(); ++p) {
    if (m[p] != 0) j[net.place(p).id] = m[p];
  }
  return j;
}

ordered_json invariants_json(const std::vector<std::vector<std::int64_t>>& vs, const auto& id_of) {
  ordered_json a = ordered_json::array();
  for (const auto& v : vs) {
    ordered_json j = ordered_json::object();
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] != 0) j[id_of(i)] = v[i];
    }
    a.push_back(j);
  }
  return a;
}

ordered_json ids_json(const std::vector<std::uint32_t>& items, const auto& id_of) {
  ordered_json a = ordered_json::array();
  for (auto i : items) a.push_back(id_of(i));
  return a;
}

std::string yes_no(bool b) {
  return b ? "yes" : "no";
}
std::string yes_no(const std::optional<bool>& b) {
  return b ? yes_no(*b) : "unknown";
}

std::string invariant_text(const std::vector<std::int64_t>& v, const auto& id_of) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] == 0) continue;
    if (!out.empty()) out += " + ";
    if (v[i] != 1) out += std::to_string(v[i]) + "·";
    out += id_of(i);
  }
  return out;
}

std::string id_list(const std::vector<std::uint32_t>& items, const auto& id_of) {
  std::string out;
  for (auto i : items) out += (out.empty() ? "" : ", ") + id_of(i);
  return out.empty() ? "none" : out;
}

}  // namespace

std::string report_json(const Net& net, const AnalysisReport& r) {
  const auto place_id = [&](std::size_t p) { return net.place(p).id; };
  const auto transition_id = [&](std::size_t t) { return net.transition(t).id; };
  ordered_json j;
  j["net"] = net.id();
  j["places"] = net.place_count();
  j["transitions"] = net.transition_count();
  const auto& s = r.structure;
  j["structure"] = {
      {"pure", s.pure},
      {"ordinary", s.ordinary},
      {"state_machine", s.state_machine},
      {"marked_graph", s.marked_graph},
      {"free_choice", s.free_choice},
      {"extended_free_choice", s.extended_free_choice},
      {"conservative", s.conservative_known || s.conservative ? ordered_json(s.conservative)
                                                              : ordered_json(nullptr)},
      {"strictly_conservative", s.strictly_conservative},
      {"consistent",
       s.consistent_known || s.consistent ? ordered_json(s.consistent) : ordered_json(nullptr)},
  };
  ordered_json deadlocks = ordered_json::array();
  for (const auto& m : r.deadlocks) deadlocks.push_back(marking_json(net, m));
  ordered_json homes = ordered_json::array();
  for (const auto& m : r.home_markings) homes.push_back(marking_json(net, m));
  const bool safe = r.bound && *r.bound <= 1;
  j["reachability"] = {
      {"method", r.method},
      {"complete", r.complete},
      {"incomplete_reason", r.complete ? ordered_json(nullptr) : ordered_json(r.incomplete_reason)},
      {"markings", r.markings},
      {"firings", r.method == "reachability" ? ordered_json(r.firings) : ordered_json(nullptr)},
      {"bounded", optional_json(r.bounded)},
      {"bound", optional_json(r.bound)},
      {"safe", r.bound ? ordered_json(safe)
                       : (r.bounded == false ? ordered_json(false) : ordered_json(nullptr))},
      {"max_tokens_in_marking", optional_json(r.max_tokens_in_marking)},
      {"deadlock_count", optional_json(r.deadlock_count)},
      {"deadlocks", deadlocks},
      {"reversible", optional_json(r.reversible)},
      {"home_marking_count", optional_json(r.home_marking_count)},
      {"home_markings", homes},
      {"markings_reaching_initial", optional_json(r.markings_reaching_initial)},
      {"unbounded_places", ids_json(r.unbounded_places, place_id)},
      {"state_bits", r.state_bits},
      {"store_bytes_per_marking", r.markings ? ordered_json(static_cast<double>(r.store_bytes) /
                                                            static_cast<double>(r.markings))
                                             : ordered_json(nullptr)},
      {"seconds", r.exploration_seconds},
      {"components_seconds", r.components_seconds},
  };
  j["liveness"] = {
      {"quasi_live", optional_json(r.quasi_live)},
      {"live", optional_json(r.live)},
      {"dead_transitions", ids_json(r.dead_transitions, transition_id)},
      {"not_live_transitions",
       r.live ? ids_json(r.not_live_transitions, transition_id) : ordered_json(nullptr)},
  };
  j["p_invariants"] = invariants_json(r.p_invariants.vectors, place_id);
  j["p_invariants_complete"] = r.p_invariants.complete;
  j["t_invariants"] = invariants_json(r.t_invariants.vectors, transition_id);
  j["t_invariants_complete"] = r.t_invariants.complete;
  j["seconds"] = r.seconds;
  // A stopped enumeration: what it found is above; here the space every solution lies in.
  if (!r.p_invariants.complete) {
    j["p_invariants_incomplete_reason"] = r.p_invariants.incomplete_reason;
    j["p_invariant_basis"] = invariants_json(r.p_invariants.basis, place_id);
  }
  if (!r.t_invariants.complete) {
    j["t_invariants_incomplete_reason"] = r.t_invariants.incomplete_reason;
    j["t_invariant_basis"] = invariants_json(r.t_invariants.basis, transition_id);
  }
  return j.dump(2) + "\n";
}

namespace {

void structure_text(std::ostream& o, const Net& net, const StructuralProperties& s) {
  const auto place_id = [&](std::size_t p) { return net.place(p).id; };
  const auto transition_id = [&](std::size_t t) { return net.transition(t).id; };
  o << "structure\n"
    << "  pure                  " << yes_no(s.pure);
  if (!s.pure) {
    o << " (" << s.self_loops.size() << " self-loops:";
    for (std::size_t k = 0; k < std::min<std::size_t>(3, s.self_loops.size()); ++k) {
      o << ' ' << place_id(s.self_loops[k].place) << "<->"
        << transition_id(s.self_loops[k].transition);
    }
    o << (s.self_loops.size() > 3 ? " ...)" : ")");
  }
  o << "\n  ordinary              " << yes_no(s.ordinary) << "\n"
    << "  state machine         " << yes_no(s.state_machine) << "\n"
    << "  marked graph          " << yes_no(s.marked_graph) << "\n"
    << "  free choice           " << yes_no(s.free_choice) << "\n"
    << "  conservative          "
    << (s.conservative || s.conservative_known ? yes_no(s.conservative) : "unknown")
    << (s.strictly_conservative ? " (strictly: every transition keeps the token count)" : "")
    << "\n  consistent            "
    << (s.consistent || s.consistent_known ? yes_no(s.consistent) : "unknown") << "\n\n";
}

void state_space_text(std::ostream& o, const Net& net, const AnalysisReport& r) {
  const auto place_id = [&](std::size_t p) { return net.place(p).id; };
  o << "state space (" << r.method << (r.complete ? "" : ", INCOMPLETE: " + r.incomplete_reason)
    << ")\n"
    << "  markings              " << r.markings << "\n";
  if (r.method == "reachability") o << "  firings               " << r.firings << "\n";
  o << "  bounded               " << yes_no(r.bounded);
  if (r.bound) o << " (bound " << *r.bound << (*r.bound <= 1 ? ", safe" : ", not safe") << ")";
  if (!r.unbounded_places.empty())
    o << " (unbounded: " << id_list(r.unbounded_places, place_id) << ")";
  o << "\n";
  if (r.max_tokens_in_marking) o << "  max tokens / marking  " << *r.max_tokens_in_marking << "\n";
  if (r.deadlock_count) {
    o << "  deadlocks             " << *r.deadlock_count;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, r.deadlocks.size()); ++k) {
      o << ' ' << format_marking(net, r.deadlocks[k]);
    }
    o << (*r.deadlock_count > 3 ? " ...\n" : "\n");
  }
  o << "  reversible            " << yes_no(r.reversible) << "\n";
  if (r.home_marking_count) {
    o << "  home markings         " << *r.home_marking_count;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, r.home_markings.size()); ++k) {
      o << ' ' << format_marking(net, r.home_markings[k]);
    }
    o << (*r.home_marking_count > 3 ? " ...\n" : "\n");
  }
  if (r.markings_reaching_initial) {
    o << "  can return to m0      from " << *r.markings_reaching_initial << " of " << r.markings
      << " markings\n";
  }
  if (r.state_bytes) {
    o << "  stored as             " << r.state_bits << " bits/marking (" << r.one_hot_groups
      << " one-hot groups), " << std::fixed << std::setprecision(1)
      << static_cast<double>(r.store_bytes) /
             static_cast<double>(std::max<std::uint64_t>(1, r.markings))
      << " bytes/marking with the index, " << std::setprecision(3) << r.exploration_seconds
      << " s\n";
  }
  if (r.components_seconds > 0) {
    o << "  components            " << std::fixed << std::setprecision(3) << r.components_seconds
      << " s (liveness, reversibility, home markings)\n";
  }
}

void liveness_and_invariants_text(std::ostream& o, const Net& net, const AnalysisReport& r) {
  const auto place_id = [&](std::size_t p) { return net.place(p).id; };
  const auto transition_id = [&](std::size_t t) { return net.transition(t).id; };
  o << "\nliveness\n"
    << "  quasi-live            " << yes_no(r.quasi_live) << "\n"
    << "  live                  " << yes_no(r.live) << "\n"
    << "  dead transitions      " << id_list(r.dead_transitions, transition_id) << "\n";
  if (r.live)
    o << "  not live              " << id_list(r.not_live_transitions, transition_id) << "\n";

  const auto stopped = [](const InvariantSet& inv) -> std::string {
    if (inv.complete) return "";
    return " INCOMPLETE: " + inv.incomplete_reason + "; " + std::to_string(inv.vectors.size()) +
           " found before it; every solution lies in a space of dimension " +
           std::to_string(inv.basis.size()) + " (a basis: --json)";
  };
  o << "\nP-invariants (minimal support, x^T·W = 0)" << stopped(r.p_invariants) << "\n";
  for (const auto& v : r.p_invariants.vectors) {
    std::int64_t weighted = 0;
    for (std::size_t p = 0; p < v.size(); ++p) weighted += v[p] * net.initial_marking()[p];
    o << "  " << invariant_text(v, place_id) << " = " << weighted << "\n";
  }
  if (r.p_invariants.vectors.empty()) o << "  none\n";
  o << "T-invariants (minimal support, W·y = 0)" << stopped(r.t_invariants) << "\n";
  for (const auto& v : r.t_invariants.vectors)
    o << "  " << invariant_text(v, transition_id) << "\n";
  if (r.t_invariants.vectors.empty()) o << "  none\n";
}

}  // namespace

std::string report_text(const Net& net, const AnalysisReport& r) {
  std::ostringstream o;
  o << "net " << net.id() << ": " << net.place_count() << " places, " << net.transition_count()
    << " transitions\n\n";
  structure_text(o, net, r.structure);
  state_space_text(o, net, r);
  liveness_and_invariants_text(o, net, r);
  return o.str();
}

std::string incidence_matrix_text(const Net& net) {
  std::size_t width = 2;
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    width = std::max(width, net.transition(t).id.size());
    for (std::size_t p = 0; p < net.place_count(); ++p) {
      width = std::max(width, std::to_string(net.incidence(p, t)).size());
    }
  }
  std::size_t label = 1;
  for (std::size_t p = 0; p < net.place_count(); ++p)
    label = std::max(label, net.place(p).id.size());
  std::ostringstream o;
  o << "W = Post - Pre (" << net.place_count() << " places x " << net.transition_count()
    << " transitions)\n"
    << std::setw(static_cast<int>(label)) << "";
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    o << ' ' << std::setw(static_cast<int>(width)) << net.transition(t).id;
  }
  o << "\n";
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    o << std::setw(static_cast<int>(label)) << std::left << net.place(p).id << std::right;
    for (std::size_t t = 0; t < net.transition_count(); ++t) {
      o << ' ' << std::setw(static_cast<int>(width)) << net.incidence(p, t);
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace pfnav::petri
