#pragma once
// The fit of Fig. 2: d = a·p^b + c over (pixel count, distance) samples, by Levenberg–Marquardt
// (Eigen), started from the paper's constants.

#include <string>
#include <utility>
#include <vector>

namespace pfnav::perception {

struct PowerFit {
  double a = 0, b = 0, c = 0;
  double rmse_cm = 0;  // of the fitted curve over the samples
  double max_error_cm = 0;
  std::size_t samples = 0;
  bool converged = false;
};

// samples: (pixels, distance cm); pixels must be positive. At least 3 samples.
// `source` names the samples in errors (the CSV file). InputError when they cannot determine the
// three constants: fewer than 3 samples, or fewer than 3 different pixel counts.
PowerFit fit_power_law(const std::vector<std::pair<double, double>>& samples,
                       const std::string& source = "<samples>");

// A CSV of "distance_cm,pixels" rows ('#' comments, an optional header); InputError naming the
// file and line.
std::vector<std::pair<double, double>> read_calibration_samples(const std::string& path);

}  // namespace pfnav::perception
