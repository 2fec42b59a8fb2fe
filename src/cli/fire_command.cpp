#include <iostream>
#include <memory>

#include "commands.hpp"
#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/pnml.hpp"

namespace pfnav::cli {

namespace {

struct FireOptions {
  std::string net;
  std::vector<std::string> transitions;
};

std::string vector_text(const std::vector<std::int64_t>& v) {
  std::string out = "(";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? " " : "") + std::to_string(v[i]);
  return out + ")";
}

std::string marking_vector(const petri::Marking& m) {
  return vector_text(std::vector<std::int64_t>(m.begin(), m.end()));
}

int run_fire(const FireOptions& o) {
  const auto net = petri::read_pnml_file(o.net);
  const auto result = petri::fire_sequence(net, o.transitions);
  std::cout << "m0^T = " << marking_vector(net.initial_marking()) << "  "
            << petri::format_marking(net, net.initial_marking()) << "\n";
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const auto& step = result.steps[k];
    std::vector<std::int64_t> s(net.transition_count(), 0);
    s[step.transition] = 1;
    std::cout << "fire " << net.transition(step.transition).id << " ("
              << net.transition(step.transition).name << ")\n"
              << "  s^T      = " << vector_text(s) << "\n"
              << "  (W·s)^T  = " << vector_text(step.w_times_s) << "\n"
              << "  m" << k + 1 << "^T    = " << marking_vector(step.marking) << "  "
              << petri::format_marking(net, step.marking) << "\n";
  }
  if (result.error) {
    std::cerr << o.net << ": error: [firing] " << *result.error << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void add_fire_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<FireOptions>();
  auto* cmd = app.add_subcommand(
      "fire",
      "Fire a sequence of transitions from the initial marking with the state equation "
      "m' = m + W·s, printing s, W·s and each marking.");
  cmd->add_option("net", o->net, "the net, a PNML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("transitions", o->transitions, "transition ids, fired in order")->required();
  cmd->callback([o, &exit_code] { exit_code = run_fire(*o); });
}

}  // namespace pfnav::cli
