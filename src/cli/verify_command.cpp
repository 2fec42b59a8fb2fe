// pfnav verify MISSION: the mission's `verify:` properties, each with its verdict and evidence
// (docs/cli.md, docs/queries.md).

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "pfnav/petri/pnml.hpp"
#include "pfnav/supervisor/mission.hpp"
#include "pfnav/supervisor/verification.hpp"
#include "verdict_words.hpp"

namespace pfnav::cli {

namespace {

struct VerifyOptions {
  std::string mission;
  bool json = false;
  std::uint64_t max_states = supervisor::kPropertyLimits.max_states;
  double max_seconds = supervisor::kPropertyLimits.max_seconds;
  unsigned jobs = 1;
};

std::vector<std::string> ids(const petri::Net& net, const std::vector<std::uint32_t>& firings) {
  std::vector<std::string> out;
  for (const auto t : firings) out.push_back(net.transition(t).id);
  return out;
}

const char* word(const supervisor::PropertyVerdict& v) {
  const auto verdict = v.answer.verdict;
  return claim_word(verdict == petri::QueryAnswer::Verdict::kTrue ||
                        verdict == petri::QueryAnswer::Verdict::kFalse,
                    verdict == petri::QueryAnswer::Verdict::kTrue);
}

int run_verify(const VerifyOptions& o) {
  const auto mission = supervisor::read_mission_file(supervisor::resolve_mission(o.mission));
  const auto net =
      supervisor::read_named_file(mission, "net", mission.net_path, mission.net_at,
                                  [](const std::string& p) { return petri::read_pnml_file(p); });
  const auto verdicts =
      supervisor::verify_properties(mission, net, {o.max_states, o.max_seconds, o.jobs});
  bool fails = false, undecided = false;
  nlohmann::json out = nlohmann::json::array();
  if (!o.json)
    std::printf("mission %s (%s), net %s: %zu properties\n", mission.name.c_str(),
                mission.file.c_str(), net.name().c_str(), verdicts.size());
  for (const auto& v : verdicts) {
    const auto& a = v.answer;
    fails = fails || a.verdict == petri::QueryAnswer::Verdict::kFalse;
    undecided = undecided || a.verdict == petri::QueryAnswer::Verdict::kUnknown;
    if (o.json) {
      nlohmann::json j = {{"name", v.property->name}, {"query", v.property->query},
                          {"verdict", word(v)},       {"states", a.states},
                          {"seconds", a.seconds},     {"technique", a.technique}};
      if (a.found) j["trace"] = ids(net, a.trace);
      if (a.run) j["cycle"] = ids(net, a.cycle);
      if (!a.unknown_reason.empty()) j["reason"] = a.unknown_reason;
      out.push_back(j);
      continue;
    }
    std::printf("  %-9s %s: %s  (%llu states, %.3f s, %s)\n", word(v), v.property->name.c_str(),
                v.property->query.c_str(), static_cast<unsigned long long>(a.states), a.seconds,
                a.technique.c_str());
    if (!a.unknown_reason.empty()) std::printf("            %s\n", a.unknown_reason.c_str());
    if (!a.found) continue;
    std::printf("            %s: %s", v.holds() ? "witness" : "counterexample",
                supervisor::describe_firings(net, a.trace).c_str());
    if (a.run && a.cycle.empty()) std::printf(", then dead");
    if (a.run && !a.cycle.empty())
      std::printf(", then forever: %s", supervisor::describe_firings(net, a.cycle).c_str());
    std::printf("\n");
  }
  if (o.json) std::cout << out.dump(1) << "\n";
  if (verdicts.empty() && !o.json)
    std::printf("  (none: a 'verify:' block in the mission file lists them, docs/queries.md)\n");
  return fails ? kExitPropertyFails : undecided ? kExitIncomplete : kExitOk;
}

}  // namespace

void add_verify_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<VerifyOptions>();
  auto* cmd = app.add_subcommand(
      "verify",
      "Check a mission's 'verify:' properties on its net (queries in the text syntax of "
      "docs/queries.md, e.g. 'AG !(P6 && P11)': the robot never walks while fallen) and print "
      "each verdict with its witness or counterexample. pfnav run and batch refuse a mission "
      "whose net fails one. Exit 0 all hold, 4 one fails, 3 one is undecided within the limits.");
  cmd->add_option("mission", o->mission,
                  "a mission file, or map / paper / paper-plus / robust / careful")
      ->required();
  cmd->add_flag("--json", o->json,
                "one JSON array: name, query, verdict (holds, FAILS, undecided), trace, cycle, "
                "states, seconds, technique, reason");
  add_search_limits(*cmd, o->max_states, o->max_seconds);
  add_jobs_option(*cmd, o->jobs, "1");
  cmd->callback([o, &exit_code] { exit_code = run_verify(*o); });
}

}  // namespace pfnav::cli
