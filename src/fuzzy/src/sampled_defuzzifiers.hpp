#pragma once
// fuzzylite 6's integral defuzzifiers, which sample the aggregated output at the midpoints
// x_i = lo + (i + 0.5)·dx of `resolution` cells. Shared by the reference evaluator (which
// computes each sample's membership) and the compiled one (which reads precomputed tables).

#include "pfnav/fuzzy/operators.hpp"
#include "tolerant.hpp"

namespace pfnav::fuzzy::detail {

inline double sample_x(double lo, double dx, int i) {
  return lo + (i + 0.5) * dx;
}

// y(i, x): the aggregated membership at sample i.
template <class Membership>
double sampled_centroid(int resolution, double lo, double dx, Membership y) {
  double area = 0.0, xc = 0.0;
  for (int i = 0; i < resolution; ++i) {
    const double x = sample_x(lo, dx, i);
    const double v = y(i, x);
    xc += v * x;
    area += v;
  }
  return xc / area;
}

// y(x): the aggregated membership anywhere (the right side walks down from hi, so its
// samples are not exactly the midpoints of the left side's grid).
template <class Membership>
double sampled_bisector(int resolution, double lo, double hi, double dx, Membership y) {
  int counter = resolution, left = 0, right = 0;
  double left_area = 0, right_area = 0, x_left = lo, x_right = hi;
  while (counter-- > 0) {
    if (is_le(left_area, right_area)) {
      x_left = lo + (left + 0.5) * dx;
      left_area += y(x_left);
      ++left;
    } else {
      x_right = hi - (right + 0.5) * dx;
      right_area += y(x_right);
      ++right;
    }
  }
  return (left_area * x_right + right_area * x_left) / (left_area + right_area);
}

enum class Maximum { kSmallest, kMean, kLargest };

// The smallest, mean or largest x of the first plateau of maximum membership, with fuzzylite's
// tolerant comparisons. A run of `count` equal samples from x_first to x_last is one step, so
// that a piecewise-constant aggregate can be scanned a plateau at a time with the same result.
class MaximumScan {
 public:
  explicit MaximumScan(double lo, double hi) : x_smallest_(lo), x_largest_(hi) {}

  // Branch-free (the aggregate's shape is data): each case below is one branch of
  // fuzzylite's loop, as the reference evaluator wrote it.
  void run(Maximum kind, double y, double x_first, double x_last) {
    const bool gt = Tolerant::gt(y, ymax_);
    if (kind == Maximum::kSmallest) {
      x_smallest_ = pick(gt, x_first, x_smallest_);
      ymax_ = pick(gt, y, ymax_);
      return;
    }
    if (kind == Maximum::kLargest) {
      const bool ge = Tolerant::ge(y, ymax_);
      x_largest_ = pick(ge, x_last, x_largest_);
      ymax_ = pick(ge, y, ymax_);
      return;
    }
    const bool extend = !gt & same_plateau_ & Tolerant::eq(y, ymax_);
    const bool below = !gt & !extend & (y < ymax_);
    x_smallest_ = pick(gt, x_first, x_smallest_);
    x_largest_ = pick(gt | extend, x_last, x_largest_);
    ymax_ = pick(gt, y, ymax_);
    same_plateau_ = gt | (same_plateau_ & !below);
  }

  double result(Maximum kind) const {
    if (kind == Maximum::kSmallest) return x_smallest_;
    if (kind == Maximum::kLargest) return x_largest_;
    return 0.5 * (x_largest_ + x_smallest_);
  }

 private:
  double ymax_ = -1.0, x_smallest_, x_largest_;
  bool same_plateau_ = false;
};

template <class Membership>
double sampled_maximum(Maximum kind, int resolution, double lo, double hi, double dx,
                       Membership y) {
  MaximumScan scan(lo, hi);
  for (int i = 0; i < resolution; ++i) {
    const double x = sample_x(lo, dx, i);
    scan.run(kind, y(i, x), x, x);
  }
  return scan.result(kind);
}

}  // namespace pfnav::fuzzy::detail
