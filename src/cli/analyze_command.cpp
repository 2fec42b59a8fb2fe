#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/pnml.hpp"
#include "written_file.hpp"

namespace pfnav::cli {

namespace {

struct AnalyzeOptions {
  std::string net;
  bool json = false;
  bool matrix = false;
  std::string dot;
  std::uint64_t max_states = 100'000'000;
  double invariant_seconds = 5;
  std::uint64_t max_memory_mib = 0;  // 0: half the memory available now
  bool no_graph = false;
  unsigned jobs = available_cores();
};

// Half of MemAvailable (/proc/meminfo): what the machine can give without swapping now, with
// room for the rest of the process. 1 GiB when it cannot be read.
std::uint64_t default_memory_mib() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:") return std::max<std::uint64_t>(64, kib / 1024 / 2);
  return 1024;
}

int run_analyze(const AnalyzeOptions& o) {
  const auto net = petri::read_pnml_file(o.net);
  if (!o.dot.empty()) {
    write_text_file(o.dot, petri::write_dot(net));
    say_written(o.dot);
  }
  petri::AnalysisOptions options;
  options.exploration.max_states = o.max_states;
  options.exploration.max_memory_bytes =
      (o.max_memory_mib > 0 ? o.max_memory_mib : default_memory_mib()) << 20;
  options.exploration.build_graph = !o.no_graph;
  options.exploration.jobs = o.jobs;
  options.invariants.max_seconds = o.invariant_seconds;
  options.max_coverability_nodes = std::min(o.max_states, options.max_coverability_nodes);
  const auto report = petri::analyse(net, options);
  if (o.json) {
    std::cout << petri::report_json(net, report);
  } else {
    if (o.matrix) std::cout << petri::incidence_matrix_text(net) << "\n";
    std::cout << petri::report_text(net, report);
  }
  const bool complete =
      report.complete && report.p_invariants.complete && report.t_invariants.complete;
  return complete ? kExitOk : kExitIncomplete;
}

}  // namespace

void add_analyze_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand(
      "analyze",
      "Structural and behavioural analysis of a P/T net (PNML): structural classes, "
      "reachability or coverability graph, bounds, deadlocks, liveness, reversibility, home "
      "markings, minimal P- and T-invariants.");
  cmd->add_option("net", o->net, "the net, a PNML file")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", o->json, "print the report as JSON (the documented contract)");
  cmd->add_flag("--matrix", o->matrix, "also print the incidence matrix W = Post - Pre");
  cmd->add_option("--dot", o->dot, "write the net as Graphviz DOT to this file");
  cmd->add_option("--max-states", o->max_states, "stop exploring after this many markings")
      ->capture_default_str()
      ->check(non_negative_integer());
  cmd->add_option("--max-memory", o->max_memory_mib,
                  "stop exploring when the state store and graph exceed this many MiB (default: "
                  "half the memory available when it starts)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 30));
  cmd->add_option("--invariant-seconds", o->invariant_seconds,
                  "stop enumerating P- or T-invariants after this long (each): the report gives "
                  "the ones found, and a basis of all solutions; 0 for no time limit")
      ->check(CLI::Range(0.0, 1e7))
      ->capture_default_str();
  add_jobs_option(*cmd, o->jobs, "the cores, here " + std::to_string(available_cores()));
  cmd->add_flag("--no-graph", o->no_graph,
                "do not keep the reachability graph (less memory; no liveness or reversibility)");
  cmd->footer(
      "Exit status: 0 complete, 2 bad input, 3 incomplete (a limit was reached; the report "
      "says which).");
  cmd->callback([o, &exit_code] { exit_code = run_analyze(*o); });
}

}  // namespace pfnav::cli
