#pragma once
// The activities a mission file may bind to its places, by name. pfnav's own (Table 1's, and the
// robust net's) are registered in shipped_activities(); a program that drives its own robot adds
// its own activities and guard variables to a copy:
//
//   auto registry = supervisor::shipped_activities();
//   registry.add<Beep>("beep");               // Beep(const ActivityParameters&), Beep::schema()
//   const auto beeped = registry.add_variable("beeped", "1 once the beep sounded");
//   supervisor::Supervisor sup(mission, ctx, registry);
//
// An activity writes its variable as ctx.vars[beeped]; guards read it by name.

#include <concepts>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor {

class ActivityRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Activity>(const ActivityParameters&)>;

  struct Entry {
    std::string name;
    ActivitySchema schema;
    Factory make;
  };
  struct VariableEntry {
    std::string name, doc;
  };

  // std::invalid_argument for a name already registered or not an identifier
  // ([a-z_][a-z0-9_]*).
  void add(std::string name, ActivitySchema schema, Factory make);

  // A class with `static ActivitySchema schema()` (none: no parameters) and a constructor from
  // ActivityParameters (or a default constructor).
  template <class A>
  requires std::derived_from<A, Activity>
  void add(std::string name) {
    ActivitySchema schema;
    if constexpr (requires { A::schema(); }) schema = A::schema();
    if constexpr (std::constructible_from<A, const ActivityParameters&>) {
      add(std::move(name), std::move(schema),
          [](const ActivityParameters& p) { return std::make_unique<A>(p); });
    } else {
      add(std::move(name), std::move(schema),
          [](const ActivityParameters&) { return std::make_unique<A>(); });
    }
  }

  // A guard variable of the program's own, set by its activities (an outcome: cleared when a
  // place is entered). std::invalid_argument for a name taken (also by pfnav's variables), not
  // an identifier, or beyond Variables::kUserSlots.
  UserVariable add_variable(std::string name, std::string doc);

  // Checks the binding against its activity's schema and builds it. InputError (the binding's
  // line) for an unknown activity, an unknown parameter, a value of the wrong kind or out of
  // range.
  std::unique_ptr<Activity> make(const ActivityBinding& binding, const std::string& file) const;

  const Entry* find(std::string_view name) const;
  const std::vector<Entry>& entries() const { return entries_; }
  const std::vector<VariableEntry>& variables() const { return variables_; }
  // The variables' names, in slot order, for the guards.
  std::vector<std::string> variable_names() const;
  // "wait, search, ...", for messages.
  std::string names() const;

 private:
  std::vector<Entry> entries_;
  std::vector<VariableEntry> variables_;
};

// pfnav's own activities (docs/supervisor.md), built once.
const ActivityRegistry& shipped_activities();

}  // namespace pfnav::supervisor
