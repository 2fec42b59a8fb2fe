#include "pfnav/supervisor/activity_registry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pfnav::supervisor {

namespace {

bool identifier(const std::string& name) {
  if (name.empty() || name.size() > 64 ||
      !(std::islower(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) ||
           std::isdigit(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string number_text(double v) {
  std::string t = std::to_string(v);
  t.erase(t.find_last_not_of('0') + 1);
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t;
}

std::string with_unit(const ParameterSpec& s) {
  if (s.unit.empty()) return "";
  return s.unit == "°" ? s.unit : " " + s.unit;
}

}  // namespace

ActivityParameters::ActivityParameters(const ActivityBinding& binding, const std::string& file,
                                       const ActivitySchema& schema)
    : binding_(binding), file_(file) {
  const auto fail = [&](const std::string& message) {
    throw InputError(Diagnostic{
        file, binding.position, "mission", "place " + binding.place + ": " + message, {}});
  };
  for (const auto& entry : binding.parameters) {
    // (Not a structured binding: clang 14 cannot capture one in the lambda below.)
    const std::string& name = entry.first;
    const std::vector<double>& given = entry.second;
    const auto spec = std::find_if(schema.parameters.begin(), schema.parameters.end(),
                                   [&](const ParameterSpec& s) { return s.name == name; });
    if (spec == schema.parameters.end()) {
      std::vector<std::string> names;
      for (const auto& s : schema.parameters) names.push_back(s.name);
      std::sort(names.begin(), names.end());
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      fail("activity '" + binding.activity + "' has no parameter '" + name + "'" +
           (list.empty() ? "" : " (it has " + list + ")"));
    }
    if (spec->kind != ParameterSpec::Kind::kList && given.size() != 1)
      fail("'" + name + "' is one number");
    if (given.empty()) fail("'" + name + "' is one or more numbers");
    for (const double x : given) {
      if (spec->kind == ParameterSpec::Kind::kFlag) {
        if (x != 0 && x != 1) fail("'" + name + "' is 0 or 1, not " + number_text(x));
        continue;
      }
      const bool whole = spec->kind == ParameterSpec::Kind::kWhole;
      if (!(x >= spec->min && x <= spec->max) || (whole && x != std::floor(x)))
        fail("'" + name + "' is " + (whole ? "a whole number" : "a number") + " from " +
             number_text(spec->min) + " to " + number_text(spec->max) + with_unit(*spec) +
             ", not " + number_text(x));
    }
  }
  for (const auto& s : schema.parameters) {
    const auto it = binding.parameters.find(s.name);
    values_.emplace(s.name, it == binding.parameters.end() ? s.fallback : it->second);
  }
}

const std::vector<double>& ActivityParameters::values(std::string_view name) const {
  const auto it = values_.find(name);
  // The activity asked for a parameter its own schema lacks: a bug in its code, not the file's.
  if (it == values_.end())
    throw std::logic_error("activity '" + binding_.activity + "' reads parameter '" +
                           std::string(name) + "', which its schema does not declare");
  return it->second;
}

double ActivityParameters::number(std::string_view name) const {
  const auto& v = values(name);
  if (v.size() != 1)
    throw std::logic_error("parameter '" + std::string(name) + "' has no single default");
  return v[0];
}

int ActivityParameters::whole(std::string_view name) const {
  return static_cast<int>(number(name));
}

bool ActivityParameters::flag(std::string_view name) const {
  return number(name) != 0;
}

const std::vector<double>& ActivityParameters::list(std::string_view name) const {
  return values(name);
}

void ActivityRegistry::add(std::string name, ActivitySchema schema, Factory make) {
  if (!identifier(name))
    throw std::invalid_argument("activity name '" + name + "' is not [a-z_][a-z0-9_]*");
  if (find(name) != nullptr)
    throw std::invalid_argument("activity '" + name + "' is registered already");
  if (!make) throw std::invalid_argument("activity '" + name + "' has no factory");
  for (const auto& p : schema.parameters) {
    if (!identifier(p.name))
      throw std::invalid_argument("activity '" + name + "': parameter name '" + p.name +
                                  "' is not [a-z_][a-z0-9_]*");
    if (p.kind != ParameterSpec::Kind::kList && p.fallback.size() != 1)
      throw std::invalid_argument("activity '" + name + "': parameter '" + p.name +
                                  "' needs one default");
  }
  entries_.push_back(Entry{std::move(name), std::move(schema), std::move(make)});
}

UserVariable ActivityRegistry::add_variable(std::string name, std::string doc) {
  if (!identifier(name))
    throw std::invalid_argument("variable name '" + name + "' is not [a-z_][a-z0-9_]*");
  const bool shipped = std::find(kVarNames.begin(), kVarNames.end(), name) != kVarNames.end();
  const bool added = std::any_of(variables_.begin(), variables_.end(),
                                 [&](const VariableEntry& v) { return v.name == name; });
  if (shipped || added) throw std::invalid_argument("variable '" + name + "' exists already");
  if (variables_.size() >= Variables::kUserSlots)
    throw std::invalid_argument("no room for variable '" + name + "': at most " +
                                std::to_string(Variables::kUserSlots) + " can be added");
  variables_.push_back(VariableEntry{std::move(name), std::move(doc)});
  return UserVariable{variables_.size() - 1};
}

std::unique_ptr<Activity> ActivityRegistry::make(const ActivityBinding& binding,
                                                 const std::string& file) const {
  const auto* entry = find(binding.activity);
  if (entry == nullptr)
    throw InputError(Diagnostic{file,
                                binding.position,
                                "mission",
                                "place " + binding.place + ": unknown activity '" +
                                    binding.activity + "' (known: " + names() + ")",
                                {}});
  return entry->make(ActivityParameters(binding, file, entry->schema));
}

const ActivityRegistry::Entry* ActivityRegistry::find(std::string_view name) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& e) { return e.name == name; });
  return it == entries_.end() ? nullptr : &*it;
}

std::vector<std::string> ActivityRegistry::variable_names() const {
  std::vector<std::string> names;
  for (const auto& v : variables_) names.push_back(v.name);
  return names;
}

std::string ActivityRegistry::names() const {
  std::string list;
  for (const auto& e : entries_) list += (list.empty() ? "" : ", ") + e.name;
  return list;
}

}  // namespace pfnav::supervisor
