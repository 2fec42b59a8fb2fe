// A mission's `verify:` properties: the robust mission's claims hold; a mission whose net fails
// one is refused before it runs, with the counterexample; a bad query is a located error.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>

#include "pfnav/petri/pnml.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "pfnav/supervisor/mission.hpp"
#include "pfnav/supervisor/verification.hpp"

namespace pfnav::supervisor {
namespace {

const std::string kModels = std::string(PFNAV_SOURCE_DIR) + "/models/";

// The robust mission's text with its net named by an absolute path (so that a copy elsewhere
// still finds it) and `extra` appended to its verify block.
std::string robust_with(const std::string& extra) {
  std::ifstream in(kModels + "mission-robust.yaml");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  text = std::regex_replace(text, std::regex("\nnet: supervisor-robust.pnml"),
                            "\nnet: " + kModels + "supervisor-robust.pnml");
  text = std::regex_replace(text, std::regex("\nfis: "), "\nfis: " + kModels);
  return text + extra;
}

std::string write_temp(const std::string& name, const std::string& text) {
  auto path = ::testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(MissionVerification, TheRobustMissionsClaimsHold) {
  const auto mission = read_mission_file(resolve_mission("robust"));
  const auto net = petri::read_pnml_file(mission.net_path);
  ASSERT_GE(mission.properties.size(), 6u);
  for (const auto& v : verify_properties(mission, net))
    EXPECT_TRUE(v.holds()) << v.property->name << ": " << v.answer.unknown_reason;
  EXPECT_NO_THROW(require_properties(mission, net));
}

TEST(MissionVerification, AMissionWhoseNetFailsAPropertyIsRefusedWithTheCounterexample) {
  // The robust net lets a robot that fell while knocking the target down search, find and knock
  // it again: "the knock place is entered once" does not hold.
  const auto path =
      write_temp("knock-once.yaml", robust_with("  knocks_once: G (P7 -> X G !P7)\n"));
  const auto mission = read_mission_file(path);
  const auto net = petri::read_pnml_file(mission.net_path);
  const auto verdicts = verify_properties(mission, net);
  ASSERT_FALSE(verdicts.back().holds());
  try {
    require_properties(mission, net);
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    const auto line = std::to_string(mission.properties.back().position.line);
    EXPECT_NE(what.find(path + ":" + line +
                        ":16: error: [verify] the net does not have property "
                        "'knocks_once'"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("counterexample: T1 (Instruction received)"), std::string::npos) << what;
    EXPECT_NE(what.find("T20 (Robot fell while knocking down)"), std::string::npos) << what;
  }
  RunOptions o;
  o.mission = path;
  EXPECT_THROW(run_mission(o), InputError);  // pfnav run and batch refuse it
}

TEST(MissionVerification, ABadQueryIsLocatedInTheMissionFile) {
  const auto path = write_temp("bad-query.yaml", robust_with("  typo: AG !(P6 && P99)\n"));
  const auto mission = read_mission_file(path);
  const auto net = petri::read_pnml_file(mission.net_path);
  try {
    verify_properties(mission, net);
    ADD_FAILURE();
  } catch (const InputError& e) {
    const auto line = std::to_string(mission.properties.back().position.line);
    EXPECT_NE(std::string(e.what()).find(path + ":" + line +
                                         ":20: error: [query] property 'typo': the net has no "
                                         "place 'P99'"),
              std::string::npos)
        << e.what();
  }
  // Quoted, the column still points into the query.
  const auto quoted = write_temp("quoted.yaml", robust_with("  typo: \"AG !(P6 && P99)\"\n"));
  try {
    verify_properties(read_mission_file(quoted), net);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":21: error: [query] property 'typo'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_mission(robust_with("  empty: [1, 2]\n"), "m.yaml"), InputError);
}

}  // namespace
}  // namespace pfnav::supervisor
