#include "pfnav/simulation/replay.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "log_format.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "pfnav/supervisor/mission_models.hpp"
#include "pfnav/supervisor/supervisor.hpp"

namespace pfnav::supervisor {

namespace {

// A robot that answers from the log and notes the first command that differs from it.
class LoggedRobot final : public RobotPort {
 public:
  std::deque<detail::Sensed> frames;
  std::deque<std::pair<robot::Command, robot::Outcome>> commands;
  std::string problem;

  robot::Outcome execute(const robot::Command& c) override {
    if (commands.empty()) {
      note("the supervisor commanded " + describe(c) + ", the log has no more commands");
      return {};
    }
    const auto [logged, outcome] = commands.front();
    commands.pop_front();
    if (logged.motion != c.motion || std::fabs(logged.angle_deg - c.angle_deg) > 1e-9)
      note("the supervisor commanded " + describe(c) + ", the log says " + describe(logged));
    time_ += outcome.duration_s;
    return outcome;
  }
  robot::SensorFrame sense() override {
    if (frames.empty()) {
      note("the supervisor sensed more often than the log did");
      return {};
    }
    const auto s = frames.front();
    frames.pop_front();
    time_ = s.frame.time_s;
    link_ok_ = s.link_ok;
    return s.frame;
  }
  double time_s() const override { return time_; }
  bool link_ok() const override { return link_ok_; }

 private:
  static std::string describe(const robot::Command& c) {
    char b[64];
    std::snprintf(b, sizeof b, "%s %.3f", robot::motion_name(c.motion), c.angle_deg);
    return b;
  }
  void note(const std::string& m) {
    if (problem.empty()) problem = m;
  }
  double time_ = 0;
  bool link_ok_ = true;
};

}  // namespace

namespace {

// The map as the log has it (its pose estimate and how many times it changed) against the
// replayed one: a map that learned differently is a different run even before a decision
// differs. Empty when they agree (or neither keeps a map).
std::string map_mismatch(const nlohmann::json& line, const Context& ctx) {
  const bool logged = line.contains("map");
  if (!logged && !ctx.map) return {};
  if (logged != static_cast<bool>(ctx.map))
    return logged ? "the log has a map, the mission keeps none" : "the log has no map";
  const auto& m = line.at("map");
  const auto pose = ctx.map->pose();
  const auto& p = m.at("pose");
  const double dx = p.at(0).get<double>() - pose.x, dy = p.at(1).get<double>() - pose.y;
  const double dh = p.at(2).get<double>() - pose.heading;
  // The log's numbers are JSON doubles: exact, but for the last bit of a round trip.
  if (std::fabs(dx) > 1e-9 || std::fabs(dy) > 1e-9 || std::fabs(dh) > 1e-9)
    return "the map's pose differs from the log's";
  if (m.at("updates").get<long>() != ctx.map->updates())
    return "the map changed " + std::to_string(ctx.map->updates()) + " times, the log says " +
           std::to_string(m.at("updates").get<long>());
  return {};
}

// A run log's lines, each a JSON object, with their line numbers in the file.
struct LogLines {
  std::vector<nlohmann::json> lines;
  std::vector<int> line_of;  // each JSON line's number in the file
  int last_line = 0;
};

LogLines read_log_lines(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError(Diagnostic{path, {}, "replay", "cannot read the log (not a file)", {}});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Diagnostic{path, {}, "replay", "cannot read the log", {}});
  LogLines log;
  int& line_no = log.last_line;
  for (std::string text; std::getline(in, text);) {
    ++line_no;
    if (text.empty()) continue;
    try {
      log.line_of.push_back(line_no);
      log.lines.push_back(nlohmann::json::parse(text));
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(Diagnostic{path,
                                  {line_no, std::max(1, static_cast<int>(e.byte))},
                                  "replay",
                                  "not a JSON line (a run log is one JSON object per line)",
                                  {}});
    } catch (const nlohmann::json::exception& e) {  // a number past a double's range, say
      throw InputError(Diagnostic{
          path, {line_no, 1}, "replay", std::string("not a line of a run log: ") + e.what(), {}});
    }
  }
  return log;
}

// One logged cycle run again: what differs from the log ("" when nothing does).
std::string replay_cycle(const nlohmann::json& line, Supervisor& sup, LoggedRobot& robot,
                         const Context& ctx) {
  robot.frames.clear();
  robot.commands.clear();
  for (const auto& f : line.at("senses")) robot.frames.push_back(detail::frame_from_json(f));
  for (const auto& c : line.at("commands"))
    robot.commands.push_back({detail::command_from_json(c), detail::outcome_from_json(c)});
  const std::size_t fired_before = sup.fired().size();
  sup.cycle();
  const std::string fired = sup.fired().size() > fired_before
                                ? sup.net().transition(sup.fired().back()).id
                                : std::string();
  const auto& logged = line.at("fired");
  const std::string logged_fired = logged.is_null() ? "" : logged.get<std::string>();
  if (!robot.problem.empty()) return robot.problem;
  if (fired != logged_fired)
    return "fired " + (fired.empty() ? "nothing" : fired) + ", the log says " +
           (logged_fired.empty() ? "nothing" : logged_fired);
  if (!robot.commands.empty())
    return "the log has " + std::to_string(robot.commands.size()) + " more commands";
  return map_mismatch(line, ctx);
}

}  // namespace

ReplayResult replay_log(const std::string& path) {
  const auto log = read_log_lines(path);
  const auto& lines = log.lines;
  const auto fail = [&](int line, const std::string& m) {
    throw InputError(Diagnostic{path, {line, 1}, "replay", m, {}});
  };
  if (lines.empty() || !lines[0].is_object() || !lines[0].contains("pfnav_log"))
    fail(1, "no run-log header on the first line");
  if (lines.size() < 2)
    fail(log.last_line + 1, "the log has no cycles after its header: nothing to check");
  ReplayResult result;
  std::size_t k = 0;  // the line being checked, for errors
  try {
    const auto& head = lines[0];
    MissionModels models(head.at("mission").get<std::string>());
    const auto& mission = models.mission;
    const auto params = robot::read_body_file(head.at("body").get<std::string>());
    LoggedRobot robot;
    Variables vars;
    const robot::Camera camera(params.camera);
    Context ctx(robot, vars, models.navigator, models.ir, params.camera, camera.focal_px());
    ctx.set_body(params);
    ctx.set_mission(mission, head.value("seed", std::uint64_t{1}));
    if (head.value("oracle_map", false) && ctx.map)
      give_true_map(*ctx.map, world::read_world_file(
                                  world::resolve_world(head.at("world").get<std::string>())));
    for (const auto& f : head.at("senses")) robot.frames.push_back(detail::frame_from_json(f));
    Supervisor sup(mission, ctx);
    result.mission = mission.name;
    for (k = 1; k < lines.size(); ++k) {
      const auto problem = replay_cycle(lines[k], sup, robot, ctx);
      ++result.cycles;
      if (!problem.empty()) {
        result.matches = false;
        result.mismatch =
            "cycle " + std::to_string(lines[k].at("cycle").get<int>()) + ": " + problem;
        return result;
      }
    }
    result.outcome = (ctx.finished ? ctx.finished : "unfinished");
  } catch (const nlohmann::json::exception& e) {
    fail(log.line_of[std::min(k, log.line_of.size() - 1)],
         std::string("malformed log: ") + e.what());
  } catch (const std::out_of_range& e) {
    fail(log.line_of[std::min(k, log.line_of.size() - 1)],
         std::string("malformed log: ") + e.what());
  }
  return result;
}

}  // namespace pfnav::supervisor
