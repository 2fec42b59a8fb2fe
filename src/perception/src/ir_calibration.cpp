#include "pfnav/perception/ir_calibration.hpp"

#include <algorithm>
#include <sstream>

#include "csv.hpp"
#include "pfnav/common/diagnostic.hpp"

namespace pfnav::perception {

IrCalibration::IrCalibration(std::vector<std::pair<double, double>> rows, const std::string& source)
    : table_(std::move(rows)), source_(source) {
  std::sort(table_.begin(), table_.end());
  if (table_.size() < 2)
    throw InputError(
        Diagnostic{source, {}, "ir", "a calibration table needs two rows or more", {}});
  for (std::size_t i = 1; i < table_.size(); ++i) {
    if (!(table_[i].second < table_[i - 1].second) || table_[i].first == table_[i - 1].first)
      throw InputError(Diagnostic{
          source,
          {},
          "ir",
          "counts must fall as the distance grows (at " + std::to_string(table_[i].first) + " cm)",
          {}});
  }
}

IrRange IrCalibration::range(std::uint16_t counts) const {
  const double c = counts;
  double cm;
  if (c >= table_.front().second) {
    cm = table_.front().first;
  } else if (c <= table_.back().second) {
    cm = table_.back().first;
  } else {
    // counts descend: find the first row whose count is <= c
    std::size_t i = 1;
    while (table_[i].second > c) ++i;
    const auto& [d0, c0] = table_[i - 1];
    const auto& [d1, c1] = table_[i];
    cm = d0 + (c - c0) * (d1 - d0) / (c1 - c0);
  }
  return {cm, cm >= kMinValidCm && cm <= kMaxValidCm};
}

IrCalibration read_ir_calibration(const std::string& path) {
  return IrCalibration(detail::read_pairs(path, "ir", "cm", "adc"), path);
}

}  // namespace pfnav::perception
