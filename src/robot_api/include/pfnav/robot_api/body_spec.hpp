#pragma once
// What a PC knows of the robot's body, in SI units: its motions' nominal lengths and times, its
// noise (as the body file states it), the IR sensors' and the camera's geometry. The simulator
// (src/robot) reads them from a body file and simulates with them; the supervisor plans with
// them; a link computes its timeouts from them.

#include <string>

namespace pfnav::robot {

struct MotionTimes {
  double walk_short_m = 0.05, walk_medium_m = 0.15, walk_long_m = 0.30;
  double step_m = 0.04, step_s = 0.8;  // a walk is a whole number of steps of about this length
  double turn_deg_per_s = 30, turn_around_s = 6.0;
  double pan_deg_per_s = 180;
  double knock_down_s = 2.5, knock_reach_m = 0.06;
  double get_up_s = 7.0;
};

struct MotionNoise {
  double step_sigma = 0.15;             // step length × (1 + N(0, σ))
  double drift_sigma_m = 0.01;          // lateral, per step
  double heading_sigma_deg = 3.0;       // per step
  double heading_bias_sigma_deg = 1.5;  // per run: drawn once, added to every step
  double turn_sigma = 0.12;             // turn angle × (1 + N(0, σ))
  double slip_probability = 0.03;       // per step
  double slip_loss_min = 0.5, slip_loss_max = 1.0;
  double fall_per_step = 0.002;
  double fall_long_walk_factor = 2.0;   // on long walks
  double fall_after_turn_factor = 3.0;  // on the first step after a turn
  double fall_on_bump = 0.2;            // when a step bumps into something
  double get_up_heading_sigma_deg = 20;
};

struct IrParams {
  double mount_offset_m = -0.06;  // from the body's centre along the sensor's axis (behind: < 0)
  double front_deg = 0, left_deg = 90, right_deg = -90;
  int rays = 3;
  double spread_deg = 2;  // between neighbouring rays
  double noise = 0.015;   // relative σ of the output voltage
  double period_s = 0.038;
  int adc_bits = 10;
  double adc_vref = 3.3;
  double max_range_m = 3.0;
};

struct CameraParams {
  int width = 160, height = 120;
  double fov_deg = 74;        // horizontal; pixels are square
  double height_m = 0.18;     // lens above the floor
  double edge_loss_px = 0.5;  // lost by segmentation across a region's width and height
  double pan_limit_deg = 90;
  double segmentation_sigma = 0.08;  // pixel count × (1 + N(0, σ))
  double miss_probability = 0.02;    // per frame, at 130 cm (linear in distance)
  int min_pixels = 4;                // smaller regions are filtered out
  int columns = 9;                   // occlusion samples across the target
};

struct BodyParams {
  std::string name = "bioloid-premium";
  double footprint_radius_m = 0.10;
  MotionTimes motion;
  MotionNoise noise;
  IrParams ir;
  CameraParams camera;
};

}  // namespace pfnav::robot
