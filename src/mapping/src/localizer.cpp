#include "pfnav/mapping/localizer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pfnav/mapping/ray_model.hpp"

namespace pfnav::mapping {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
// The beam model: a reading this far (at 1 m: twice) from the expected range is 1σ off; a
// share of readings are noise whatever the map says; a reading into unknown space is about as
// likely as one 1σ off.
constexpr double kHitSigmaM = 0.04, kRandomShare = 0.1, kUnknownLikelihood = 0.6;
// What counts as the heaviest particle's mode.
constexpr double kModeRadiusM = 0.15, kModeRad = 15 * kDeg;
}  // namespace

Localizer::Localizer(int particles, MotionNoiseModel noise, std::uint64_t seed)
    : noise_(noise),
      rng_(seed),
      particles_(static_cast<std::size_t>(std::max(1, particles))),
      scratch_(particles_.size()),
      parents_(particles_.size()) {
  reset(0, 0, 0);
}

void Localizer::reset(double x, double y, double heading) {
  const double w = 1.0 / static_cast<double>(particles_.size());
  for (auto& p : particles_) p = {x, y, heading, gauss() * noise_.heading_bias_sigma_deg * kDeg, w};
}

void Localizer::walk(double moved_m, int steps, bool measured) {
  if (steps <= 0) return;
  const double n = steps;
  for (auto& p : particles_) {
    const double moved = measured ? moved_m : moved_m * (1 + gauss() * noise_.step_sigma);
    // The heading turns by the bias and a random walk each step; the walk goes along the mean
    // of its start and end headings, and drifts sideways.
    const double turn = n * p.bias + gauss() * noise_.heading_sigma_deg * kDeg * std::sqrt(n);
    const double mid = p.heading + turn / 2;
    const double drift = gauss() * noise_.drift_sigma_m * std::sqrt(n);
    p.x += moved * std::cos(mid) - drift * std::sin(mid);
    p.y += moved * std::sin(mid) + drift * std::cos(mid);
    p.heading += turn;
  }
}

void Localizer::turn(double angle) {
  for (auto& p : particles_) p.heading += angle * (1 + gauss() * noise_.turn_sigma);
}

void Localizer::scatter_heading(double sigma) {
  for (auto& p : particles_) p.heading += gauss() * sigma;
}

namespace {

// The beam model (Probabilistic Robotics §6.3) on the map as known so far: a reading near the
// expected range is likely, one far from it unlikely; a far reading where the map has a wall
// within range is unlikely; where the ray runs into unknown space, a reading beyond the known
// free part is neutral and one inside it unlikely.
double beam_likelihood(double expected, double reading, const RangerModel& m) {
  const bool far = reading >= m.max_m;
  const double sigma = kHitSigmaM * (1 + reading);  // the Sharp's error grows with range
  if (expected >= 0) {
    if (far) return expected >= m.max_m - 2 * kHitSigmaM ? 1.0 : 0.0;
    if (expected >= m.max_m) return 0.0;  // a hit where the map sees nothing within range
    const double d = (reading - expected) / sigma;
    return std::exp(-0.5 * d * d);
  }
  const double unknown_from = -expected;
  if (far || reading >= unknown_from - sigma) return kUnknownLikelihood;
  const double d = (unknown_from - reading) / sigma;
  return std::exp(-0.5 * d * d);
}

}  // namespace

template <class Klass>
bool Localizer::weigh_with(const OccupancyGrid& grid, const std::array<Beam, 3>& beams,
                           const RangerModel& model, Klass&& klass) {
  double total = 0;
  std::array<ray::Direction, 3> turn;
  for (std::size_t k = 0; k < beams.size(); ++k) turn[k] = ray::Direction::of(beams[k].angle);
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    auto& p = particles_[i];
    const auto of_this = [&](int cell) { return klass(static_cast<int>(i), cell); };
    const auto heading = ray::Direction::of(p.heading);
    double likelihood = 1;
    for (std::size_t k = 0; k < beams.size(); ++k) {
      const auto& b = beams[k];
      if (b.range_m < model.min_m) continue;  // no reading (or the fold-back, never here)
      const auto d = heading.turned(turn[k]);
      const double e = ray::expected_range(grid, p.x + b.offset_m * d.c, p.y + b.offset_m * d.s, d,
                                           model.max_m, of_this);
      const double reading = std::min(b.range_m, model.max_m);
      likelihood *= kRandomShare + (1 - kRandomShare) * beam_likelihood(e, reading, model);
    }
    p.weight *= likelihood;
    total += p.weight;
  }
  return normalise(total);
}

