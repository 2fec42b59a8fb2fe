#include "pfnav/supervisor/context.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pfnav/perception/vision.hpp"

namespace pfnav::supervisor {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRememberBelowCm = 90;

std::size_t loop_cell(double x, double y) {
  const auto cell = [](double v) {
    const int c = static_cast<int>(std::floor(v / LoopDetector::kCell)) + LoopDetector::kSide / 2;
    return std::clamp(c, 0, LoopDetector::kSide - 1);
  };
  return static_cast<std::size_t>(cell(y) * LoopDetector::kSide + cell(x));
}
}  // namespace

int LoopDetector::visits(double x, double y) const {
  return counts_[loop_cell(x, y)];
}

bool LoopDetector::visit(double x, double y, int limit) {
  auto& n = counts_[loop_cell(x, y)];
  if (++n < limit) return false;
  n = 0;
  return true;
}

void Context::set_body(const robot::BodyParams& body) {
  radius_m = body.footprint_radius_m;
  step_m = body.motion.step_m;
  ir_offset_m = body.ir.mount_offset_m;
  ir_deg = {body.ir.front_deg, body.ir.left_deg, body.ir.right_deg};
  edge_cm = 100 * (radius_m - ir_offset_m);
  knock_reach_cm = 100 * body.motion.knock_reach_m;
  noise = {body.noise.step_sigma, body.noise.drift_sigma_m, body.noise.heading_sigma_deg,
           body.noise.heading_bias_sigma_deg, body.noise.turn_sigma};
  half_fov_rad = body.camera.fov_deg / 2 * kDeg;
}

navigation::WallFollower& Context::navigator() const {
  if (!wall_follower_)
    throw std::logic_error(
        "no FIS wall follower: this program built its Context without one (mission: "
        "`navigator: map`, or give the Context the FIS)");
  return *wall_follower_;
}

void Context::set_mission(const MissionFile& mission, std::uint64_t seed) {
  memory = navigation::ObstacleMemory(mission.obstacle_memory_motions);
  memory_margin_m = mission.obstacle_memory_margin_cm / 100;
  memory_edges = mission.obstacle_memory_edges;
  walk_in_steps = mission.walk_in_steps;
  loops_to_least_visited = mission.loops_to_least_visited;
  turn_piece_deg = mission.turn_piece_deg;
  if (wall_follower_) wall_follower_->set_last_turn_rule(mission.last_turn_rule);
  map.reset();
  navigate_by_map = mission.navigate_by_map;
  if (!mission.map.enabled) return;
  mapping::MapSpec spec;
  spec.grid = {mission.map.cell_cm / 100, mission.map.extent_m};
  spec.particles = mission.map.particles;
  spec.particle_maps = mission.map.particle_maps;
  spec.ranger.blind_m = radius_m - ir_offset_m;
  // The lethal band: the body's radius, the sideways error of a long walk (±4 cm) and a little.
  spec.cost.lethal_m = radius_m + 0.05;
  spec.cost.inflate_m = radius_m + 0.30;
  spec.cost.inflation_cost = 8;
  spec.cost.view_reach_m = spec.ranger.max_m;  // a goal is worth what the beams will see there
  map = std::make_unique<mapping::Mapper>(spec, noise, seed ^ 0x6d6170u);
  map->start(radius_m);
}

void Context::perceive(const robot::SensorFrame& f) {
  vars[Var::kTime] = f.time_s;
  constexpr std::array<Var, 3> kBeams{Var::kFront, Var::kLeft, Var::kRight};
  for (std::size_t i = 0; i < 3; ++i) {
    const double cm = ir.range(f.ir_adc[i]).cm;
    vars[kBeams[i]] = cm;
    if (f.fallen) continue;
    const double angle = odometry.heading + ir_deg[i] * kDeg;
    const double cos_a = std::cos(angle), sin_a = std::sin(angle);
    const navigation::BeamReading reading{odometry.x + ir_offset_m * cos_a,
                                          odometry.y + ir_offset_m * sin_a, angle, cm / 100};
    // Far readings are too noisy to place an obstacle; they never limit a walk anyway.
    if (cm < kRememberBelowCm) {
      const double along = ir_offset_m + cm / 100;
      memory.record(odometry.x + along * cos_a, odometry.y + along * sin_a, stats.motions);
    }
    if (memory_edges && last_readings_valid) {
      const auto edge = navigation::edge_points(last_readings[i], reading);
      for (int k = 0; k < edge.count; ++k) {
        const auto& p = edge.points[static_cast<std::size_t>(k)];
        memory.record(p.x, p.y, stats.motions);
      }
    }
    last_readings[i] = reading;
  }
  last_readings_valid = !f.fallen;
  if (map && !f.fallen) {
    std::array<mapping::Beam, 3> beams{};
    for (std::size_t i = 0; i < 3; ++i)
      beams[i] = {ir_deg[i] * kDeg, ir_offset_m, vars[kBeams[i]] / 100};
    map->sensed(beams);
  }
  vars[Var::kFallen] = f.fallen ? 1.0 : 0.0;
  vars[Var::kLinkOk] = robot.link_ok() ? 1.0 : 0.0;
  pan_deg = f.pan_deg;
  const robot::Region* best = nullptr;
  for (int i = 0; i < f.camera.count; ++i) {
    const auto& r = f.camera.regions[static_cast<std::size_t>(i)];
    if (r.color == 1 && (!best || r.pixels > best->pixels)) best = &r;
  }
  const auto t = best ? perception::perceive_target(best->pixels, best->cx, f.pan_deg * kDeg,
                                                    focal_px, camera.width)
                      : perception::TargetPercept{};
  vars[Var::kTargetVisible] = t.visible ? 1.0 : 0.0;
  vars[Var::kTargetPixels] = t.pixels;
  if (t.visible) {
    target_seen = true;
    target_bearing_deg = t.bearing_rad / kDeg;
    target_distance_cm = t.distance_cm;
    const double at = heading + t.bearing_rad, along = t.distance_cm / 100;
    target_x = x + along * std::cos(at);
    target_y = y + along * std::sin(at);
    vars[Var::kTargetBearing] = target_bearing_deg;
    vars[Var::kTargetDistance] = target_distance_cm;
  }
  if (map && !f.fallen)
    map->viewed(f.pan_deg * kDeg, half_fov_rad, t.visible, t.bearing_rad, t.distance_cm / 100);
}

