#include "pfnav/simulation/simulation.hpp"

#include <yaml-cpp/yaml.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "log_format.hpp"
#include "pfnav/common/data_path.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/supervisor/mission_models.hpp"
#include "pfnav/supervisor/supervisor.hpp"
#include "pfnav/yaml/document.hpp"
#include "rc100_channel.hpp"

namespace pfnav::supervisor {

namespace {

// The trajectory's colour for a place bound to a shipped activity, when the mission file gives
// none: one per kind of activity, whatever the net calls its places.
const char* activity_color(const std::string& activity) {
  static const std::map<std::string, const char*> kColors = {
      {"search", "#1f77b4"},          {"turn_to_goal", "#17becf"}, {"focus", "#bcbd22"},
      {"walk_to_goal", "#2ca02c"},    {"knock_down", "#d62728"},   {"explore", "#ff7f0e"},
      {"change_direction", "#e377c2"}};
  const auto it = kColors.find(activity);
  return it == kColors.end() ? "" : it->second;
}

std::map<std::string, PlaceStyle> styles_of_places(const MissionFile& m, const petri::Net& net) {
  std::map<std::string, PlaceStyle> styles;
  for (const auto& b : m.activities) {
    const auto p = net.find_place(b.place);
    const std::string name = p ? net.place(*p).name : "";
    styles[b.place] = {b.color.empty() ? activity_color(b.activity) : b.color,
                       b.place + " " + (name.empty() ? b.activity : name)};
  }
  return styles;
}

// The robot, recording what it was told, what it answered and sensed (for the log), and, for
// the simulated body, what really happened (the supervisor never sees that).
class RecordingRobot final : public RobotPort {
 public:
  RecordingRobot(RobotPort& inner, const robot::Body* truth, RunResult& result)
      : inner_(inner), truth_(truth), result_(result) {}
  robot::Outcome execute(const robot::Command& c) override {
    const auto before = truth_ ? truth_->pose() : world::Pose{};
    const auto o = inner_.execute(c);
    if (truth_) {
      result_.path_m += std::hypot(truth_->pose().x - before.x, truth_->pose().y - before.y);
      const world::Vec2 at{truth_->pose().x, truth_->pose().y};
      // A collision is drawn where the body touched (the walk stopped just short of it).
      if (o.bumped)
        result_.marks.push_back({truth_->world().nearest_point(at, truth_->target_standing()), "x",
                                 "#d62728", "collision"});
      if (o.fell) result_.marks.push_back({at, "o", "#9467bd", "fall"});
    } else {
      result_.path_m += o.moved_m;
    }
    commands_.push_back(c);
    outcomes_.push_back(o);
    return o;
  }
  robot::SensorFrame sense() override {
    // The link's state as of this frame is what the supervisor gets (and the log keeps): asked
    // again later it could have changed, and a replay would not see the same.
    senses_.push_back({inner_.sense(), inner_.link_ok()});
    return senses_.back().frame;
  }
  double time_s() const override { return inner_.time_s(); }
  bool link_ok() const override { return senses_.empty() || senses_.back().link_ok; }
  std::vector<std::pair<std::string, double>> link_statistics() const override {
    return inner_.link_statistics();
  }
  std::vector<robot::Command>& commands() { return commands_; }
  std::vector<robot::Outcome>& outcomes() { return outcomes_; }
  std::vector<detail::Sensed>& senses() { return senses_; }
  const std::vector<robot::Command>& commands() const { return commands_; }
  const std::vector<robot::Outcome>& outcomes() const { return outcomes_; }
  const std::vector<detail::Sensed>& senses() const { return senses_; }

