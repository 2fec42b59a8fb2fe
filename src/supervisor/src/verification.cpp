#include "pfnav/supervisor/verification.hpp"

namespace pfnav::supervisor {

std::vector<PropertyVerdict> verify_properties(const MissionFile& mission, const petri::Net& net,
                                               const petri::QueryLimits& limits) {
  std::vector<PropertyVerdict> verdicts;
  std::vector<petri::Query> queries;
  std::vector<Diagnostic> problems;
  for (const auto& p : mission.properties) {
    try {
      queries.push_back(
          petri::parse_text_query(p.query, p.file.empty() ? mission.file : p.file, net, p.name));
      verdicts.push_back({&p, queries.back(), {}});
    } catch (const InputError& e) {
      // Placed within the query: move it to where the query stands in the mission file.
      auto d = e.diagnostics().front();
      d.position = {
          p.position.line + d.position.line - 1,
          d.position.line == 1 ? p.position.column + d.position.column - 1 : d.position.column};
      d.message = "property '" + p.name + "': " + d.message;
      problems.push_back(std::move(d));
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  const auto answers = petri::check_queries(net, queries, limits);
  for (std::size_t k = 0; k < verdicts.size(); ++k) verdicts[k].answer = answers[k];
  return verdicts;
}

void require_properties(const MissionFile& mission, const petri::Net& net) {
  if (mission.properties.empty()) return;
  std::vector<Diagnostic> problems;
  for (const auto& v : verify_properties(mission, net)) {
    if (v.holds()) continue;
    const auto& a = v.answer;
    std::string message =
        "the net does not have property '" + v.property->name + "' (" + v.property->query + ")";
    std::string hint;
    if (a.verdict == petri::QueryAnswer::Verdict::kUnknown) {
      message = "property '" + v.property->name + "' could not be decided: " + a.unknown_reason;
    } else if (a.found) {
      hint = "counterexample: " + describe_firings(net, a.trace);
      if (a.run)
        hint +=
            a.cycle.empty() ? ", then dead" : ", then forever " + describe_firings(net, a.cycle);
    }
    if (hint.empty()) hint = "pfnav verify " + mission.file + " prints every property";
    problems.push_back(Diagnostic{v.property->file.empty() ? mission.file : v.property->file,
                                  v.property->position, "verify", message, hint});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

std::string describe_firings(const petri::Net& net, const std::vector<std::uint32_t>& firings) {
  if (firings.empty()) return "(none: the initial marking)";
  std::string out;
  for (const auto t : firings) {
    if (!out.empty()) out += " ";
    out += net.transition(t).id;
    if (net.transition(t).name != net.transition(t).id) out += " (" + net.transition(t).name + ")";
  }
  return out;
}

}  // namespace pfnav::supervisor
