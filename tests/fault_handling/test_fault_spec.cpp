// The fault spec's reader: what it accepts, and a located error for each mistake.

#include <gtest/gtest.h>

#include <random>

#include "pfnav/fault_handling/add_faults.hpp"
#include "pfnav/fault_handling/fault_spec.hpp"
#include "pfnav/petri/pnml.hpp"
#include "shipped_models.hpp"

namespace pfnav::fault_handling {
namespace {

const std::string& kSpecPath = shipped::kRobustSpec;
using shipped::paper_net;

const std::string kSmallSpec =
    "activities:\n"
    "  P2: searching\n"
    "faults:\n"
    "  - name: fall\n"
    "    kind: recover\n"
    "    from: [P2]\n"
    "    place: {name: fallen}\n"
    "    enter: fell while {activity}\n"
    "    leave: got up\n"
    "    resume: P2\n";

// The first diagnostic of reading `text` and adding it to the paper's net.
std::string error_of(const std::string& text) {
  try {
    add_faults(paper_net(), parse_fault_spec(text, "spec.yaml"));
  } catch (const InputError& e) {
    return e.diagnostics().front().to_string();
  }
  return "no error";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(FaultSpec, ReadsTheShippedSpec) {
  const auto spec = read_fault_spec_file(kSpecPath);
  EXPECT_EQ(spec.net_id, "furlan2017-supervisor-robust");
  ASSERT_EQ(spec.activities.size(), 9u);
  EXPECT_EQ(spec.activities[5].place, "P6");
  EXPECT_EQ(spec.activities[5].words, "walking to goal");
  ASSERT_EQ(spec.faults.size(), 3u);
  EXPECT_EQ(spec.faults[0].kind, Fault::Kind::kRecover);
  EXPECT_TRUE(spec.faults[0].from_all);
  ASSERT_EQ(spec.faults[0].except.size(), 1u);
  EXPECT_EQ(spec.faults[0].place.id, "P11");
  EXPECT_EQ(spec.faults[0].resume.id, "P2");
  EXPECT_EQ(spec.faults[1].kind, Fault::Kind::kHold);
  EXPECT_DOUBLE_EQ(spec.faults[1].offset.y, -120);
  EXPECT_EQ(spec.faults[2].kind, Fault::Kind::kStop);
  EXPECT_NE(spec.comment.find("section 3.6"), std::string::npos);
}

TEST(FaultSpec, SmallSpecNeedsNoNetBlock) {
  EXPECT_EQ(error_of(kSmallSpec), "no error");
}

TEST(FaultSpec, UnknownKeyIsLocatedAndListsTheKeys) {
  EXPECT_EQ(error_of(replaced(kSmallSpec, "    leave:", "    resum: P2\n    leave:")),
            "spec.yaml:9:5: error: [faults spec] unknown key 'resum' (here: enter, except, from, "
            "kind, leave, name, place, resume)");
}

TEST(FaultSpec, UnknownKind) {
  EXPECT_EQ(error_of(replaced(kSmallSpec, "kind: recover", "kind: retry")),
            "spec.yaml:5:11: error: [faults spec] unknown kind 'retry' (recover, hold or stop)");
}

TEST(FaultSpec, PlaceTheNetLacksIsLocatedAtItsMention) {
  EXPECT_EQ(error_of(replaced(kSmallSpec, "from: [P2]", "from: [P2, P99]")),
            "spec.yaml:6:16: error: [faults spec] 'P99' is no place of the net or of an earlier "
            "fault");
  EXPECT_EQ(error_of(replaced(kSmallSpec, "  P2: searching", "  P42: searching")),
            "spec.yaml:2:3: error: [faults spec] the net has no place 'P42'");
  EXPECT_EQ(error_of(replaced(kSmallSpec, "resume: P2", "resume: P0")),
            "spec.yaml:10:13: error: [faults spec] 'P0' is no place of the net or of an earlier "
            "fault");
}

TEST(FaultSpec, SourceTwiceAndExceptOutsideTheSources) {
  EXPECT_EQ(error_of(replaced(kSmallSpec, "from: [P2]", "from: [P2, P2]")),
            "spec.yaml:6:16: error: [faults spec] 'from' (or 'all') names 'P2' twice");
  EXPECT_EQ(error_of(replaced(kSmallSpec, "from: [P2]", "from: [P2]\n    except: [P3]")),
            "spec.yaml:7:14: error: [faults spec] 'P3' is not among the fault's sources");
  EXPECT_EQ(error_of(replaced(kSmallSpec, "from: [P2]", "from: all\n    except: [P2]")),
            "spec.yaml:4:5: error: [faults spec] the fault 'fall' has no source left");
}

TEST(FaultSpec, NameTemplates) {
  EXPECT_EQ(error_of(replaced(kSmallSpec, "{activity}", "{activty}")),
            "spec.yaml:8:12: error: [faults spec] 'enter': '{activty}' is none of {activity}, "
            "{id}, {name}");
  EXPECT_EQ(error_of(replaced(kSmallSpec, "{activity}", "{activity")),
            "spec.yaml:8:12: error: [faults spec] 'enter': an unmatched brace in 'fell while "
            "{activity'");
  // P3 has no words: a name that needs them cannot be made.
  EXPECT_EQ(error_of(replaced(kSmallSpec, "from: [P2]", "from: [P2, P3]")),
            "spec.yaml:6:16: error: [faults spec] 'P3' has no words for {activity} in 'fell while "
            "{activity}' (list it under 'activities')");
}

TEST(FaultSpec, IdsTakenAndStopPlacesAsSources) {
  EXPECT_EQ(error_of(replaced(kSmallSpec, "{name: fallen}", "{id: T3, name: fallen}")),
            "spec.yaml:7:12: error: [faults spec] the id 'T3' is taken (by the net or another "
            "fault)");
  const std::string stop_then_hold = kSmallSpec +
                                     "  - name: battery\n"
                                     "    kind: stop\n"
                                     "    from: [P2]\n"
                                     "    place: {id: S, name: stopped}\n"
                                     "    enter: low\n"
                                     "  - name: link\n"
                                     "    kind: hold\n"
                                     "    from: [S]\n"
                                     "    place: held {id}\n"
                                     "    enter: lost\n"
                                     "    leave: back\n";
  EXPECT_EQ(error_of(stop_then_hold),
            "spec.yaml:18:12: error: [faults spec] 'S' is a stop place: nothing leaves it");
}

TEST(FaultSpec, MissingAndMistypedValues) {
  EXPECT_EQ(error_of(replaced(kSmallSpec, "    leave: got up\n", "")),
            "spec.yaml:4:5: error: [faults spec] a recover fault needs 'leave'");
  EXPECT_EQ(
      error_of(replaced(kSmallSpec, "    resume: P2\n", "")),
      "spec.yaml:4:5: error: [faults spec] a recover fault needs 'resume' (the place it leads "
      "back to)");
  EXPECT_EQ(error_of("- just a list\n"),
            "spec.yaml:1:1: error: [faults spec] a fault spec is a mapping (net, activities, "
            "faults)");
  EXPECT_EQ(error_of("activities: {P2: searching}\nfaults: []\n"),
            "spec.yaml:2:9: error: [faults spec] 'faults' is a list of faults (kind recover, hold "
            "or stop)");
  EXPECT_EQ(error_of(replaced(kSmallSpec, "{name: fallen}", "{name: fallen, at: [1, x]}")),
            "spec.yaml:7:35: error: [faults spec] 'place.at': a coordinate is a number from "
            "-1000000 to 1000000");
  EXPECT_EQ(error_of(replaced(kSmallSpec, "{name: fallen}", "{name: \"fall\\x01en\"}")),
            "spec.yaml:7:19: error: [faults spec] 'place.name' is one line of printable text");
}

TEST(FaultSpec, CommentCannotCloseTheXmlComment) {
  EXPECT_EQ(error_of("net: {comment: 'a -- b'}\n" + kSmallSpec),
            "spec.yaml:1:16: error: [faults spec] 'net.comment' may not contain '--' (it becomes "
            "an XML comment)");
}

// Any damage to the shipped spec is read, or refused as bad input: never a crash.
TEST(FaultSpec, MutatedSpecsAreReadOrRefused) {
  const auto text = read_text_file(kSpecPath);
  const auto net = paper_net();
  std::mt19937 random(20261222);
  int refused = 0, read = 0;
  for (int round = 0; round < 3000; ++round) {
    auto mutated = text;
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e) {
      const auto at = random() % mutated.size();
      const char pool[] = "PTall{}[]:,- \n#'\"0123456789x";
      switch (random() % 3) {
        case 0:
          mutated.erase(at, 1 + random() % 8);
          break;
        case 1:
          mutated.insert(at, 1, pool[random() % (sizeof pool - 1)]);
          break;
        default:
          mutated[at] = pool[random() % (sizeof pool - 1)];
      }
      if (mutated.empty()) mutated = "x";
    }
    try {
      const auto result = add_faults(net, parse_fault_spec(mutated, "mutated.yaml"));
      const auto written = petri::write_pnml(result.net);
      EXPECT_EQ(petri::write_pnml(petri::read_pnml(written, "again.pnml")), written);
      ++read;
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostics().front().file, "mutated.yaml");
      ++refused;
    }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(read, 10);
}

}  // namespace
}  // namespace pfnav::fault_handling
