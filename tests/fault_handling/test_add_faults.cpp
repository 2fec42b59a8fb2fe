// The transformation: what it adds, where, and that the nominal net is left as it was.

#include <gtest/gtest.h>

#include "pfnav/fault_handling/add_faults.hpp"
#include "pfnav/petri/pnml.hpp"
#include "shipped_models.hpp"

namespace pfnav::fault_handling {
namespace {

using shipped::paper_net;
using shipped::robust;

TEST(AddFaults, KeepsTheNominalNetFirstAndUnchanged) {
  const auto paper = paper_net();
  const auto f = robust();
  ASSERT_EQ(f.nominal_places, paper.place_count());
  ASSERT_EQ(f.nominal_transitions, paper.transition_count());
  for (std::size_t p = 0; p < paper.place_count(); ++p) {
    EXPECT_EQ(f.net.place(p).id, paper.place(p).id);
    EXPECT_EQ(f.net.place(p).name, paper.place(p).name);
    EXPECT_EQ(f.net.initial_marking()[p], paper.initial_marking()[p]);
    for (std::size_t t = 0; t < paper.transition_count(); ++t)
      EXPECT_EQ(f.net.incidence(p, t), paper.incidence(p, t)) << p << " " << t;
  }
  // The added places are never marked at the start.
  for (std::size_t p = paper.place_count(); p < f.net.place_count(); ++p)
    EXPECT_EQ(f.net.initial_marking()[p], 0u);
}

TEST(AddFaults, NumbersGivenIdsFirstThenInTheOrderMade) {
  const auto f = robust();
  ASSERT_EQ(f.net.place_count(), 22u);
  ASSERT_EQ(f.net.transition_count(), 53u);
  for (std::size_t p = 0; p < 22; ++p) EXPECT_EQ(f.net.place(p).id, "P" + std::to_string(p + 1));
  for (std::size_t t = 0; t < 53; ++t)
    EXPECT_EQ(f.net.transition(t).id, "T" + std::to_string(t + 1));
  EXPECT_EQ(f.net.transition(14).name, "Robot fell while searching");             // T15, from P2
  EXPECT_EQ(f.net.transition(22).name, "Robot got up");                           // T23
  EXPECT_EQ(f.net.place(21).name, "Link lost while getting up (holding still)");  // P22
  EXPECT_EQ(f.net.transition(52).name, "Battery low while getting up");           // T53
  ASSERT_EQ(f.added.size(), 3u);
  EXPECT_EQ(f.added[1].places.front(), "P13");
  EXPECT_EQ(f.added[1].transitions.back(), "T43");
  EXPECT_EQ(f.added[1].sources, 10u);
}

TEST(AddFaults, EachKindWiresItsPlaces) {
  const auto f = robust();
  const auto& n = f.net;
  const auto P = [&](const char* id) { return *n.find_place(id); };
  const auto T = [&](const char* id) { return *n.find_transition(id); };
  // A fall while walking (T19): P6 -> P11; getting up (T23): P11 -> P2.
  EXPECT_EQ(n.incidence(P("P6"), T("T19")), -1);
  EXPECT_EQ(n.incidence(P("P11"), T("T19")), 1);
  EXPECT_EQ(n.incidence(P("P11"), T("T23")), -1);
  EXPECT_EQ(n.incidence(P("P2"), T("T23")), 1);
  // The link lost while walking (T34) holds in P18; back (T35) to P6.
  EXPECT_EQ(n.incidence(P("P18"), T("T34")), 1);
  EXPECT_EQ(n.incidence(P("P6"), T("T35")), 1);
  // Battery low while getting up (T53): P11 -> P12, which nothing leaves.
  EXPECT_EQ(n.incidence(P("P12"), T("T53")), 1);
  for (std::size_t t = 0; t < n.transition_count(); ++t) EXPECT_EQ(n.pre_weight(P("P12"), t), 0u);
  EXPECT_EQ(f.stop_places, std::vector<std::uint32_t>{P("P12")});
  EXPECT_EQ(f.end_places, (std::vector<std::uint32_t>{P("P8"), P("P12")}));
  EXPECT_EQ(f.returning_places.size(), 11u);  // P11 and the ten hold places
}

TEST(AddFaults, LaysOutNewNodesFromTheSources) {
  const auto f = robust();
  const auto& n = f.net;
  const auto at = [&](const char* id) {
    const auto p = n.find_place(id);
    return p ? *n.place(*p).position : *n.transition(*n.find_transition(id)).position;
  };
  // The hold place of P6 (740, 200) stands at the offset [0, -120]; its way in and out either side.
  EXPECT_DOUBLE_EQ(at("P18").x, 740);
  EXPECT_DOUBLE_EQ(at("P18").y, 80);
  EXPECT_DOUBLE_EQ(at("T34").x, 715);
  EXPECT_DOUBLE_EQ(at("T35").x, 765);
  EXPECT_DOUBLE_EQ(at("T34").y, 140);
  // P11 where the spec puts it; the fall from P2 (180, 200) a third of the way there, rounded.
  EXPECT_DOUBLE_EQ(at("P11").x, 40);
  EXPECT_DOUBLE_EQ(at("T15").x, 133);
  EXPECT_DOUBLE_EQ(at("T15").y, 373);
}

TEST(AddFaults, DefaultsNameIdAndPlacesWithoutGivenPositions) {
  const auto paper = paper_net();
  const auto spec = parse_fault_spec(
      "activities: {P2: searching, P9: exploring}\n"
      "faults:\n"
      "  - {name: stop, kind: stop, from: all, place: {name: stopped}, enter: 'stop {id} "
      "{name}'}\n",
      "s.yaml");
  const auto f = add_faults(paper, spec);
  EXPECT_EQ(f.net.id(), paper.id() + "-faults");
  EXPECT_EQ(f.net.name(), paper.name() + " with fault handling");
  const auto& stop = f.net.place(10);
  EXPECT_EQ(stop.id, "P11");
  // Below the lowest node of the paper's net (P10 at y 580), at the sources' mean x (180).
  ASSERT_TRUE(stop.position);
  EXPECT_DOUBLE_EQ(stop.position->x, 180);
  EXPECT_DOUBLE_EQ(stop.position->y, 720);
  EXPECT_EQ(f.net.transition(14).name, "stop P2 Robot searching goal");
}

TEST(AddFaults, WrittenNetReadsBackTheSame) {
  const auto f = robust();
  const auto text = petri::write_pnml(f.net, {"a header\nof two lines", "page0"});
  EXPECT_EQ(text.find("<!-- a header\n     of two lines -->\n"), 39u);
  const auto again = petri::read_pnml(text, "again.pnml");
  EXPECT_EQ(petri::write_pnml(again, {"a header\nof two lines", "page0"}), text);
  ASSERT_EQ(again.transition_count(), f.net.transition_count());
  for (std::size_t p = 0; p < again.place_count(); ++p)
    for (std::size_t t = 0; t < again.transition_count(); ++t)
      EXPECT_EQ(again.incidence(p, t), f.net.incidence(p, t));
}

}  // namespace
}  // namespace pfnav::fault_handling