 private:
  RobotPort& inner_;
  const robot::Body* truth_;
  RunResult& result_;
  std::vector<robot::Command> commands_;
  std::vector<robot::Outcome> outcomes_;
  std::vector<detail::Sensed> senses_;
};

}  // namespace

namespace {

// A point of the supervisor's frame (the start at the origin, heading 0) in the world's.
world::Vec2 in_world(const world::Pose& start, double x, double y) {
  return {start.x + x * std::cos(start.heading) - y * std::sin(start.heading),
          start.y + x * std::sin(start.heading) + y * std::cos(start.heading)};
}

}  // namespace

void give_true_map(mapping::Mapper& map, const world::World& w) {
  const double half = map.grid().cell_m() / 2;
  map.set_truth([&](double x, double y) {
    const world::Vec2 p = in_world(w.start(), x, y);
    return p.x < 0 || p.y < 0 || p.x > w.width() || p.y > w.height() ||
           w.disk_collides(p, half, false);
  });
}

FaultProfile read_fault_profile(const std::string& name_or_path) {
  const auto path = resolve_named_file(
      name_or_path,
      {"models", "faults-", "faults", "fault profile", "none, paper, paper-falls, harsh"});
  // read_text_file refuses devices and pipes; yaml::load the rest of what is not a profile.
  return parse_fault_profile(read_text_file(path), path);
}

namespace {

// link: { loss, outage_every_s, outage_s, status_timeout_s } (each optional).
template <class Fail>
void link_block(const YAML::Node& v, SimulatedLink& link, const Fail& fail) {
  if (!v.IsMap()) fail(v, "'link' is a mapping (loss, outage_every_s, outage_s, status_timeout_s)");
  link.enabled = true;
  for (const auto& p : v) {
    const auto k = p.first.as<std::string>();
    const double x = p.second.as<double>();
    const auto within = [&](double lo, double hi, const char* what) {
      if (!(x >= lo && x <= hi)) fail(p.second, "'link." + k + "' is " + what);
    };
    if (k == "loss") {
      within(0, 1, "a probability (0 to 1)");
      link.loss = x;
    } else if (k == "outage_every_s") {
      // (a mean of at least 0.1 s: the outages of a run stay countable)
      if (x != 0) within(0.1, 1e6, "0 (no outages) or a time from 0.1 to 1000000 s");
      link.outage_every_s = x;
    } else if (k == "outage_s") {
      within(0, 3600, "a time from 0 to 3600 s");
      link.outage_s = x;
    } else if (k == "status_timeout_s") {
      within(0.1, 600, "a time from 0.1 to 600 s");
      link.status_timeout_s = x;
    } else {
      fail(p.first, "unknown key 'link." + k +
                        "' (expected loss, outage_every_s, outage_s, status_timeout_s)");
    }
  }
}

}  // namespace

FaultProfile parse_fault_profile(const std::string& text, const std::string& path) {
  FaultProfile f;
  const auto fail = [&](const YAML::Node& n, const std::string& m) {
    throw InputError(Diagnostic{path, {n.Mark().line + 1, n.Mark().column + 1}, "faults", m, {}});
  };
  try {
    const YAML::Node root = yaml::load(text, path, "faults");
    if (!root.IsMap()) fail(root, "a fault profile is a mapping (name, falls, link)");
    for (const auto& kv : root) {
      const auto key = kv.first.as<std::string>();
      if (key == "name") {
        f.name = kv.second.as<std::string>();
      } else if (key == "falls") {
        for (const auto& p : kv.second) {
          const auto k = p.first.as<std::string>();
          const double v = p.second.as<double>();
          if (!(v >= 0 && v <= 1)) fail(p.second, "'falls." + k + "' is a probability (0 to 1)");
          if (k == "per_step")
            f.fall_per_step = v;
          else if (k == "on_bump")
            f.fall_on_bump = v;
          else
            fail(p.first, "unknown key 'falls." + k + "' (expected per_step, on_bump)");
        }
      } else if (key == "link") {
        link_block(kv.second, f.link, fail);
      } else {
        fail(kv.first, "unknown key '" + key + "' (expected name, falls, link)");
      }
    }
  } catch (const YAML::Exception& e) {
    throw InputError(Diagnostic{path, {e.mark.line + 1, e.mark.column + 1}, "faults", e.msg, {}});
  }
  return f;
}

SimulationSetup load_setup(const RunOptions& o) {
  SimulationSetup s{world::read_world_file(world::resolve_world(o.world)),
                    robot::read_body_file(robot::resolve_body(o.body)),
                    {}};
  const auto faults = read_fault_profile(o.faults);
  s.body.noise.fall_per_step = faults.fall_per_step;
  s.body.noise.fall_on_bump = faults.fall_on_bump;
  s.link = faults.link;
  return s;
}

std::shared_ptr<const RunInputs> load_inputs(const RunOptions& o) {
  return std::make_shared<const RunInputs>(RunInputs{MissionSources(o.mission), load_setup(o)});
}

// Everything one mission needs, in the order it is built (members refer to earlier ones).
struct MissionRun::Impl {
  explicit Impl(const RunOptions& o)
      : options(o),
        models(o.inputs ? o.inputs->models : MissionSources(o.mission)),
        setup(o.inputs ? o.inputs->setup : load_setup(o)),
        body(setup.body, setup.world, o.seed),
        simulated(body),
        rc100(setup.link.enabled && !o.robot
                  ? std::make_unique<Rc100Channel>(body, setup.link, o.seed)
                  : nullptr),
        // Over a link the body is the robot's (or the emulator's); here only what it tells.
        truth(o.robot ? nullptr : &body),
        robot(o.robot ? *o.robot
              : rc100 ? *rc100
                      : static_cast<RobotPort&>(simulated),
              truth, result),
        ctx(robot, vars, models.navigator, models.ir, setup.body.camera, body.camera().focal_px()) {
    result.mission = models.mission.name;
    result.world = setup.world.name();
    result.seed = o.seed;
    ctx.set_body(setup.body);
    ctx.set_mission(models.mission, o.seed);
    if (o.oracle_map) give_true_map();
    supervisor = std::make_unique<Supervisor>(models.mission, ctx);
    result.place_styles = styles_of_places(models.mission, supervisor->net());
    if (!o.log_path.empty()) open_log();
    result.trajectory.push_back({where(), place_id()});
    state_place = supervisor->current_place();  // cycle 0: the initial marking, the first frame
  }

