#pragma once
// Branch-free forms of the piecewise membership functions, for the compiled evaluator: every
// piece is computed and the right one selected, so that random inputs cost no mispredicted
// branches. Each piece is the same expression as in operators.cpp, so results are identical.
// x must not be NaN (the caller handles that); the comparisons are fuzzylite's tolerant ones
// rewritten for a non-NaN x, e.g. is_le(x, a) ⇔ x − a < tol or x = a.

#include <cmath>
#include <limits>
#include <type_traits>

#include "pfnav/fuzzy/operators.hpp"
#include "tolerant.hpp"

namespace pfnav::fuzzy::detail {

// Each kernel divides once: it picks the numerator and denominator of the piece x falls on
// first, which is the same quotient the reference computes on that piece. The height h
// enters where the reference has it (h·(x − a)/(b − a) for a triangle, h·min(1, q) for a
// trapezoid's rise), so the rounding is the same too.
inline double triangle_kernel(double a, double b, double c, double h, double x) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const bool rising = Tolerant::lt(x, b);
  const double q = h * pick(rising, x - a, c - x) / pick(rising, b - a, c - b);
  double v = pick(rising ? a == -kInf : c == kInf, h, q);
  v = pick(Tolerant::eq(x, b), h, v);
  const bool before = Tolerant::lt(x, a), after = Tolerant::gt(x, c);
  return pick(before | after, h * 0.0, v);
}

inline double trapezoid_kernel(double a, double b, double c, double d, double h, double x) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const bool rising = Tolerant::lt(x, b);
  const double q = pick(rising, x - a, h * (d - x)) / pick(rising, b - a, d - c);
  const double rise = a == -kInf ? h : h * std::min(1.0, q);
  const double fall = d == kInf ? h : q;
  double v = pick(Tolerant::lt(x, d), fall, d == kInf ? h : h * 0.0);
  v = pick(Tolerant::le(x, c), h, v);
  v = pick(rising, rise, v);
  const bool before = Tolerant::lt(x, a), after = Tolerant::gt(x, d);
  return pick(before | after, h * 0.0, v);
}

inline double s_shape_kernel(double start, double end, double x) {
  const bool first_half = Tolerant::le(x, 0.5 * (start + end));
  const double r = pick(first_half, x - start, x - end) / (end - start);
  double v = pick(Tolerant::lt(x, end), 1.0 - 2.0 * (r * r), 1.0);
  v = pick(first_half, 2.0 * (r * r), v);
  return pick(Tolerant::le(x, start), 0.0, v);
}

inline double z_shape_kernel(double start, double end, double x) {
  const bool first_half = Tolerant::le(x, 0.5 * (start + end));
  const double r = pick(first_half, x - start, x - end) / (end - start);
  double v = pick(Tolerant::lt(x, end), 2.0 * (r * r), 0.0);
  v = pick(first_half, 1.0 - 2.0 * (r * r), v);
  return pick(Tolerant::le(x, start), 1.0, v);
}

inline double ramp_kernel(double start, double end, double h, double x) {
  if (is_eq(start, end)) return h * 0.0;  // the parameters' tests are the same for every x
  if (is_lt(start, end)) {
    const double v = pick(Tolerant::ge(x, end), h, h * (x - start) / (end - start));
    return pick(Tolerant::le(x, start), h * 0.0, v);
  }
  const double v = pick(Tolerant::le(x, end), h, h * (start - x) / (start - end));
  return pick(Tolerant::ge(x, start), h * 0.0, v);
}

// Whether a kind has a kernel here.
inline bool has_shape_kernel(TermKind kind) {
  switch (kind) {
    case TermKind::kTriangle:
    case TermKind::kTrapezoid:
    case TermKind::kRectangle:
    case TermKind::kRamp:
    case TermKind::kSShape:
    case TermKind::kZShape:
    case TermKind::kPiShape:
      return true;
    default:
      return false;
  }
}

// Calls f with the kind as a compile-time constant (std::integral_constant), for a kind that
// has_shape_kernel(); a kind without one is taken as PiShape (callers check first).
template <class F>
void with_shape_kind(TermKind kind, F&& f) {
  const auto as = [&](auto k) { f(k); };
  switch (kind) {
    case TermKind::kTriangle:
      return as(std::integral_constant<TermKind, TermKind::kTriangle>{});
    case TermKind::kTrapezoid:
      return as(std::integral_constant<TermKind, TermKind::kTrapezoid>{});
    case TermKind::kRectangle:
      return as(std::integral_constant<TermKind, TermKind::kRectangle>{});
    case TermKind::kRamp:
      return as(std::integral_constant<TermKind, TermKind::kRamp>{});
    case TermKind::kSShape:
      return as(std::integral_constant<TermKind, TermKind::kSShape>{});
    case TermKind::kZShape:
      return as(std::integral_constant<TermKind, TermKind::kZShape>{});
    default:
      return as(std::integral_constant<TermKind, TermKind::kPiShape>{});
  }
}

// The membership of x in a term of a kind with a kernel, parameters p0..p3 (unused ones
// ignored), height h; NaN for a NaN x as in the reference.
template <TermKind Kind>
double shape_kernel(double p0, double p1, double p2, double p3, double h, double x) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double v;
  if constexpr (Kind == TermKind::kTriangle) {
    return pick(x != x, kNaN, triangle_kernel(p0, p1, p2, h, x));
  } else if constexpr (Kind == TermKind::kTrapezoid) {
    return pick(x != x, kNaN, trapezoid_kernel(p0, p1, p2, p3, h, x));
  } else if constexpr (Kind == TermKind::kRectangle) {
    const bool from_start = Tolerant::ge(x, p0), to_end = Tolerant::le(x, p1);
    v = pick(from_start & to_end, 1.0, 0.0);
  } else if constexpr (Kind == TermKind::kRamp) {
    return pick(x != x, kNaN, ramp_kernel(p0, p1, h, x));
  } else if constexpr (Kind == TermKind::kSShape) {
    v = s_shape_kernel(p0, p1, x);
  } else if constexpr (Kind == TermKind::kZShape) {
    v = z_shape_kernel(p0, p1, x);
  } else {
    static_assert(Kind == TermKind::kPiShape);
    // (h·s)·z, the reference's order of products.
    return pick(x != x, kNaN, h * s_shape_kernel(p0, p1, x) * z_shape_kernel(p2, p3, x));
  }
  return pick(x != x, kNaN, h * v);
}

}  // namespace pfnav::fuzzy::detail
