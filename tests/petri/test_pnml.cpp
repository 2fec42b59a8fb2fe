#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/pnml.hpp"
#include "support/net_fixtures.hpp"

namespace pfnav::petri {
namespace {

std::string wrap(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">\n"
         "<net id=\"n\" type=\"http://www.pnml.org/version-2009/grammar/ptnet\">\n<page "
         "id=\"pg\">\n" +
         body + "</page>\n</net>\n</pnml>\n";
}

// The first diagnostic of a rejected input, as printed.
std::string error_of(const std::string& text) {
  try {
    read_pnml(text, "net.pnml");
  } catch (const InputError& e) {
    return e.diagnostics().front().to_string();
  }
  return "accepted";
}

TEST(Pnml, ReadsPlacesTransitionsArcsAndDefaults) {
  const auto net = read_pnml(wrap(R"(
<place id="p1"><name><text>Start</text></name><initialMarking><text> 3 </text></initialMarking>
  <graphics><position x="10" y="20"/></graphics><toolspecific tool="x" version="1"><junk/></toolspecific></place>
<place id="p2"/>
<transition id="t1"/>
<arc id="a1" source="p1" target="t1"><inscription><text>2</text></inscription></arc>
<arc id="a2" source="t1" target="p2"/>
)"));
  ASSERT_EQ(net.place_count(), 2u);
  ASSERT_EQ(net.transition_count(), 1u);
  EXPECT_EQ(net.place(0).name, "Start");
  EXPECT_EQ(net.place(1).name, "p2");
  EXPECT_EQ(net.initial_marking(), (Marking{3, 0}));
  ASSERT_TRUE(net.place(0).position);
  EXPECT_DOUBLE_EQ(net.place(0).position->y, 20);
  EXPECT_EQ(net.pre_weight(0, 0), 2u);
  EXPECT_EQ(net.post_weight(1, 0), 1u);
}

TEST(Pnml, FlattensNestedPagesAndFollowsReferences) {
  const auto net = read_pnml(wrap(R"(
<page id="inner"><place id="p1"><initialMarking><text>1</text></initialMarking></place>
  <page id="deeper"><transition id="t1"/></page></page>
<referencePlace id="rp" ref="p1"/>
<referencePlace id="rrp" ref="rp"/>
<referenceTransition id="rt" ref="t1"/>
<arc id="a1" source="rrp" target="rt"/>
)"));
  EXPECT_EQ(net.place_count(), 1u);
  EXPECT_EQ(net.pre_weight(0, 0), 1u);
}

TEST(Pnml, MalformedXmlNamesLineAndColumn) {
  EXPECT_EQ(error_of("<pnml>\n  <net id=\"n\">\n  <place id=\"p1\">\n</pnml>\n"),
            "net.pnml:4:3: error: [xml] malformed XML: Start-end tags mismatch");
}

TEST(Pnml, ArcToMissingNode) {
  EXPECT_EQ(error_of(wrap("<place id=\"p1\"/>\n<arc id=\"a1\" source=\"p1\" target=\"t9\"/>\n")),
            "net.pnml:6:1: error: [pnml] arc 'a1' has unknown target 't9'");
}

TEST(Pnml, DuplicateIdPointsAtBothDefinitions) {
  EXPECT_EQ(error_of(wrap("<place id=\"p1\"/>\n<transition id=\"p1\"/>\n")),
            "net.pnml:6:1: error: [pnml] duplicate id 'p1' (first defined at line 5)");
}

TEST(Pnml, BadMarkingsAndWeights) {
  EXPECT_EQ(
      error_of(wrap("<place id=\"p1\"><initialMarking><text>-1</text></initialMarking></place>\n")),
      "net.pnml:5:16: error: [pnml] initial marking of 'p1' is negative: '-1'");
  EXPECT_EQ(
      error_of(
          wrap("<place id=\"p1\"><initialMarking><text>two</text></initialMarking></place>\n")),
      "net.pnml:5:16: error: [pnml] initial marking of 'p1' is not a non-negative integer: 'two'");
  EXPECT_EQ(
      error_of(wrap(
          "<place id=\"p1\"><initialMarking><text>99999999999</text></initialMarking></place>\n")),
      "net.pnml:5:16: error: [pnml] initial marking of 'p1' exceeds 4294967295: '99999999999'");
  EXPECT_EQ(error_of(wrap(
                "<place id=\"p\"/><transition id=\"t\"/>\n<arc id=\"a\" source=\"p\" target=\"t\">"
                "<inscription><text>0</text></inscription></arc>\n")),
            "net.pnml:6:35: error: [pnml] arc 'a' has weight 0 (weights must be positive)");
  EXPECT_EQ(error_of(wrap(
                "<place id=\"p\"/><place id=\"q\"/>\n<arc id=\"a\" source=\"p\" target=\"q\"/>\n")),
            "net.pnml:6:1: error: [pnml] arc 'a' joins two places ('p' -> 'q')");
}

TEST(Pnml, EveryProblemIsReportedNotOnlyTheFirst) {
  try {
    read_pnml(wrap("<arc id=\"a\" source=\"x\" target=\"y\"/>\n<place/>\n"), "net.pnml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u);
    EXPECT_EQ(e.diagnostics()[0].message, "<place> has no id");
    EXPECT_EQ(e.diagnostics()[1].message, "arc 'a' has unknown source 'x'");
    EXPECT_EQ(e.diagnostics()[2].message, "arc 'a' has unknown target 'y'");
  }
}

TEST(Pnml, StructuralErrors) {
  EXPECT_EQ(error_of("<?xml version=\"1.0\"?>\n<petri/>\n"),
            "net.pnml:2:1: error: [pnml] the root element must be <pnml>");
  EXPECT_EQ(error_of("<pnml>\n</pnml>\n"), "net.pnml:1:1: error: [pnml] <pnml> has no <net>");
  EXPECT_EQ(
      error_of("<pnml><net id=\"n\" "
               "type=\"http://www.pnml.org/version-2009/grammar/symmetricnet\"/></pnml>"),
      "net.pnml:1:7: error: [pnml] unsupported net type "
      "'http://www.pnml.org/version-2009/grammar/symmetricnet' (only P/T nets, 'ptnet', are read)");
  EXPECT_EQ(
      error_of(
          wrap("<referencePlace id=\"r1\" ref=\"r2\"/>\n<referencePlace id=\"r2\" ref=\"r1\"/>\n")),
      "net.pnml:5:1: error: [pnml] reference 'r1' is part of a reference cycle");
}

TEST(Pnml, MissingFileIsAnInputError) {
  try {
    read_pnml_file("/nonexistent/net.pnml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/net.pnml: error: [io] cannot open file");
  }
}

TEST(Pnml, RoundTripKeepsTheNet) {
  const auto net = read_pnml_file(pfnav::testing::paper_net_path());
  const auto text = write_pnml(net);
  const auto again = read_pnml(text, "roundtrip.pnml");
  EXPECT_EQ(write_pnml(again), text);
  ASSERT_EQ(again.place_count(), net.place_count());
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    EXPECT_EQ(again.place(p).name, net.place(p).name);
    ASSERT_TRUE(again.place(p).position);
    EXPECT_DOUBLE_EQ(again.place(p).position->x, net.place(p).position->x);
    for (std::size_t t = 0; t < net.transition_count(); ++t) {
      EXPECT_EQ(again.incidence(p, t), net.incidence(p, t));
    }
  }
  EXPECT_EQ(again.initial_marking(), net.initial_marking());
}

TEST(Pnml, FuzzerRegressionsLoadAndAnalyse) {
  // Inputs that once crashed the fuzz target (fuzz/regressions): each must load or be refused;
  // a net that loads must survive a PNML round trip and be analysed within small limits.
  const auto dir = std::string(PFNAV_SOURCE_DIR) + "/fuzz/regressions";
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++count;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    try {
      const auto net = read_pnml(text.str(), entry.path().string());
      const auto written = write_pnml(net);
      EXPECT_EQ(write_pnml(read_pnml(written, "again.pnml")), written) << entry.path();
      AnalysisOptions options;
      options.exploration.max_states = 2000;
      options.invariants.max_work = 200000;
      options.max_coverability_nodes = 2000;
      (void)analyse(net, options);
    } catch (const InputError&) {
    }
  }
  EXPECT_GT(count, 0u);
}

TEST(Dot, DrawsEveryNodeAndArcWithPinnedPositions) {
  const auto net = read_pnml_file(pfnav::testing::paper_net_path());
  const auto dot = write_dot(net);
  EXPECT_NE(dot.find("\"P1\" [shape=circle, label=\"P1\n●\", tooltip=\"Robot waiting "
                     "instruction\", pos=\"40,-200!\"]"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("\"P4\" -> \"T6\";"), std::string::npos);
  EXPECT_NE(dot.find("\"T10\" -> \"P8\";"), std::string::npos);
  std::size_t arcs = 0;
  for (std::size_t at = dot.find(" -> "); at != std::string::npos; at = dot.find(" -> ", at + 1))
    ++arcs;
  EXPECT_EQ(arcs, 28u);
}

// Positions that would pile nodes up are left out (Graphviz's `dot` ranks the net instead) and
// each node's name is written beside it: two transitions of the robust net share a spot.
TEST(Dot, LeavesOutPositionsThatOverlapAndNamesEachNodeBesideIt) {
  const auto net = read_pnml(R"(<pnml><net id="n" type="ptnet"><page id="p">
    <place id="A"><name><text>Robot waiting for an instruction from the operator</text></name>
      <graphics><position x="0" y="0"/></graphics>
      <initialMarking><text>1</text></initialMarking></place>
    <place id="B"><graphics><position x="200" y="0"/></graphics></place>
    <transition id="U1"><name><text>go</text></name><graphics><position x="100" y="0"/></graphics></transition>
    <transition id="U2"><graphics><position x="110" y="10"/></graphics></transition>
    <arc id="a" source="A" target="U1"/><arc id="b" source="U1" target="B"/>
    <arc id="c" source="B" target="U2"/><arc id="d" source="U2" target="A"/>
    </page></net></pnml>)",
                             "overlap.pnml");
  const auto dot = write_dot(net);
  EXPECT_EQ(dot.find("pos="), std::string::npos) << dot;
  EXPECT_NE(dot.find("forcelabels=true"), std::string::npos);
  // Wrapped at about 22 characters a line.
  EXPECT_NE(dot.find("xlabel=\"Robot waiting for an\ninstruction from the\noperator\""),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("\"U1\" [shape=box"), std::string::npos);
  EXPECT_NE(dot.find("xlabel=\"go\""), std::string::npos);
  // The same net with U2 moved clear of U1 keeps its positions (and no names beside).
  std::string apart = petri::write_pnml(net);
  const std::string near = "x=\"110\" y=\"10\"";
  const auto at = apart.find(near);
  ASSERT_NE(at, std::string::npos) << apart;
  apart.replace(at, near.size(), "x=\"100\" y=\"90\"");
  const auto pinned = write_dot(read_pnml(apart, "apart.pnml"));
  EXPECT_NE(pinned.find("pos=\"100,-90!\""), std::string::npos) << pinned;
  EXPECT_EQ(pinned.find("xlabel="), std::string::npos);
}

}  // namespace
}  // namespace pfnav::petri
