#include "pfnav/perception/calibration.hpp"

#include <set>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/NonLinearOptimization>

#include "csv.hpp"
#include "pfnav/common/diagnostic.hpp"

namespace pfnav::perception {

namespace {

// Residuals r_i = a·p_i^b + c − d_i and their Jacobian, for Eigen's Levenberg–Marquardt.
struct Residuals {
  const std::vector<std::pair<double, double>>& samples;
  int inputs() const { return 3; }
  int values() const { return static_cast<int>(samples.size()); }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    for (int i = 0; i < values(); ++i) {
      const auto& [p, d] = samples[static_cast<std::size_t>(i)];
      r(i) = x(0) * std::pow(p, x(1)) + x(2) - d;
    }
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& j) const {
    for (int i = 0; i < values(); ++i) {
      const double p = samples[static_cast<std::size_t>(i)].first;
      const double pb = std::pow(p, x(1));
      j(i, 0) = pb;
      j(i, 1) = x(0) * pb * std::log(p);
      j(i, 2) = 1.0;
    }
    return 0;
  }
};

}  // namespace

PowerFit fit_power_law(const std::vector<std::pair<double, double>>& samples,
                       const std::string& source) {
  PowerFit fit;
  fit.samples = samples.size();
  if (samples.size() < 3)
    throw InputError(Diagnostic{source, {}, "calibrate", "the fit needs 3 samples or more", {}});
  std::set<double> pixel_counts;
  for (const auto& [p, d] : samples) {
    if (!std::isfinite(p) || !std::isfinite(d))
      throw InputError(Diagnostic{source, {}, "calibrate", "a sample is not a finite number", {}});
    pixel_counts.insert(p);
  }
  // a·p^b + c has three constants: samples at fewer pixel counts cannot tell them apart (all at
  // one count, any curve through that point fits, and the start — the paper's — "converges").
  if (pixel_counts.size() < 3)
    throw InputError(
        Diagnostic{source,
                   {},
                   "calibrate",
                   "the samples have " + std::to_string(pixel_counts.size()) +
                       " different pixel count(s): the fit needs 3 or more to determine a, b and c",
                   "measure at more distances"});
  for (const auto& [p, d] : samples) {
    if (!(p > 0))
      throw InputError(Diagnostic{
          source,
          {},
          "calibrate",
          "a sample has no pixels (the target was not seen at " + std::to_string(d) + " cm)",
          {}});
  }
  Residuals f{samples};
  Eigen::VectorXd x(3);
  x << 905.5, -0.4162, -10.96;  // the paper's constants as the starting point
  Eigen::LevenbergMarquardt<Residuals> lm(f);
  const auto status = lm.minimize(x);
  fit.converged = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                  status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall;
  fit.a = x(0);
  fit.b = x(1);
  fit.c = x(2);
  if (!x.allFinite()) fit.converged = false;
  double sum = 0;
  for (const auto& [p, d] : samples) {
    const double e = fit.a * std::pow(p, fit.b) + fit.c - d;
    sum += e * e;
    fit.max_error_cm = std::max(fit.max_error_cm, std::fabs(e));
  }
  fit.rmse_cm = std::sqrt(sum / static_cast<double>(samples.size()));
  return fit;
}

std::vector<std::pair<double, double>> read_calibration_samples(const std::string& path) {
  auto rows = detail::read_pairs(path, "calibrate", "distance", "pixels");
  for (auto& r : rows) std::swap(r.first, r.second);  // to (pixels, distance)
  return rows;
}

}  // namespace pfnav::perception
