// Perception: the IR calibration table against the simulated sensor, counts back to cm; the
// target's bearing and distance; the eq. 1 fit on exact, simulated and bad samples.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <fstream>
#include <random>

#include "pfnav/perception/calibration.hpp"
#include "pfnav/perception/ir_calibration.hpp"
#include "pfnav/perception/vision.hpp"
#include "pfnav/robot/sensors.hpp"

namespace pfnav::perception {
namespace {

const std::string kTable = std::string(PFNAV_SOURCE_DIR) + "/models/ir-calibration.csv";

TEST(IrCalibration, TheShippedTableIsWhatTheSimulatedSensorReads) {
  const auto cal = read_ir_calibration(kTable);
  const auto p = robot::read_body_file(std::string(PFNAV_SOURCE_DIR) + "/models/bioloid.yaml").ir;
  robot::IrArray ir(p);
  for (const auto& [cm, counts] : cal.table())
    EXPECT_NEAR(counts, ir.counts(robot::sharp_voltage(cm / 100)), 1.0) << cm;
}

TEST(IrCalibration, CountsTurnBackIntoCentimetres) {
  const auto cal = read_ir_calibration(kTable);
  robot::IrArray ir(robot::IrParams{});
  for (double cm = 20; cm <= 130; cm += 2.5) {
    const auto r = cal.range(ir.counts(robot::sharp_voltage(cm / 100)));
    EXPECT_TRUE(r.in_range) << cm;
    // Interpolation and 10-bit quantisation: well under a centimetre near, ~1 cm far.
    EXPECT_NEAR(r.cm, cm, cm < 80 ? 0.6 : 1.6) << cm;
  }
  EXPECT_FALSE(cal.range(1000).in_range);  // nearer than 15 cm: clamps
  EXPECT_DOUBLE_EQ(cal.range(1000).cm, 15);
  EXPECT_DOUBLE_EQ(cal.range(0).cm, 150);
  EXPECT_FALSE(cal.range(0).in_range);
}

TEST(IrCalibration, ABadTableIsRefused) {
  const auto path = ::testing::TempDir() + "/ir_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(path) << "cm,adc\n20,700\n30,abc\n";
  try {
    read_ir_calibration(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:1: error: [ir] expected two numbers"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(IrCalibration({{20, 500}, {30, 600}}, "t"), InputError);  // counts rising
}

TEST(Vision, BearingAndDistanceOfARegion) {
  const double f = 80 / std::tan(37.0 * M_PI / 180);
  const auto centred = perceive_target(654, 80, 0.3, f, 160);
  EXPECT_TRUE(centred.visible);
  EXPECT_NEAR(centred.bearing_rad, 0.3, 1e-12);
  EXPECT_NEAR(centred.distance_cm, 50.0, 0.1);  // eq. 1 at 654 px
  const auto left = perceive_target(155, 80 - f * std::tan(0.2), 0.0, f, 160);
  EXPECT_NEAR(left.bearing_rad, 0.2, 1e-12);
  EXPECT_NEAR(left.distance_cm, 100.0, 0.3);
  EXPECT_FALSE(perceive_target(0, 80, 0, f, 160).visible);
}

TEST(Calibration, ExactSamplesGiveTheExactConstants) {
  std::vector<std::pair<double, double>> s;
  for (double p = 80; p < 4000; p *= 1.3) s.push_back({p, 905.5 * std::pow(p, -0.4162) - 10.96});
  const auto fit = fit_power_law(s);
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.a, 905.5, 1e-3);
  EXPECT_NEAR(fit.b, -0.4162, 1e-6);
  EXPECT_NEAR(fit.c, -10.96, 1e-4);
  EXPECT_LT(fit.rmse_cm, 1e-6);
}

// Fig. 2's procedure on the simulated (noisy) camera recovers the paper's constants within
// their noise: the fitted curve stays within a few cm of eq. 1 over 20-130 cm.
TEST(Calibration, SimulatedSamplesRecoverThePapersCurve) {
  const auto body = robot::read_body_file(std::string(PFNAV_SOURCE_DIR) + "/models/bioloid.yaml");
  const world::Target target{{3.8, 0.5}, 0.026, 0.29, "red"};
  const world::World bench("bench", 4.0, 1.0, {}, target, {0.5, 0.5, 0.0});
  robot::Camera camera(body.camera);
  for (std::uint64_t seed : {1, 2, 3}) {
    robot::Rng rng(seed);
    std::vector<std::pair<double, double>> samples;
    for (double d = 20; d <= 130; d += 10) {
      for (int k = 0; k < 20; ++k) {
        const auto f = camera.capture(bench, {3.8 - d / 100, 0.5, 0.0}, 0.0, true, &rng);
        if (f.count) samples.push_back({f.regions[0].pixels, d});
      }
    }
    const auto fit = fit_power_law(samples);
    EXPECT_TRUE(fit.converged);
    const PixelDistanceModel paper, ours{fit.a, fit.b, fit.c};
    for (double d = 20; d <= 130; d += 10) {
      const double p = std::pow((d + 10.96) / 905.5, 1 / -0.4162);  // the paper's pixels at d
      EXPECT_NEAR(ours.distance_cm(p), paper.distance_cm(p), 0.06 * d + 1.0) << seed << " " << d;
    }
    EXPECT_NEAR(fit.b, -0.4162, 0.05) << seed;
  }
}

TEST(Calibration, BadSamplesAreRefused) {
  EXPECT_THROW(fit_power_law({{100, 50}, {200, 40}}), InputError);
  EXPECT_THROW(fit_power_law({{100, 50}, {0, 40}, {300, 30}}), InputError);
  // Constant pixel counts cannot determine three constants: no "converged" paper constants.
  try {
    fit_power_law({{500, 20}, {500, 60}, {500, 100}, {500, 130}}, "flat.csv");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flat.csv: error: [calibrate] the samples have 1 "
                                         "different pixel count(s)"),
              std::string::npos)
        << e.what();
  }
  const auto path = ::testing::TempDir() + "/cal_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(path) << "distance_cm,pixels\n20,3300\n30\n";
  try {
    read_calibration_samples(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:1: error: [calibrate]"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pfnav::perception
