// The activity registry: shipped activities checked against their schemas, a program's own
// activities and guard variables beside them, and a mission of its own run with them.

#include "pfnav/supervisor/activity_registry.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/perception/ir_calibration.hpp"
#include "pfnav/robot/sensors.hpp"
#include "pfnav/supervisor/guards.hpp"
#include "pfnav/supervisor/supervisor.hpp"
#include "support/temp_dir.hpp"

namespace pfnav::supervisor {
namespace {

const std::string kModels = std::string(PFNAV_SOURCE_DIR) + "/models/";
using Kind = ParameterSpec::Kind;

ActivityBinding binding(const std::string& activity,
                        std::map<std::string, std::vector<double>> parameters = {}) {
  return {"P7", activity, std::move(parameters), {12, 3}, "m.yaml", ""};
}

std::string error_of(const ActivityRegistry& r, const ActivityBinding& b) {
  try {
    r.make(b, "m.yaml");
  } catch (const InputError& e) {
    return e.diagnostics().front().to_string();
  }
  return "";
}

TEST(ActivityRegistry, EveryShippedActivityBuildsFromItsDefaults) {
  const auto& r = shipped_activities();
  std::set<std::string> names;
  for (const auto& e : r.entries()) {
    names.insert(e.name);
    EXPECT_FALSE(e.schema.doc.empty()) << e.name;
    EXPECT_NE(r.make(binding(e.name), "m.yaml"), nullptr) << e.name;
    for (const auto& p : e.schema.parameters) {
      EXPECT_FALSE(p.doc.empty()) << e.name << "." << p.name;
      for (const double d : p.fallback)
        EXPECT_TRUE(p.kind == Kind::kFlag || (d >= p.min && d <= p.max)) << e.name << "." << p.name;
    }
  }
  // Every activity the shipped missions bind (docs/supervisor.md's table).
  for (const char* n :
       {"wait", "search", "turn_to_goal", "focus", "compute_distance", "walk_to_goal", "knock_down",
        "done", "explore", "change_direction", "get_up", "hold", "safe_stop", "none"})
    EXPECT_TRUE(names.count(n)) << n;
}

// Each parameter of each shipped activity, given a value just outside what its schema allows,
// is refused at the binding's line, naming the parameter.
TEST(ActivityRegistry, ValuesOutsideASchemaAreLocatedErrors) {
  const auto& r = shipped_activities();
  int checked = 0;
  for (const auto& e : r.entries()) {
    for (const auto& p : e.schema.parameters) {
      std::vector<double> bad_values{p.kind == Kind::kFlag ? 2.0 : p.max + 1,
                                     p.kind == Kind::kFlag ? 0.5 : p.min - 1};
      if (p.kind == Kind::kWhole) bad_values.push_back(p.min + 0.5);
      for (const double bad : bad_values) {
        const auto text = error_of(r, binding(e.name, {{p.name, {bad}}}));
        EXPECT_NE(text.find("m.yaml:12:3: error: [mission] place P7: '" + p.name + "' is"),
                  std::string::npos)
            << e.name << "." << p.name << " = " << bad << ": " << text;
        ++checked;
      }
      if (p.kind != Kind::kList) {
        const auto two = error_of(r, binding(e.name, {{p.name, {p.fallback[0], p.fallback[0]}}}));
        EXPECT_NE(two.find("'" + p.name + "' is one number"), std::string::npos) << two;
      }
    }
  }
  EXPECT_GT(checked, 30);
  EXPECT_NE(error_of(r, binding("search", {{"sweep", {1}}}))
                .find("has no parameter 'sweep' (it has min_new_cm, sweep_deg)"),
            std::string::npos);
  EXPECT_NE(error_of(r, binding("fly")).find("unknown activity 'fly' (known: wait, search"),
            std::string::npos);
}

struct Counter final : Activity {
  static ActivitySchema schema() {
    return {"counts its steps",
            {{"limit", Kind::kWhole, {3}, 1, 10, "", "steps before done"},
             {"gains", Kind::kList, {1, 2}, 0, 5, "", "a list"}}};
  }
  explicit Counter(const ActivityParameters& p) : limit(p.whole("limit")), gains(p.list("gains")) {}
  void step(Context&) override { ++steps; }
  int limit, steps = 0;
  std::vector<double> gains;
};

struct Plain final : Activity {
  void step(Context&) override {}
};

TEST(ActivityRegistry, AProgramAddsItsOwnActivitiesBesideTheShippedOnes) {
  auto r = shipped_activities();
  r.add<Counter>("counter");
  r.add<Plain>("plain");
  const auto built = r.make(binding("counter", {{"limit", {7}}}), "m.yaml");
  const auto* counter = dynamic_cast<const Counter*>(built.get());
  ASSERT_NE(counter, nullptr);
  EXPECT_EQ(counter->limit, 7);
  EXPECT_EQ(counter->gains, (std::vector<double>{1, 2}));
  EXPECT_NE(error_of(r, binding("counter", {{"limit", {11}}}))
                .find("'limit' is a whole number from 1 to 10, not 11"),
            std::string::npos);
  EXPECT_NE(error_of(r, binding("plain", {{"x", {1}}})).find("has no parameter 'x'"),
            std::string::npos);
  // The shipped registry is untouched: a copy was extended.
  EXPECT_EQ(shipped_activities().find("counter"), nullptr);
  EXPECT_THROW(r.add<Plain>("plain"), std::invalid_argument);
  EXPECT_THROW(r.add<Plain>("search"), std::invalid_argument);
  EXPECT_THROW(r.add<Plain>("Bad Name"), std::invalid_argument);
  EXPECT_THROW(r.add("no_default", {"", {{"x", Kind::kNumber, {}, 0, 1, "", ""}}},
                     [](const ActivityParameters&) { return std::make_unique<Plain>(); }),
               std::invalid_argument);
}

TEST(ActivityRegistry, AnActivityReadingAParameterItDidNotDeclareIsABug) {
  const ActivitySchema schema{"", {{"a", Kind::kNumber, {1}, 0, 2, "", ""}}};
  const auto b = binding("x");
  const std::string file = "m.yaml";
  const ActivityParameters p(b, file, schema);
  EXPECT_EQ(p.number("a"), 1);
  EXPECT_THROW(static_cast<void>(p.number("b")), std::logic_error);
}

TEST(ActivityRegistry, AProgramsVariablesAreGuardVariables) {
  auto r = shipped_activities();
  const auto beeped = r.add_variable("beeped", "1 once it beeped");
  const auto count = r.add_variable("count", "beeps so far");
  EXPECT_EQ(beeped.slot, 0u);
  EXPECT_EQ(count.slot, 1u);
  EXPECT_THROW(r.add_variable("front", ""), std::invalid_argument);
  EXPECT_THROW(r.add_variable("beeped", ""), std::invalid_argument);
  EXPECT_THROW(r.add_variable("2x", ""), std::invalid_argument);
  Variables vars;
  Guard g("beeped && count >= 2 && front < 40", vars, "m.yaml", {}, r.variable_names());
  vars[Var::kFront] = 30;
  vars[count] = 2;
  EXPECT_FALSE(g.holds());
  vars[beeped] = 1;
  EXPECT_TRUE(g.holds());
  vars.clear_outcomes();  // they are outcomes: cleared when a place is entered
  EXPECT_EQ(vars[beeped], 0);
  try {
    Guard bad("beped", vars, "m.yaml", {4, 7}, r.variable_names());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown name 'beped'"), std::string::npos);
    EXPECT_NE(e.diagnostics().front().message.find(", beeped, count)"), std::string::npos)
        << e.diagnostics().front().message;
  }
  for (std::size_t i = 2; i < Variables::kUserSlots; ++i)
    r.add_variable("v" + std::to_string(i), "");
  EXPECT_THROW(r.add_variable("one_more", ""), std::invalid_argument);
}

// A robot that walks towards a wall 1.2 m ahead.
class WallAhead final : public RobotPort {
 public:
  robot::Outcome execute(const robot::Command& c) override {
    robot::Outcome o;
    o.duration_s = 1;
    o.moved_m = c.motion == robot::Motion::kWalkShort ? 0.05 : 0;
    gap_m -= o.moved_m;
    time_ += 1;
    return o;
  }
  robot::SensorFrame sense() override {
    robot::SensorFrame f;
    f.time_s = time_;
    const robot::IrArray ir{robot::IrParams{}};
    f.ir_adc = {ir.counts(robot::sharp_voltage(gap_m)), ir.counts(robot::sharp_voltage(1.3)),
                ir.counts(robot::sharp_voltage(1.3))};
    return f;
  }
  double time_s() const override { return time_; }
  double gap_m = 1.2;

