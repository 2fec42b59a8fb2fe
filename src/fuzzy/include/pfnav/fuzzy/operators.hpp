#pragma once
// Membership functions, norms and hedges with fuzzylite 6's exact formulas, including its
// comparisons with a tolerance of 1e-6 (`fl::Op::isEq`), so that results agree to the last
// digit on the boundaries of piecewise terms.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy {

inline constexpr double kTolerance = 1e-6;  // fuzzylite's default macheps

// fuzzylite's comparisons: equal within kTolerance (NaN equals NaN), strict ones exclude that.
inline bool is_eq(double a, double b) {
  return a == b || std::fabs(a - b) < kTolerance || (std::isnan(a) && std::isnan(b));
}
inline bool is_lt(double a, double b) {
  return !is_eq(a, b) && a < b;
}
inline bool is_le(double a, double b) {
  return is_eq(a, b) || a < b;
}
inline bool is_gt(double a, double b) {
  return !is_eq(a, b) && a > b;
}
inline bool is_ge(double a, double b) {
  return is_eq(a, b) || a > b;
}

// fuzzylite's Op::min and Op::max: a NaN operand is skipped (min(NaN, b) = b), which matters
// for NaN inputs and for hedges that leave [0, 1]. Written as selects so loops vectorise.
inline double fl_min(double a, double b) {
  return (a < b || b != b) ? a : b;
}
inline double fl_max(double a, double b) {
  return (a > b || b != b) ? a : b;
}

// Membership of x in a term that needs no engine state (not Linear or Function).
double membership(const Term& term, double x);
// The same over a term's parts, for compiled models that keep parameters in flat arrays.
double membership(TermKind kind, const double* parameters, std::size_t count, double height,
                  double x);

enum class Norm {
  kNone,
  kMinimum,
  kAlgebraicProduct,
  kBoundedDifference,
  kDrasticProduct,
  kEinsteinProduct,
  kHamacherProduct,
  kNilpotentMinimum,
  kMaximum,
  kAlgebraicSum,
  kBoundedSum,
  kDrasticSum,
  kEinsteinSum,
  kHamacherSum,
  kNilpotentMaximum,
  kNormalizedSum,
  kUnboundedSum
};
// "" is kNone; false for an unknown name.
bool norm_from_name(const std::string& name, Norm& norm);
bool is_tnorm(Norm n);
// Inline: a compiled model calls it with a norm known at compile time.
inline double apply_norm(Norm n, double a, double b) {
  switch (n) {
    case Norm::kNone:
      return std::numeric_limits<double>::quiet_NaN();
    case Norm::kMinimum:
      return fl_min(a, b);
    case Norm::kAlgebraicProduct:
      return a * b;
    case Norm::kBoundedDifference:
      return fl_max(0.0, a + b - 1.0);
    case Norm::kDrasticProduct:
      return is_eq(fl_max(a, b), 1.0) ? fl_min(a, b) : 0.0;
    case Norm::kEinsteinProduct:
      return (a * b) / (2.0 - (a + b - a * b));
    case Norm::kHamacherProduct:
      return is_eq(a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b);
    case Norm::kNilpotentMinimum:
      return is_gt(a + b, 1.0) ? fl_min(a, b) : 0.0;
    case Norm::kMaximum:
      return fl_max(a, b);
    case Norm::kAlgebraicSum:
      return a + b - (a * b);
    case Norm::kBoundedSum:
      return fl_min(1.0, a + b);
    case Norm::kDrasticSum:
      return is_eq(fl_min(a, b), 0.0) ? fl_max(a, b) : 1.0;
    case Norm::kEinsteinSum:
      return (a + b) / (1.0 + a * b);
    case Norm::kHamacherSum:
      return is_eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
    case Norm::kNilpotentMaximum:
      return is_lt(a + b, 1.0) ? fl_max(a, b) : 1.0;
    case Norm::kNormalizedSum:  // fuzzylite 6 divides by the sum, not by the larger degree
      return (a + b) / fl_max(1.0, a + b);
    case Norm::kUnboundedSum:
      return a + b;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

enum class Hedge { kNot, kExtremely, kSeldom, kSomewhat, kVery };
bool hedge_from_name(const std::string& name, Hedge& hedge);
double apply_hedge(Hedge h, double x);

// fuzzylite's Tsukamoto inverse of a monotonic term at activation degree w.
double tsukamoto(const Term& term, double w, double minimum, double maximum);

}  // namespace pfnav::fuzzy
