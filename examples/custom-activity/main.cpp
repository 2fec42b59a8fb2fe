// A program of its own on pfnav: a robot in a corridor behind pfnav's RobotPort, two activities
// and a guard variable registered beside pfnav's, and a mission file naming them, run by pfnav's
// supervisor. Prints what the robot did; exit 0 when the mission succeeded.

#include <cmath>
#include <cstdio>
#include <memory>
#include <pfnav/perception/ir_calibration.hpp>
#include <pfnav/robot/sensors.hpp>
#include <pfnav/supervisor/activity_registry.hpp>
#include <pfnav/supervisor/supervisor.hpp>

namespace sup = pfnav::supervisor;
using pfnav::robot::Command;
using pfnav::robot::Motion;

// The robot: a body in a corridor, `wall_m` ahead of it; walks shorten the gap, the front IR
// reads it (the Sharp curve through pfnav's ADC model), the sides read the far walls.
class CorridorRobot final : public sup::RobotPort {
 public:
  explicit CorridorRobot(double wall_m) : gap_m_(wall_m) {}
  pfnav::robot::Outcome execute(const Command& c) override {
    pfnav::robot::Outcome o;
    o.duration_s = 1.0;
    if (c.motion == Motion::kWalkShort) o.moved_m = 0.05;
    if (c.motion == Motion::kWalkMedium) o.moved_m = 0.15;
    if (c.motion == Motion::kWalkLong) o.moved_m = 0.30;
    o.steps = static_cast<int>(std::round(o.moved_m / 0.05));
    gap_m_ -= o.moved_m;
    time_s_ += o.duration_s;
    ++motions;
    return o;
  }
  pfnav::robot::SensorFrame sense() override {
    pfnav::robot::SensorFrame f;
    f.time_s = time_s_;
    const double ranges[3] = {gap_m_, 1.3, 1.3};
    for (int i = 0; i < 3; ++i)
      f.ir_adc[static_cast<std::size_t>(i)] = ir_.counts(pfnav::robot::sharp_voltage(ranges[i]));
    return f;
  }
  double time_s() const override { return time_s_; }
  double gap_m() const { return gap_m_; }
  int motions = 0;

 private:
  double gap_m_, time_s_ = 0;
  pfnav::robot::IrArray ir_{pfnav::robot::IrParams{}};
};

// Walks while the front beam reads farther than stop_cm: long walks when far, short ones near.
class ApproachWall final : public sup::Activity {
 public:
  static sup::ActivitySchema schema() {
    return {"walks towards what the front beam sees, stopping short of it",
            {{"stop_cm",
              sup::ParameterSpec::Kind::kNumber,
              {30},
              20,
              130,
              "cm",
              "no walk once the front beam reads this near"}}};
  }
  explicit ApproachWall(const sup::ActivityParameters& p) : stop_cm_(p.number("stop_cm")) {}
  void step(sup::Context& c) override {
    const double front = c.vars[sup::Var::kFront];
    if (front <= stop_cm_) return;
    c.command({front - stop_cm_ > 40 ? Motion::kWalkLong : Motion::kWalkShort, 0});
  }

 private:
  double stop_cm_;
};

// Beeps `times` times (here: prints), then says so through this program's own variable.
class Beep final : public sup::Activity {
 public:
  static sup::ActivitySchema schema() {
    return {"beeps a number of times",
            {{"times", sup::ParameterSpec::Kind::kWhole, {1}, 1, 10, "", "how many beeps"}}};
  }
  Beep(const sup::ActivityParameters& p, sup::UserVariable beeped)
      : times_(p.whole("times")), beeped_(beeped) {}
  void step(sup::Context& c) override {
    for (int i = 0; i < times_; ++i) std::printf("beep\n");
    c.vars[beeped_] = 1;
  }

 private:
  int times_;
  sup::UserVariable beeped_;
};

int main() {
  try {
    auto registry = sup::shipped_activities();
    registry.add<ApproachWall>("approach_wall");  // schema() and a constructor: enough
    // An activity that needs more than its parameters gets it from its factory.
    const auto beeped = registry.add_variable("beeped", "1 once the beep sounded");
    registry.add("beep", Beep::schema(), [beeped](const sup::ActivityParameters& p) {
      return std::make_unique<Beep>(p, beeped);
    });

    // The IR calibration every Context needs (the frames carry ADC counts), from the installed
    // pfnav's data folder (find_package's pfnav_DATA_DIR, see CMakeLists.txt). No FIS: this
    // mission does not explore with the wall follower.
    const std::string models = PFNAV_DATA_DIR "/models/";
    const auto ir = pfnav::perception::read_ir_calibration(models + "ir-calibration.csv");

    const auto mission = sup::read_mission_file(MISSION_DIR "/approach.yaml");
    CorridorRobot robot(1.5);
    sup::Variables vars;
    sup::Context ctx(robot, vars, ir, pfnav::robot::CameraParams{}, 100);
    sup::Supervisor supervisor(mission, ctx, registry);
    while (supervisor.cycle()) {
    }
    std::printf("%s after %d motions, %.2f m from the wall, %d cycles\n", ctx.finished,
                robot.motions, robot.gap_m(), supervisor.cycles());
    return ctx.success ? 0 : 1;
  } catch (const pfnav::InputError& e) {
    for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.to_string().c_str());
    return 2;
  }
}
