#pragma once
// Membership functions, norms and hedges with fuzzylite 6's exact formulas, including its
// comparisons with a tolerance of 1e-6 (`fl::Op::isEq`), so that results agree to the last
// digit on the boundaries of piecewise terms.

#include <cmath>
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
double apply_norm(Norm n, double a, double b);

enum class Hedge { kNot, kExtremely, kSeldom, kSomewhat, kVery };
bool hedge_from_name(const std::string& name, Hedge& hedge);
double apply_hedge(Hedge h, double x);

// fuzzylite's Tsukamoto inverse of a monotonic term at activation degree w.
double tsukamoto(const Term& term, double w, double minimum, double maximum);

}  // namespace pfnav::fuzzy
