#pragma once
// What the robot senses, as it reports it: the IR sensors' ADC counts, the camera's colour
// regions (the HaViMo2's report), the pan angle and the gyro's "fallen". No units are applied
// here: perception turns counts into centimetres, regions into bearings.

#include <array>
#include <cstdint>

namespace pfnav::robot {

struct Region {
  std::uint8_t color = 0;  // 1 = the target's colour
  std::uint16_t pixels = 0;
  double cx = 0, cy = 0;  // centroid, pixels from the top-left corner
  std::uint8_t min_x = 0, max_x = 0, min_y = 0, max_y = 0;
};

struct CameraFrame {
  int count = 0;
  std::array<Region, 15> regions{};  // the HaViMo2 reports at most 15
};

struct SensorFrame {
  double time_s = 0;
  std::array<std::uint16_t, 3> ir_adc{};  // front, left, right
  double pan_deg = 0;
  bool fallen = false;  // the robot's gyro says it lies on the floor
  CameraFrame camera;
};

}  // namespace pfnav::robot
