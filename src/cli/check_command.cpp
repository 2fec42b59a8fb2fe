// pfnav check NET [QUERY...] [--queries FILE]: reachability, CTL and LTL properties with
// witnesses and counterexamples (docs/cli.md, docs/queries.md).

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/petri/pnml.hpp"
#include "pfnav/petri/query.hpp"

namespace pfnav::cli {

namespace {

struct CheckOptions {
  std::string net;
  std::vector<std::string> formulas, files;
  bool json = false, trace = false;
  std::uint64_t max_states = 20'000'000;
  double max_seconds = 600;
  unsigned jobs = 1;
};

const char* verdict_word(petri::QueryAnswer::Verdict v) {
  switch (v) {
    case petri::QueryAnswer::Verdict::kTrue:
      return "TRUE";
    case petri::QueryAnswer::Verdict::kFalse:
      return "FALSE";
    case petri::QueryAnswer::Verdict::kBound:
      return "BOUND";
    case petri::QueryAnswer::Verdict::kUnknown:
      break;
  }
  return "CANNOT_COMPUTE";
}

std::string evidence(const petri::Net& net, const petri::QueryAnswer& a) {
  std::string out;
  for (const auto t : a.trace) out += " " + net.transition(t).id;
  if (a.trace.empty()) out += " (the initial marking)";
  if (!a.run) return out;
  if (a.cycle.empty()) return out + ", where the net is dead (the run stops)";
  out += ", then forever:";
  for (const auto t : a.cycle) out += " " + net.transition(t).id;
  return out;
}

int run_check(const CheckOptions& o) {
  const auto net = petri::read_pnml_file(o.net);
  std::vector<petri::Query> queries;
  for (std::size_t k = 0; k < o.formulas.size(); ++k) {
    const auto& text = o.formulas[k];
    const auto source = "query " + std::to_string(k + 1);
    // `name: query` as in a file, or the query alone, named by itself.
    if (text.find(':') != std::string::npos)
      queries.push_back(petri::parse_text_queries(text, source, net).front());
    else
      queries.push_back(petri::parse_text_query(text, source, net, text));
  }
  for (const auto& file : o.files) {
    auto more = petri::read_queries(file, net);
    queries.insert(queries.end(), std::make_move_iterator(more.begin()),
                   std::make_move_iterator(more.end()));
  }
  if (queries.empty())
    throw InputError(Diagnostic{o.net, {}, "query", "no query: give one or --queries FILE", {}});
  const petri::QueryLimits limits{o.max_states, o.max_seconds, o.jobs};
  nlohmann::json out = nlohmann::json::array();
  bool all_decided = true;
  const auto answers = petri::check_queries(net, queries, limits);
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const auto& q = queries[k];
    const auto& a = answers[k];
    all_decided = all_decided && a.verdict != petri::QueryAnswer::Verdict::kUnknown;
    std::vector<std::string> trace;
    for (const auto t : a.trace) trace.push_back(net.transition(t).id);
    if (o.json) {
      nlohmann::json j = {{"id", q.id},
                          {"verdict", verdict_word(a.verdict)},
                          {"states", a.states},
                          {"seconds", a.seconds},
                          {"technique", a.technique}};
      if (a.verdict == petri::QueryAnswer::Verdict::kBound) j["bound"] = a.bound;
      if (a.found) j["trace"] = trace;
      if (a.run) {
        std::vector<std::string> cycle;
        for (const auto t : a.cycle) cycle.push_back(net.transition(t).id);
        j["cycle"] = cycle;
      }
      if (!a.unknown_reason.empty()) j["reason"] = a.unknown_reason;
      out.push_back(j);
      continue;
    }
    std::cout << "FORMULA " << q.id << " ";
    if (a.verdict == petri::QueryAnswer::Verdict::kBound)
      std::cout << a.bound;
    else
      std::cout << verdict_word(a.verdict);
    if (a.verdict != petri::QueryAnswer::Verdict::kUnknown)
      std::cout << " TECHNIQUES " << a.technique;
    std::cout << "\n";
    if (!o.trace) continue;
    if (a.found) {
      const bool witness = a.verdict == petri::QueryAnswer::Verdict::kTrue;
      std::cout << "# " << (witness ? "witness" : "counterexample") << " (" << a.states
                << " states searched):" << evidence(net, a) << "\n";
    } else if (a.verdict == petri::QueryAnswer::Verdict::kUnknown) {
      std::cout << "# " << a.unknown_reason << "\n";
    } else {
      std::cout << "# all " << a.states << " reachable markings searched\n";
    }
  }
  if (o.json) std::cout << out.dump(1) << "\n";
  return all_decided ? kExitOk : kExitIncomplete;
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand(
      "check",
      "Answer properties of a net: reachability (EF, AG, bounds) by an on-the-fly search that "
      "stops at the first witness or counterexample, CTL by labelling the reachability graph, "
      "LTL by a Buchi automaton of the negated formula and an accepting cycle. Queries in the "
      "text syntax (docs/queries.md), e.g. 'AG !(P6 && P11)', 'AG (P11 -> AF P2)', "
      "'G (P3 -> F P2)', or files of them (the Model Checking Contest's property XML is read "
      "too). Prints `FORMULA <id> TRUE|FALSE|<bound> TECHNIQUES ...` per property; "
      "CANNOT_COMPUTE and exit 3 when a limit stops the search.");
  cmd->add_option("net", o->net, "the net, a PNML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("query", o->formulas,
                  "queries in the text syntax, quoted, each 'QUERY' or 'NAME: QUERY'");
  cmd->add_option("--queries", o->files,
                  "a file of queries: text, one per line (`name: formula`), or the contest's "
                  "property XML (ReachabilityCardinality.xml, CTLFireability.xml, ...)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--json", o->json,
                "one JSON array: id, verdict, bound, trace (transition ids from the initial "
                "marking), cycle (a run's repeated part), states, seconds, technique, reason");
  cmd->add_flag("--trace", o->trace,
                "after each verdict, the witness or counterexample as a firing sequence "
                "(`pfnav fire NET T...` replays it)");
  add_search_limits(*cmd, o->max_states, o->max_seconds);
  add_jobs_option(*cmd, o->jobs, "1");
  cmd->callback([o, &exit_code] { exit_code = run_check(*o); });
}

}  // namespace pfnav::cli
