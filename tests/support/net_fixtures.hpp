#pragma once
// Small nets built in code for tests.

#include <string>
#include <utility>
#include <vector>

#include "pfnav/petri/net.hpp"

namespace pfnav::testing {

struct ArcSpec {
  std::string from, to;
  petri::Tokens weight = 1;
};

// Places "P..." with initial tokens, transitions "T...", arcs by id.
inline petri::Net make_net(const std::vector<std::pair<std::string, petri::Tokens>>& places,
                           const std::vector<std::string>& transitions,
                           const std::vector<ArcSpec>& arcs) {
  petri::NetBuilder b;
  b.set_id("test");
  std::vector<std::string> place_ids, transition_ids;
  for (const auto& [id, tokens] : places) {
    b.add_place({id, id, std::nullopt}, tokens);
    place_ids.push_back(id);
  }
  for (const auto& id : transitions) {
    b.add_transition({id, id, std::nullopt});
    transition_ids.push_back(id);
  }
  const auto index = [](const std::vector<std::string>& ids, const std::string& id) {
    for (std::uint32_t i = 0; i < ids.size(); ++i)
      if (ids[i] == id) return static_cast<std::int64_t>(i);
    return std::int64_t{-1};
  };
  for (const auto& a : arcs) {
    const auto p = index(place_ids, a.from);
    if (p >= 0) {
      b.add_input_arc(static_cast<std::uint32_t>(p),
                      static_cast<std::uint32_t>(index(transition_ids, a.to)), a.weight);
    } else {
      b.add_output_arc(static_cast<std::uint32_t>(index(transition_ids, a.from)),
                       static_cast<std::uint32_t>(index(place_ids, a.to)), a.weight);
    }
  }
  return std::move(b).build();
}

inline std::string paper_net_path() {
  return std::string(PFNAV_SOURCE_DIR) + "/models/supervisor-paper.pnml";
}

}  // namespace pfnav::testing