  void give_true_map() {
    if (!ctx.map)
      throw InputError(Diagnostic{options.mission,
                                  {},
                                  "mission",
                                  "--oracle-map needs a mission that keeps a map (a 'map:' block)",
                                  {}});
    supervisor::give_true_map(*ctx.map, setup.world);
  }

  std::string place_id() const { return supervisor->net().place(supervisor->current_place()).id; }

  // The true path in simulation; over a link, the dead-reckoned one (in the world's frame).
  world::Vec2 where() const {
    if (truth) return {body.pose().x, body.pose().y};
    return in_world(setup.world.start(), ctx.x, ctx.y);
  }

  nlohmann::json header_json() {
    // What replay needs to rebuild the supervisor, and the frame it first sensed.
    nlohmann::json head = {{"pfnav_log", 1},
                           {"cycle", 0},
                           {"mission", resolve_mission(options.mission)},
                           {"world", options.world},
                           {"body", robot::resolve_body(options.body)},
                           {"faults", options.faults},
                           {"seed", options.seed}};
    if (options.oracle_map) head["oracle_map"] = true;
    for (const auto& f : robot.senses()) head["senses"].push_back(detail::frame_json(f));
    return head;
  }

  void open_log() {
    log.open(options.log_path, std::ios::binary);
    if (!log) throw InputError(Diagnostic{options.log_path, {}, "io", "cannot write the log", {}});
    log << header_json().dump() << '\n' << std::flush;
  }

