#include "pfnav/supervisor/supervisor.hpp"

#include <algorithm>
#include <numeric>

#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/invariants.hpp"
#include "pfnav/petri/pnml.hpp"
#include "pfnav/supervisor/verification.hpp"

namespace pfnav::supervisor {

Supervisor::Supervisor(const MissionFile& mission, Context& ctx, const ActivityRegistry& activities)
    : mission_(mission), ctx_(ctx) {
  net_ = std::make_unique<petri::Net>(
      read_named_file(mission, "net", mission.net_path, mission.net_at,
                      [](const std::string& p) { return petri::read_pnml_file(p); }));
  const auto& net = *net_;
  std::vector<Diagnostic> problems;
  // A binding's problem is reported in the file it is written in (the mission's or a base's).
  const auto problem_in = [&](const std::string& file, SourcePosition at, std::string m) {
    problems.push_back(
        Diagnostic{file.empty() ? mission.file : file, at, "mission", std::move(m), {}});
  };
  const auto problem = [&](SourcePosition at, std::string m) {
    problem_in(mission.file, at, std::move(m));
  };
  activity_.resize(net.place_count());
  activity_name_.resize(net.place_count());
  guard_text_.resize(net.transition_count());
  is_condition_.assign(net.place_count(), false);
  guard_.resize(net.transition_count());
  priority_.assign(net.transition_count(), 0);
  for (const auto& b : mission.activities) {
    const auto p = net.find_place(b.place);
    if (!p) {
      problem_in(b.file, b.position, "the net has no place '" + b.place + "'");
      continue;
    }
    try {
      activity_[*p] = activities.make(b, b.file.empty() ? mission.file : b.file);
      activity_name_[*p] = b.activity;
      is_condition_[*p] = b.activity == "none";
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  const auto user_variables = activities.variable_names();
  for (const auto& b : mission.transitions) {
    const auto t = net.find_transition(b.transition);
    if (!t) {
      problem_in(b.file, b.position, "the net has no transition '" + b.transition + "'");
      continue;
    }
    try {
      guard_[*t].emplace(b.guard, ctx.vars, b.file.empty() ? mission.file : b.file, b.position,
                         user_variables);
      priority_[*t] = b.priority;
      guard_text_[*t] = b.guard;
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    if (!activity_[p])
      problem(mission.places_at,
              "place " + net.place(p).id + " (" + net.place(p).name + ") has no activity");
  }
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    if (!guard_[t])
      problem(mission.transitions_at, "transition " + net.transition(t).id + " (" +
                                          net.transition(t).name + ") has no guard");
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  require_properties(mission, net);  // a net that fails its `verify:` properties never runs
  order_.resize(net.transition_count());
  std::iota(order_.begin(), order_.end(), 0u);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return priority_[a] < priority_[b]; });
  p_invariants_ = petri::p_invariants(net).vectors;
  marking_ = net.initial_marking();
  for (const auto& x : p_invariants_) {
    std::int64_t total = 0;
    for (std::size_t p = 0; p < x.size(); ++p)
      total += x[p] * static_cast<std::int64_t>(marking_[p]);
    invariant_totals_.push_back(total);
  }
  fired_.reserve(static_cast<std::size_t>(std::min(mission.cycle_limit, 100000)));
  ctx.vars.clear_outcomes();
  ctx.look();
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    if (marking_[p] > 0) activity_[p]->enter(ctx);
  }
}

Supervisor::~Supervisor() = default;

std::size_t Supervisor::current_place() const {
  for (std::size_t p = 0; p < marking_.size(); ++p) {
    if (marking_[p] > 0 && !is_condition_[p]) return p;
  }
  return 0;
}

void Supervisor::enter(std::size_t place) {
  at_place_ = place;
  activity_[place]->enter(ctx_);
}

void Supervisor::fire(std::uint32_t t) {
  const auto& net = *net_;
  // Conformance: the transition is enabled (the caller checked), and firing keeps the
  // P-invariants.
  for (const auto& e : net.effect(t)) {
    marking_[e.place] =
        static_cast<petri::Tokens>(static_cast<std::int64_t>(marking_[e.place]) + e.delta);
  }
  for (std::size_t i = 0; i < p_invariants_.size(); ++i) {
    std::int64_t total = 0;
    for (std::size_t p = 0; p < marking_.size(); ++p)
      total += p_invariants_[i][p] * static_cast<std::int64_t>(marking_[p]);
    if (total != invariant_totals_[i])
      throw std::logic_error("conformance: firing " + net.transition(t).id +
                             " broke a P-invariant");
  }
  fired_.push_back(t);
  ctx_.vars.clear_outcomes();
  for (const auto& e : net.effect(t)) {
    if (e.delta > 0) enter(e.place);
  }
}

bool Supervisor::fire_by_hand(std::uint32_t t) {
  if (ctx_.finished || t >= net_->transition_count() || !petri::is_enabled(*net_, marking_, t))
    return false;
  fire(t);
  return true;
}

bool Supervisor::run_cycle() {
  const auto& net = *net_;
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    at_place_ = p;
    if (marking_[p] > 0) activity_[p]->step(ctx_);
    if (ctx_.finished) return false;
  }
  at_place_ = kNowhere;
  for (const auto t : order_) {
    at_transition_ = t;
    if (!petri::is_enabled(net, marking_, t) || !guard_[t]->holds()) continue;
    fire(t);
    break;
  }
  return true;
}

std::string Supervisor::where_in_cycle() const {
  const auto& net = *net_;
  const auto place = [&] {
    return "place " + net.place(at_place_).id + " (activity " + activity_name_[at_place_] + ")";
  };
  if (at_transition_ == kNowhere) return at_place_ == kNowhere ? "no place" : place();
  const std::string transition = "transition " + net.transition(at_transition_).id + " (guard '" +
                                 guard_text_[at_transition_] + "')";
  return at_place_ == kNowhere ? transition : transition + ", entering " + place();
}

bool Supervisor::cycle() {
  if (ctx_.finished) return false;
  ++cycles_;
  at_place_ = at_transition_ = kNowhere;
  // No cost when nothing throws; when something does, the user learns where.
  bool stepped = false;
  try {
    stepped = run_cycle();
  } catch (const InputError& e) {
    auto diagnostics = e.diagnostics();
    for (auto& d : diagnostics)
      d.hint += (d.hint.empty() ? "" : "; ") + std::string("raised in cycle ") +
                std::to_string(cycles_) + ", " + where_in_cycle();
    throw InputError(std::move(diagnostics));
  } catch (const std::exception& e) {
    throw ControlCycleError(cycles_, where_in_cycle(), e.what());
  }
  at_place_ = at_transition_ = kNowhere;
  if (!stepped) return false;  // an activity ended the mission: no transition was evaluated
  if (ctx_.robot.time_s() > mission_.time_limit_s || cycles_ >= mission_.cycle_limit)
    ctx_.finished = "timeout";
  return ctx_.finished == nullptr;
}

}  // namespace pfnav::supervisor
