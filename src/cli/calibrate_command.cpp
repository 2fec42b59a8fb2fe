// pfnav calibrate: the vision calibration of Fig. 2 — the target at known distances, the pixel
// count at each, and the fit of d = a·p^b + c beside the paper's constants.

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/perception/calibration.hpp"
#include "pfnav/perception/vision.hpp"
#include "pfnav/robot/sensors.hpp"
#include "written_file.hpp"

namespace pfnav::cli {

namespace {

struct CalibrateOptions {
  std::string body = "bioloid", csv, svg;
  std::uint64_t seed = 1;
  int samples = 5;
  double from_cm = 20, to_cm = 130, step_cm = 10;
  bool json = false;
};

// The target straight ahead of the camera at each distance, `samples` frames each.
std::vector<std::pair<double, double>> simulate(const CalibrateOptions& o) {
  const auto body = robot::read_body_file(robot::resolve_body(o.body));
  const world::Target target{{3.8, 0.5}, 0.026, 0.29, "red"};
  const world::World bench("calibration bench", 4.0, 1.0, {}, target, {0.5, 0.5, 0.0});
  robot::Camera camera(body.camera);
  robot::Rng rng(o.seed);
  std::vector<std::pair<double, double>> out;
  for (double d = o.from_cm; d <= o.to_cm + 1e-9; d += o.step_cm) {
    const world::Pose pose{target.center.x - d / 100.0, target.center.y, 0.0};
    for (int k = 0; k < o.samples; ++k) {
      const auto frame = camera.capture(bench, pose, 0.0, true, &rng);
      if (frame.count > 0) out.push_back({frame.regions[0].pixels, d});
    }
  }
  return out;
}

std::string plot(const std::vector<std::pair<double, double>>& samples,
                 const perception::PowerFit& fit) {
  const double w = 640, h = 420, l = 60, r = 20, t = 30, b = 50;
  double pmax = 0;
  for (const auto& s : samples) pmax = std::max(pmax, s.first);
  pmax = std::max(pmax, 100.0) * 1.05;
  const double dmax = 150;
  const auto X = [&](double p) { return l + p / pmax * (w - l - r); };
  const auto Y = [&](double d) { return h - b - d / dmax * (h - t - b); };
  std::ostringstream o;
  o.precision(1);
  o << std::fixed << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\""
    << h << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << l << "\" y=\"18\" font-size=\"14\">distance (cm) against pixel count: "
    << "samples, fit, paper's eq. 1</text>\n"
    << "<line x1=\"" << l << "\" y1=\"" << h - b << "\" x2=\"" << w - r << "\" y2=\"" << h - b
    << "\" stroke=\"#333\"/><line x1=\"" << l << "\" y1=\"" << t << "\" x2=\"" << l << "\" y2=\""
    << h - b << "\" stroke=\"#333\"/>\n";
  for (int d = 0; d <= 150; d += 25)
    o << "<text x=\"" << l - 30 << "\" y=\"" << Y(d) + 4 << "\">" << d << "</text>\n";
  for (int k = 0; k <= 5; ++k) {
    const double p = pmax * k / 5;
    o << "<text x=\"" << X(p) - 12 << "\" y=\"" << h - b + 18 << "\">" << std::lround(p)
      << "</text>\n";
  }
  o << "<text x=\"" << (w / 2) << "\" y=\"" << h - 10 << "\">pixels</text>\n";
  const auto curve = [&](const perception::PixelDistanceModel& m, const char* color,
                         const char* dash) {
    o << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\" stroke-dasharray=\""
      << dash << "\" points=\"";
    for (int k = 1; k <= 200; ++k) {
      const double p = pmax * k / 200;
      const double d = m.distance_cm(p);
      if (d >= 0 && d <= dmax) o << X(p) << "," << Y(d) << " ";
    }
    o << "\"/>\n";
  };
  curve({}, "#999", "6,4");
  curve({fit.a, fit.b, fit.c}, "#d62728", "none");
  for (const auto& [p, d] : samples)
    o << "<circle cx=\"" << X(p) << "\" cy=\"" << Y(d) << "\" r=\"2.5\" fill=\"#1f77b4\"/>\n";
  o << "<text x=\"" << w - 250 << "\" y=\"" << t + 20 << "\" fill=\"#d62728\">fit: " << fit.a
    << "·p^" << std::setprecision(4) << fit.b << std::setprecision(1) << " " << fit.c
    << "</text>\n<text x=\"" << w - 250 << "\" y=\"" << t + 38
    << "\" fill=\"#777\">paper: 905.5·p^-0.4162 -10.96</text>\n</svg>\n";
  return o.str();
}

}  // namespace

void add_calibrate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Fit the pixel-count-to-distance law d = a*p^b + c (the paper's eq. 1, Fig. 2) on samples "
      "from the simulated camera, or from a CSV of real ones, beside the paper's constants.");
  cmd->add_option("--csv", o->csv, "real samples: rows of distance_cm,pixels (no simulation)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--body", o->body, "the body file or shipped body (its camera)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "random seed of the simulated samples")->capture_default_str();
  cmd->add_option("--samples", o->samples, "frames per distance")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--from", o->from_cm, "nearest distance, cm")->capture_default_str();
  cmd->add_option("--to", o->to_cm, "farthest distance, cm")->capture_default_str();
  cmd->add_option("--step", o->step_cm, "distance step, cm")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--svg", o->svg, "plot the samples, the fit and the paper's curve");
  cmd->add_flag("--json", o->json, "print the fit as JSON");
  cmd->callback([o, &exit_code] {
    const auto samples =
        o->csv.empty() ? simulate(*o) : perception::read_calibration_samples(o->csv);
    const auto fit = perception::fit_power_law(samples, o->csv.empty() ? "<simulation>" : o->csv);
    if (o->json) {
      std::printf(
          "{ \"samples\": %zu, \"source\": \"%s\", \"a\": %.4f, \"b\": %.6f, \"c\": %.4f, "
          "\"rmse_cm\": %.4f, \"max_error_cm\": %.4f, \"converged\": %s, "
          "\"paper\": { \"a\": 905.5, \"b\": -0.4162, \"c\": -10.96 } }\n",
          fit.samples, o->csv.empty() ? "simulation" : o->csv.c_str(), fit.a, fit.b, fit.c,
          fit.rmse_cm, fit.max_error_cm, fit.converged ? "true" : "false");
    } else {
      std::printf("d = a*p^b + c fitted on %zu samples (%s):\n", fit.samples,
                  o->csv.empty() ? "simulated camera" : o->csv.c_str());
      std::printf(
          "  a = %10.4f   (paper 905.5)\n  b = %10.6f   (paper -0.4162)\n"
          "  c = %10.4f   (paper -10.96)\n  RMS error %.2f cm, largest %.2f cm%s\n",
          fit.a, fit.b, fit.c, fit.rmse_cm, fit.max_error_cm,
          fit.converged ? "" : "  (the fit did not converge)");
    }
    if (!o->svg.empty()) {
      write_text_file(o->svg, plot(samples, fit));
      say_written(o->svg);
    }
    exit_code = fit.converged ? kExitOk : kExitIncomplete;
  });
}

}  // namespace pfnav::cli
