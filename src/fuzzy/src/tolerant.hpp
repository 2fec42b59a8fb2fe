#pragma once
// fuzzylite's tolerant comparisons (operators.hpp) rewritten without short-circuits for an x
// that is not NaN, e.g. is_le(x, a) ⇔ x − a < tol or x = a, so that compiled code can select
// instead of branch. They also answer false for a NaN x, as the originals do.

#include <cmath>

#include "pfnav/fuzzy/operators.hpp"

namespace pfnav::fuzzy::detail {

struct Tolerant {
  static bool eq(double x, double a) { return (x == a) | (std::fabs(x - a) < kTolerance); }
  static bool lt(double x, double a) { return x - a <= -kTolerance; }
  static bool gt(double x, double a) { return x - a >= kTolerance; }
  static bool le(double x, double a) { return (x - a < kTolerance) | (x == a); }
  static bool ge(double x, double a) { return (x - a > -kTolerance) | (x == a); }
};

// A select, written so that the compiler can make it a blend in vector loops.
inline double pick(bool condition, double yes, double no) {
  return condition ? yes : no;
}

// std::max by value: std::max returns a reference, which makes compilers gather from memory
// in vector loops.
inline double max_of(double a, double b) {
  return a < b ? b : a;
}
inline double min_of(double a, double b) {
  return b < a ? b : a;
}

}  // namespace pfnav::fuzzy::detail