  // The last cycle as its log line, built only when asked for (a batch never asks).
  std::string state_json() const {
    const auto& sup = *supervisor;
    nlohmann::json line;
    line["cycle"] = sup.cycles();
    line["time_s"] = robot.time_s();
    line["place"] = sup.net().place(state_place).id;
    if (truth) line["true_pose"] = {body.pose().x, body.pose().y, body.pose().heading};
    line["believed_pose"] = {ctx.x, ctx.y, ctx.heading};
    if (ctx.map) {
      const auto e = ctx.map->pose();
      line["map"] = {{"pose", {e.x, e.y, e.heading}},
                     {"spread", {e.spread_m, e.spread_rad}},
                     {"updates", ctx.map->updates()}};
    }
    line["senses"] = nlohmann::json::array();
    for (const auto& f : robot.senses()) line["senses"].push_back(detail::frame_json(f));
    for (std::size_t v = 0; v < kVarNames.size(); ++v)
      line["variables"][kVarNames[v]] = vars.value[v];
    for (std::size_t p = 0; p < sup.marking().size(); ++p) {
      if (sup.marking()[p] > 0) line["marking"][sup.net().place(p).id] = sup.marking()[p];
    }
    line["fired"] = sup.fired().size() > state_fired_before
                        ? nlohmann::json(sup.net().transition(sup.fired().back()).id)
                        : nlohmann::json();
    line["fis"] = {{"inputs", {vars[Var::kFront], vars[Var::kLeft], vars[Var::kRight]}},
                   {"activation", ctx.pending.activation},
                   {"action", navigation::action_name(ctx.pending.action)},
                   {"walk_cm", ctx.pending.walk_cm}};
    const auto& evaluator = models.navigator.fis();
    for (std::size_t b = 0; b < evaluator.engine().rule_blocks.size(); ++b) {
      for (std::size_t k = 0; k < evaluator.engine().rule_blocks[b].rules.size(); ++k)
        line["fis"]["rules"].push_back(evaluator.rule_activation(b, k));
    }
    for (const auto& [name, value] : robot.link_statistics()) line["link"][name] = value;
    line["commands"] = nlohmann::json::array();
    for (std::size_t k = 0; k < robot.commands().size(); ++k)
      line["commands"].push_back(detail::command_json(robot.commands()[k], robot.outcomes()[k]));
    return line.dump();
  }

  bool step() {
    if (ended) return false;
    state_fired_before = supervisor->fired().size();
    state_place = supervisor->current_place();
    robot.commands().clear();
    robot.outcomes().clear();
    robot.senses().clear();
    ended = !supervisor->cycle();
    result.trajectory.push_back({where(), supervisor->net().place(state_place).id});
    if (log.is_open()) log << state_json() << '\n' << std::flush;
    return !ended;
  }

  RunResult summary() const {
    RunResult r = result;
    r.success = ctx.success;
    r.outcome = ctx.finished ? ctx.finished : (ended ? "timeout" : "running");
    r.motions = ctx.stats.motions;
    // The body's own count where there is one: a status the link lost hides a bump or a fall
    // from the supervisor, not from the result.
    r.collisions = truth ? truth->collisions() : ctx.stats.bumps;
    r.falls = truth ? truth->falls() : ctx.stats.falls;
    r.cycles = supervisor->cycles();
    r.loops_broken = ctx.loops_broken;
    r.sim_time_s = robot.time_s();
    if (truth) {
      // The true pose in the start's frame (the supervisor's).
      const auto& s = setup.world.start();
      const double dx = body.pose().x - s.x, dy = body.pose().y - s.y;
      const double tx = dx * std::cos(s.heading) + dy * std::sin(s.heading);
      const double ty = -dx * std::sin(s.heading) + dy * std::cos(s.heading);
      const double ex = ctx.map ? ctx.map->pose().x : ctx.x;
      const double ey = ctx.map ? ctx.map->pose().y : ctx.y;
      r.pose_error_m = std::hypot(tx - ex, ty - ey);
    }
    r.link = robot.link_statistics();
    for (const auto t : supervisor->fired()) r.fired.push_back(supervisor->net().transition(t).id);
    if (ctx.map && options.map_picture) draw_map(r);
    return r;
  }