 private:
  double time_ = 0;
};

// What a program's own Context needs: its robot, the variables and the IR calibration (no FIS:
// its missions do not explore with the wall follower).
struct OwnRobot {
  WallAhead robot;
  Variables vars;
  perception::IrCalibration ir = perception::read_ir_calibration(kModels + "ir-calibration.csv");
  Context ctx{robot, vars, ir, robot::CameraParams{}, 100};
};

TEST(ActivityRegistry, AMissionOfItsOwnRunsWithItsOwnActivitiesAndVariables) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("pfnav_registry_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "net.pnml") << R"(<pnml><net id="n" type="ptnet"><page id="p">
    <place id="A"><initialMarking><text>1</text></initialMarking></place>
    <place id="B"/><transition id="U1"/><transition id="U2"/>
    <arc id="a" source="A" target="U1"/><arc id="b" source="U1" target="B"/>
    <arc id="c" source="B" target="U2"/><arc id="d" source="U2" target="A"/>
    </page></net></pnml>)";
  std::ofstream(dir / "mission.yaml") << "name: own\nnet: net.pnml\nplaces:\n"
                                         "  A: { activity: approach, stop_cm: 40 }\n"
                                         "  B: finish\n"
                                         "transitions:\n  U1: near\n  U2: '0'\n";
  struct Approach final : Activity {
    double stop_cm;
    UserVariable near;
    Approach(double s, UserVariable n) : stop_cm(s), near(n) {}
    void step(Context& c) override {
      if (c.vars[Var::kFront] > stop_cm)
        c.command({robot::Motion::kWalkShort, 0});
      else
        c.vars[near] = 1;
    }
  };
  struct Finish final : Activity {
    void step(Context& c) override {
      c.finished = "own_done";
      c.success = true;
    }
  };
  auto r = shipped_activities();
  const auto near = r.add_variable("near", "the wall is near");
  r.add("approach",
        {"walks to the wall", {{"stop_cm", Kind::kNumber, {30}, 20, 130, "cm", "how near"}}},
        [near](const ActivityParameters& p) {
          return std::make_unique<Approach>(p.number("stop_cm"), near);
        });
  r.add<Finish>("finish");
  const auto mission = read_mission_file((dir / "mission.yaml").string());
  OwnRobot own;
  Supervisor sup(mission, own.ctx, r);
  int cycles = 0;
  while (sup.cycle() && cycles < 200) ++cycles;
  EXPECT_STREQ(own.ctx.finished, "own_done");
  EXPECT_TRUE(own.ctx.success);
  // It stopped where its parameter said: the front beam within 40 cm, not much nearer.
  EXPECT_LE(own.robot.gap_m, 0.42);
  EXPECT_GE(own.robot.gap_m, 0.30);
  // pfnav's own registry does not know these names: the same mission is refused there.
  try {
    Supervisor refused(mission, own.ctx);
    ADD_FAILURE();
  } catch (const InputError& e) {
    const auto text = e.diagnostics().front().to_string();
    EXPECT_NE(text.find("unknown activity 'approach'"), std::string::npos) << text;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pfnav::supervisor

namespace pfnav::supervisor {
namespace {

// net.pnml in `dir`: A (marked) → U1 → B, for a mission file beside it.
void write_two_place_net(const pfnav::testing::TempDir& dir) {
  dir.file("net.pnml", R"(<pnml><net id="n" type="ptnet"><page id="p">
    <place id="A"><initialMarking><text>1</text></initialMarking></place>
    <place id="B"/><transition id="U1"/>
    <arc id="a" source="A" target="U1"/><arc id="b" source="U1" target="B"/>
    </page></net></pnml>)");
}

// An exception inside a control cycle says the cycle, the place and its activity.
TEST(ControlCycle, AnActivitysExceptionNamesTheCycleThePlaceAndTheActivity) {
  const pfnav::testing::TempDir dir;
  write_two_place_net(dir);
  const auto path = dir.file("mission.yaml",
                             "name: breaks\nnet: net.pnml\nplaces:\n  A: wait\n  B: breaks\n"
                             "transitions:\n  U1: '1'\n");
  struct Breaks final : Activity {
    int steps = 0;
    void step(Context&) override {
      if (++steps == 3) throw std::runtime_error("the gripper is gone");
    }
  };
  auto r = shipped_activities();
  r.add<Breaks>("breaks");
  const auto mission = read_mission_file(path);
  OwnRobot own;
  Supervisor sup(mission, own.ctx, r);
  try {
    for (int i = 0; i < 10; ++i) sup.cycle();
    ADD_FAILURE() << "no exception";
  } catch (const ControlCycleError& e) {
    // Cycle 1 fires U1 (B entered); B steps in cycles 2, 3, 4: its third step throws.
    EXPECT_EQ(e.cycle(), 4);
    EXPECT_EQ(e.where(), "place B (activity breaks)");
    EXPECT_STREQ(e.what(), "cycle 4, place B (activity breaks): the gripper is gone");
  }
}

// A Context built without the FIS: the wall follower's `explore` says what is missing when it
// is reached, not before (a mission navigating by map never asks for it).
TEST(ControlCycle, ExploringWithTheFisThatTheContextWasNotGivenNamesWhatIsMissing) {
  const pfnav::testing::TempDir dir;
  write_two_place_net(dir);
  const auto path = dir.file("mission.yaml",
                             "name: explores\nnet: net.pnml\nplaces:\n  A: explore\n  B: done\n"
                             "transitions:\n  U1: '0'\n");
  OwnRobot own;
  EXPECT_FALSE(own.ctx.has_navigator());
  Supervisor sup(read_mission_file(path), own.ctx);
  try {
    sup.cycle();
    ADD_FAILURE() << "no exception";
  } catch (const ControlCycleError& e) {
    EXPECT_EQ(e.where(), "place A (activity explore)");
    EXPECT_NE(std::string(e.what()).find("no FIS wall follower"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pfnav::supervisor
