// libFuzzer harness for the query readers and checkers: any byte string, read as a query file
// (the contest's XML when it starts with '<', else the text syntax) against the robust
// supervisor net, must either be refused with an InputError or be answered within small
// limits; every witness or counterexample it prints must replay on the net.
//   scripts/fuzz queries

#include <cstdint>
#include <cstdlib>
#include <string>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/pnml.hpp"
#include "pfnav/petri/query.hpp"

namespace {

// Read once: the fuzzer runs from the repository's root (scripts/fuzz).
const pfnav::petri::Net& robust_net() {
  static const auto net = pfnav::petri::read_pnml_file("models/supervisor-robust.pnml");
  return net;
}

bool replays(const pfnav::petri::Net& net, const pfnav::petri::QueryAnswer& a) {
  auto m = net.initial_marking();
  for (const auto* run : {&a.trace, &a.cycle}) {
    for (const auto t : *run) {
      auto next = pfnav::petri::fire(net, m, t);
      if (!next) return false;
      m = std::move(*next);
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto& net = robust_net();
  try {
    const auto queries = !text.empty() && text.front() == '<'
                             ? pfnav::petri::parse_mcc_queries(text, "fuzz.xml", net)
                             : pfnav::petri::parse_text_queries(text, "fuzz.txt", net);
    const pfnav::petri::QueryLimits limits{5000, 2.0};
    for (const auto& answer : pfnav::petri::check_queries(net, queries, limits)) {
      if (answer.found && !replays(net, answer)) std::abort();
    }
  } catch (const pfnav::InputError&) {
    // refused with a diagnostic: fine
  }
  return 0;
}
