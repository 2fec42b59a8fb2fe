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
      return std::min(a, b);
    case Norm::kAlgebraicProduct:
      return a * b;
    case Norm::kBoundedDifference:
      return std::max(0.0, a + b - 1.0);
    case Norm::kDrasticProduct:
      return is_eq(std::max(a, b), 1.0) ? std::min(a, b) : 0.0;
    case Norm::kEinsteinProduct:
      return (a * b) / (2.0 - (a + b - a * b));
    case Norm::kHamacherProduct:
      return (a + b != 0.0) ? (a * b) / (a + b - a * b) : 0.0;
    case Norm::kNilpotentMinimum:
      return is_gt(a + b, 1.0) ? std::min(a, b) : 0.0;
    case Norm::kMaximum:
      return std::max(a, b);
    case Norm::kAlgebraicSum:
      return a + b - (a * b);
    case Norm::kBoundedSum:
      return std::min(1.0, a + b);
    case Norm::kDrasticSum:
      return is_eq(std::min(a, b), 0.0) ? std::max(a, b) : 1.0;
    case Norm::kEinsteinSum:
      return (a + b) / (1.0 + a * b);
    case Norm::kHamacherSum:
      return (a * b != 1.0) ? (a + b - 2.0 * a * b) / (1.0 - a * b) : 1.0;
    case Norm::kNilpotentMaximum:
      return is_lt(a + b, 1.0) ? std::max(a, b) : 1.0;
    case Norm::kNormalizedSum:
      return (a + b) / std::max(1.0, std::max(a, b));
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