bool Localizer::weigh(const OccupancyGrid& grid, const std::array<Beam, 3>& beams,
                      const RangerModel& model) {
  return weigh_with(grid, beams, model, [&](int, int cell) {
    return grid.occupied(cell) ? 1 : (grid.free(cell) ? -1 : 0);
  });
}

bool Localizer::weigh(const ParticleMaps& maps, const OccupancyGrid& geometry,
                      const std::array<Beam, 3>& beams, const RangerModel& model) {
  return weigh_with(geometry, beams, model,
                    [&](int particle, int cell) { return maps.klass(particle, cell); });
}

bool Localizer::weigh_contact(const OccupancyGrid& grid, const Planner& planner, double radius_m) {
  constexpr double kContactSigmaM = 0.04, kContactNoise = 0.05;
  double total = 0;
  for (auto& p : particles_) {
    double nearest = 1e9;
    for (const double side : {0.0, 0.6, -0.6}) {  // the front half: ahead and ±35°
      const double a = p.heading + side, along = radius_m + grid.cell_m() / 2;
      const int k = grid.index(p.x + along * std::cos(a), p.y + along * std::sin(a));
      nearest = std::min(nearest, k < 0 ? 0.0 : planner.clearance(k));
    }
    const double d = nearest / kContactSigmaM;
    p.weight *= kContactNoise + (1 - kContactNoise) * std::exp(-0.5 * d * d);
    total += p.weight;
  }
  return normalise(total);
}

bool Localizer::normalise(double total) {
  if (!(total > 0)) {  // every particle impossible: start the weights again
    for (auto& p : particles_) p.weight = 1.0 / static_cast<double>(particles_.size());
    return false;
  }
  double squares = 0;
  for (auto& p : particles_) {
    p.weight /= total;
    squares += p.weight * p.weight;
  }
  if (1 / squares >= 0.5 * static_cast<double>(particles_.size())) return false;
  resample();
  return true;
}

void Localizer::resample() {
  // Low-variance resampling (Probabilistic Robotics, table 4.4).
  const double n = static_cast<double>(particles_.size());
  const double r = std::uniform_real_distribution<double>(0.0, 1.0 / n)(rng_);
  double c = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t m = 0; m < particles_.size(); ++m) {
    const double u = r + static_cast<double>(m) / n;
    while (u > c && i + 1 < particles_.size()) c += particles_[++i].weight;
    scratch_[m] = particles_[i];
    scratch_[m].weight = 1 / n;
    parents_[m] = static_cast<int>(i);
  }
  std::swap(particles_, scratch_);
}

Estimate Localizer::estimate() const {
  // The weighted mean of the particles near the heaviest one: the readings of three beams often
  // leave two mirror-image modes, and the mean of both is neither.
  const auto& top =
      *std::max_element(particles_.begin(), particles_.end(),
                        [](const auto& a, const auto& b) { return a.weight < b.weight; });
  const auto near = [&](const Particle& p) {
    return std::hypot(p.x - top.x, p.y - top.y) < kModeRadiusM &&
           std::fabs(std::remainder(p.heading - top.heading, 2 * std::numbers::pi)) < kModeRad;
  };
  Estimate e;
  e.particle = static_cast<int>(&top - particles_.data());
  double s = 0, c = 0, total = 0;
  for (const auto& p : particles_) {
    if (!near(p)) continue;
    total += p.weight;
    e.x += p.weight * p.x;
    e.y += p.weight * p.y;
    s += p.weight * std::sin(p.heading);
    c += p.weight * std::cos(p.heading);
  }
  e.x /= total;
  e.y /= total;
  e.heading = std::atan2(s, c);
  double spread = 0, turn = 0;
  for (const auto& p : particles_) {
    spread += p.weight * (std::pow(p.x - e.x, 2) + std::pow(p.y - e.y, 2));
    turn += p.weight * std::pow(std::remainder(p.heading - e.heading, 2 * std::numbers::pi), 2);
  }
  e.spread_m = std::sqrt(spread);
  e.spread_rad = std::sqrt(turn);
  return e;
}

}  // namespace pfnav::mapping
