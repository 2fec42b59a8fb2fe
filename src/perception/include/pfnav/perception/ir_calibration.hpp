#pragma once
// Raw IR ADC counts to centimetres, by a calibration table (models/ir-calibration.csv: rows of
// cm and the count measured there), interpolated linearly. The curve is monotonic between its
// ends (15 and 150 cm); counts past either end clamp to it. The fold-back (a very close object
// reads like a far one) cannot be undone from one reading: that is the robot's problem too.

#include <cstdint>
#include <string>
#include <vector>

namespace pfnav::perception {

struct IrRange {
  double cm;      // clamped to the table's span
  bool in_range;  // within the paper's valid 20-130 cm
};

class IrCalibration {
 public:
  // Rows of (cm, counts); counts must fall as cm grows. InputError otherwise.
  IrCalibration(std::vector<std::pair<double, double>> cm_to_counts, const std::string& source);
  IrRange range(std::uint16_t counts) const;
  const std::vector<std::pair<double, double>>& table() const { return table_; }

  static constexpr double kMinValidCm = 20, kMaxValidCm = 130;

 private:
  std::vector<std::pair<double, double>> table_;  // cm ascending, counts descending
  std::string source_;
};

// Reads a "cm,adc" CSV ('#' comments); InputError naming the file and line.
IrCalibration read_ir_calibration(const std::string& path);

}  // namespace pfnav::perception
