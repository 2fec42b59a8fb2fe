// pfnav mission activities | variables: what a mission file may bind and test, with docs —
// generated from the registry and the variable table, so it cannot fall behind the code.

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "pfnav/supervisor/activity_registry.hpp"

namespace pfnav::cli {

namespace {

const char* kind_name(supervisor::ParameterSpec::Kind k) {
  using Kind = supervisor::ParameterSpec::Kind;
  switch (k) {
    case Kind::kNumber:
      return "number";
    case Kind::kWhole:
      return "whole";
    case Kind::kFlag:
      return "flag";
    case Kind::kList:
      return "list";
  }
  return "number";
}

std::string numbers(const std::vector<double>& v) {
  std::string out;
  for (const double x : v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    out += (out.empty() ? "" : ", ") + std::string(buf);
  }
  return v.size() == 1 ? out : "[" + out + "]";
}

// `text` padded with spaces to `width` characters (UTF-8: "°" is one character, two bytes).
std::string padded(const std::string& text, std::size_t width) {
  std::size_t chars = 0;
  for (const unsigned char c : text) chars += (c & 0xC0) != 0x80;
  return text + std::string(width > chars ? width - chars : 0, ' ');
}

int list_activities(bool json) {
  const auto& registry = supervisor::shipped_activities();
  if (json) {
    auto out = nlohmann::json::array();
    for (const auto& e : registry.entries()) {
      auto params = nlohmann::json::array();
      for (const auto& p : e.schema.parameters)
        params.push_back({{"name", p.name},
                          {"kind", kind_name(p.kind)},
                          {"unit", p.unit},
                          {"default", p.fallback},
                          {"min", p.min},
                          {"max", p.max},
                          {"doc", p.doc}});
      out.push_back({{"name", e.name}, {"doc", e.schema.doc}, {"parameters", params}});
    }
    std::cout << out.dump(1) << "\n";
    return kExitOk;
  }
  for (const auto& e : registry.entries()) {
    std::printf("%s\n  %s\n", e.name.c_str(), e.schema.doc.c_str());
    for (const auto& p : e.schema.parameters) {
      const std::string range =
          p.kind == supervisor::ParameterSpec::Kind::kFlag
              ? "0 or 1"
              : numbers({p.min}) + " to " + numbers({p.max}) + (p.unit.empty() ? "" : " " + p.unit);
      std::printf("  %s %s default %s %s %s\n", padded(p.name, 16).c_str(),
                  padded(kind_name(p.kind), 6).c_str(), padded(numbers(p.fallback), 22).c_str(),
                  padded(range, 18).c_str(), p.doc.c_str());
    }
  }
  std::printf(
      "\nA place binds one: `P2: { activity: search, sweep_deg: [0, 40, -40] }` "
      "(docs/supervisor.md).\n");
  return kExitOk;
}

int list_variables(bool json) {
  if (json) {
    auto out = nlohmann::json::array();
    for (std::size_t i = 0; i < supervisor::kVarNames.size(); ++i)
      out.push_back({{"name", supervisor::kVarNames[i]},
                     {"doc", supervisor::kVarDocs[i]},
                     {"outcome", i >= supervisor::kFirstOutcome}});
    std::cout << out.dump(1) << "\n";
    return kExitOk;
  }
  for (std::size_t i = 0; i < supervisor::kVarNames.size(); ++i) {
    if (i == 0) std::printf("percept (what the robot sensed):\n");
    if (i == supervisor::kFirstOutcome)
      std::printf("activity outcomes (cleared when a place is entered):\n");
    std::printf("  %-18s %s\n", supervisor::kVarNames[i], supervisor::kVarDocs[i]);
  }
  std::printf(
      "\nA transition's guard is an expression over them: `guard: \"target_visible && "
      "centered == 0\"` (docs/supervisor.md).\n");
  return kExitOk;
}

}  // namespace

void add_mission_command(CLI::App& app, int& exit_code) {
  auto* mission = app.add_subcommand(
      "mission", "What a mission file may use: the activities places bind, the guards' variables.");
  mission->require_subcommand(1);
  auto json = std::make_shared<bool>(false);
  auto* activities = mission->add_subcommand(
      "activities", "Every activity with its parameters (kind, default, range, unit) and docs.");
  activities->add_flag("--json", *json, "one JSON array: name, doc, parameters");
  activities->callback([json, &exit_code] { exit_code = list_activities(*json); });
  auto* variables =
      mission->add_subcommand("variables", "Every variable a guard may read, with what it holds.");
  variables->add_flag("--json", *json, "one JSON array: name, doc, outcome");
  variables->callback([json, &exit_code] { exit_code = list_variables(*json); });
}

}  // namespace pfnav::cli