  // The map's cells and the plan to the best goal as the trajectory SVG draws them.
  void draw_map(RunResult& r) const {
    const auto& g = ctx.map->grid();
    auto& planner = ctx.map->planner();
    const auto pose = ctx.map->pose();
    planner.plan_from(pose.x, pose.y);
    const auto& s = setup.world.start();
    const auto inside = [&](world::Vec2 p) {
      return p.x >= 0 && p.y >= 0 && p.x <= setup.world.width() && p.y <= setup.world.height();
    };
    for (int k = 0; k < static_cast<int>(g.cells()); ++k) {
      if (!g.known(k)) continue;
      const auto at = in_world(s, g.x_of(g.column(k)), g.y_of(g.row(k)));
      if (!inside(at)) continue;
      const char* color = g.occupied(k)        ? "#5d4037"
                          : planner.is_goal(k) ? "#ffb74d"
                          : g.looked(k)        ? "#dcedc8"
                                               : "#fff9c4";
      r.map_cells.push_back({at, g.cell_m(), s.heading, color});
    }
    const int goal = planner.best_goal().cell;
    for (int c = goal; c >= 0; c = planner.parent(c))
      r.last_plan.push_back(in_world(s, g.x_of(g.column(c)), g.y_of(g.row(c))));
  }

  RunOptions options;
  MissionModels models;
  SimulationSetup setup;
  RunResult result;  // what the recording robot collects: path length, marks, trajectory
  robot::Body body;
  SimulatedRobot simulated;
  std::unique_ptr<Rc100Channel> rc100;  // the fault profile's simulated link, when it has one
  const robot::Body* truth;
  RecordingRobot robot;
  Variables vars;
  Context ctx;
  std::unique_ptr<Supervisor> supervisor;
  std::ofstream log;
  // The last cycle: the place whose activity ran and how many transitions had fired before it.
  std::size_t state_place = 0;
  std::size_t state_fired_before = 0;
  bool ended = false;
};

MissionRun::MissionRun(const RunOptions& options) : impl_(std::make_unique<Impl>(options)) {}
MissionRun::~MissionRun() = default;
bool MissionRun::step() {
  return impl_->step();
}
bool MissionRun::finished() const {
  return impl_->ended;
}
RunResult MissionRun::result() const {
  return impl_->summary();
}
double MissionRun::time_s() const {
  return impl_->robot.time_s();
}
const Supervisor& MissionRun::supervisor() const {
  return *impl_->supervisor;
}
const world::World& MissionRun::world() const {
  return impl_->setup.world;
}
const std::map<std::string, PlaceStyle>& MissionRun::place_styles() const {
  return impl_->result.place_styles;
}
const fuzzy::Engine& MissionRun::fis() const {
  return impl_->models.navigator.fis().engine();
}
std::string MissionRun::state_json() const {
  return impl_->state_json();
}

std::string MissionRun::map_json() const {
  const auto& ctx = impl_->ctx;
  if (!ctx.map) return "null";
  const auto& g = ctx.map->grid();
  const auto box = g.touched();
  nlohmann::json j;
  const auto& start = impl_->setup.world.start();
  j["cell_m"] = g.cell_m();
  // The map's frame is the robot's at the start: its origin and heading in the world.
  j["frame"] = {start.x, start.y, start.heading};
  std::string cells;
  if (box.lo_i <= box.hi_i && box.lo_j <= box.hi_j) {
    // The box's lower-left corner in the map's frame.
    j["corner"] = {g.x_of(box.lo_i) - g.cell_m() / 2, g.y_of(box.lo_j) - g.cell_m() / 2};
    j["columns"] = box.hi_i - box.lo_i + 1;
    j["rows"] = box.hi_j - box.lo_j + 1;
    cells.reserve(static_cast<std::size_t>(j["columns"].get<int>() * j["rows"].get<int>()));
    for (int r = box.lo_j; r <= box.hi_j; ++r) {
      for (int c = box.lo_i; c <= box.hi_i; ++c) {
        const int k = g.at(c, r);
        cells += g.occupied(k) ? '#' : !g.free(k) ? '?' : g.looked(k) ? ',' : '.';
      }
    }
  } else {
    j["corner"] = {0.0, 0.0};
    j["columns"] = 0;
    j["rows"] = 0;
  }
  j["cells"] = cells;
  // The exploration goals and the path to the one pursued, as the last plan left them (read
  // only: planning here would change the run).
  const auto& planner = ctx.map->planner();
  j["goals"] = nlohmann::json::array();
  for (int r = box.lo_j; r <= box.hi_j; ++r)
    for (int c = box.lo_i; c <= box.hi_i; ++c)
      if (planner.start() >= 0 && planner.is_goal(g.at(c, r)))
        j["goals"].push_back({c - box.lo_i, r - box.lo_j});
  j["plan"] = nlohmann::json::array();
  if (ctx.map_goal >= 0 && planner.reachable(ctx.map_goal))
    for (int c = ctx.map_goal; c >= 0; c = planner.parent(c))
      j["plan"].push_back({g.x_of(g.column(c)), g.y_of(g.row(c))});
  return j.dump();
}

bool MissionRun::fire(const std::string& transition_id) {
  const auto& net = impl_->supervisor->net();
  for (std::uint32_t t = 0; t < net.transition_count(); ++t) {
    if (net.transition(t).id != transition_id) continue;
    const std::size_t fired_before = impl_->supervisor->fired().size();
    if (!impl_->supervisor->fire_by_hand(t)) return false;
    // The state shows the new marking and the transition fired (the same cycle).
    impl_->state_place = impl_->supervisor->current_place();
    impl_->state_fired_before = fired_before;
    return true;
  }
  throw UsageError(transition_id, "the net has no such transition");
}

void MissionRun::inject_fault(const std::string& fault) {
  if (!impl_->truth)
    throw UsageError(fault, "a fault cannot be injected over a link: the body is the robot's");
  if (fault != "fall") throw UsageError(fault, "unknown fault (the simulator has: fall)");
  impl_->body.fall_over();
}

RunResult run_mission(const RunOptions& o) {
  MissionRun run(o);
  while (run.step()) {
  }
  return run.result();
}

std::string run_json(const RunResult& r) {
  nlohmann::ordered_json j;
  j["mission"] = r.mission;
  j["world"] = r.world;
  j["seed"] = r.seed;
  j["success"] = r.success;
  j["outcome"] = r.outcome;
  j["motions"] = r.motions;
  j["sim_time_s"] = std::round(r.sim_time_s * 10) / 10;
  j["collisions"] = r.collisions;
  j["falls"] = r.falls;
  j["path_m"] = std::round(r.path_m * 100) / 100;
  j["cycles"] = r.cycles;
  j["loops_broken"] = r.loops_broken;
  if (r.pose_error_m >= 0) j["pose_error_m"] = std::round(r.pose_error_m * 1000) / 1000;
  j["fired"] = r.fired;
  for (const auto& [name, value] : r.link) j["link"][name] = value;
  return j.dump();
}

std::string run_svg(const RunResult& r, const world::World& w) {
  // Consecutive points of one place form one polyline, in the place's colour.
  std::vector<world::SvgPath> paths;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
    const auto& a = r.trajectory[i - 1];
    const auto& b = r.trajectory[i];
    if (a.at.x == b.at.x && a.at.y == b.at.y) continue;
    const auto it = r.place_styles.find(b.place);
    const bool styled = it != r.place_styles.end() && !it->second.color.empty();
    const std::string color = styled ? it->second.color : "#7f7f7f";
    const std::string label = it != r.place_styles.end() ? it->second.label : b.place;
    if (!paths.empty() && paths.back().color == color && paths.back().points.back().x == a.at.x &&
        paths.back().points.back().y == a.at.y) {
      paths.back().points.push_back(b.at);
    } else {
      paths.push_back({{a.at, b.at}, color, label});
    }
  }
  if (r.last_plan.size() >= 2) paths.push_back({r.last_plan, "#6a1b9a", "last plan (map)"});
  auto marks = r.marks;
  if (!r.trajectory.empty()) marks.push_back({r.trajectory.back().at, "end", "#000000", "end"});
  return world::world_svg(
      w, paths, marks,
      r.mission + " mission in " + r.world + ", seed " + std::to_string(r.seed) + ": " + r.outcome,
      r.map_cells);
}

}  // namespace pfnav::supervisor