robot::Outcome Context::command(const robot::Command& c) {
  const bool turn = c.motion == robot::Motion::kTurnLeft || c.motion == robot::Motion::kTurnRight;
  const double angle = std::fabs(c.angle_deg);
  if (!turn || angle <= turn_piece_deg) return execute(c, true);
  // A turn is several turn-page loops (notes: 10-30° each) with the IR streaming in between:
  // sensing after each piece lets the front beam sweep the sector (into the obstacle memory).
  const int pieces = static_cast<int>(std::ceil(angle / turn_piece_deg - 1e-6));  // 20.0000001°: 2
  robot::Outcome total;
  for (int k = 0; k < pieces; ++k) {
    const auto o = execute({c.motion, angle / pieces}, k == 0);
    total.add(o);
    if (o.fell || o.refused) break;
  }
  return total;
}

robot::Outcome Context::execute(const robot::Command& c, bool counts_as_motion) {
  const auto o = robot.execute(c);
  if (counts_as_motion && !o.refused && c.motion != robot::Motion::kPanCamera) ++stats.motions;
  if (o.fell) ++stats.falls;
  if (map && !o.refused) {
    if (c.motion == robot::Motion::kTurnLeft)
      map->turned(std::fabs(c.angle_deg) * kDeg);
    else if (c.motion == robot::Motion::kTurnRight)
      map->turned(-std::fabs(c.angle_deg) * kDeg);
    else if (c.motion == robot::Motion::kTurnAround)
      map->turned(std::numbers::pi);
    else if (o.steps > 0)
      map->walked(o.moved_m, o.steps);
    else if (o.moved_m > 0)  // a link that reports no steps (RC-100): nominal, unmeasured
      map->walked(o.moved_m, std::max(1, static_cast<int>(std::lround(o.moved_m / step_m))), false);
    if (o.bumped) map->bumped();
    if (c.motion == robot::Motion::kGetUp && o.duration_s > 0) map->fell();
  }
  // Dead reckoning: what was asked for, not what happened.
  double turned = 0;
  switch (c.motion) {
    case robot::Motion::kTurnLeft:
      turned = std::fabs(c.angle_deg) * kDeg;
      break;
    case robot::Motion::kTurnRight:
      turned = -std::fabs(c.angle_deg) * kDeg;
      break;
    case robot::Motion::kTurnAround:
      turned = std::numbers::pi;
      break;
    default:
      if (o.moved_m > 0) {  // the robot reports how far its steps went (odometry)
        x += o.moved_m * std::cos(heading);
        y += o.moved_m * std::sin(heading);
        odometry.x += o.moved_m * std::cos(odometry.heading);
        odometry.y += o.moved_m * std::sin(odometry.heading);
        unwalked_turn = 0;
        unwalked_changes = 0;
      }
  }
  heading += turned;
  odometry.heading += turned;
  if (o.bumped) {
    ++stats.bumps;
    // Something the beams missed touches the front half of the body: remember it there.
    for (const double deg : {0.0, 35.0, -35.0}) {
      const double at = odometry.heading + deg * kDeg, along = radius_m + 0.01;
      memory.record(odometry.x + along * std::cos(at), odometry.y + along * std::sin(at),
                    stats.motions);
    }
  }
  if (map && navigate_by_map) {
    const auto e = map->pose();
    x = e.x;
    y = e.y;
    heading = e.heading;
  }
  perceive(robot.sense());
  return o;
}

navigation::Pose2 Context::to_odometry(double heading_here) const {
  return {odometry.x, odometry.y, odometry.heading + (heading_here - heading)};
}

navigation::Disk Context::to_odometry(navigation::Disk d) const {
  const double turn = odometry.heading - heading, dx = d.x - x, dy = d.y - y;
  return {odometry.x + dx * std::cos(turn) - dy * std::sin(turn),
          odometry.y + dx * std::sin(turn) + dy * std::cos(turn), d.radius};
}

void Context::look() {
  perceive(robot.sense());
}

}  // namespace pfnav::supervisor
