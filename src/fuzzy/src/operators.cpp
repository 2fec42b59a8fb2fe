#include "pfnav/fuzzy/operators.hpp"

#include "name_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pfnav::fuzzy {

namespace {

double scale(double x, double from_min, double from_max, double to_min, double to_max) {
  return (to_max - to_min) / (from_max - from_min) * (x - from_min) + to_min;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// The height multiplies the numerator before the division, as fuzzylite 6 writes
// `height * (x - a) / (b - a)`: the same rounding, so ties and thresholds fall the same way.
double triangle(const double* p, double h, double x) {
  const double a = p[0], b = p[1], c = p[2];
  if (is_lt(x, a) || is_gt(x, c)) return h * 0.0;
  if (is_eq(x, b)) return h * 1.0;
  if (is_lt(x, b)) return a == -kInf ? h * 1.0 : h * (x - a) / (b - a);
  return c == kInf ? h * 1.0 : h * (c - x) / (c - b);
}

double trapezoid(const double* p, double h, double x) {
  const double a = p[0], b = p[1], c = p[2], d = p[3];
  if (is_lt(x, a) || is_gt(x, d)) return h * 0.0;
  if (is_lt(x, b)) return a == -kInf ? h * 1.0 : h * std::min(1.0, (x - a) / (b - a));
  if (is_le(x, c)) return h * 1.0;
  if (is_lt(x, d)) return d == kInf ? h * 1.0 : h * (d - x) / (d - c);
  return d == kInf ? h * 1.0 : h * 0.0;
}

double ramp(const double* p, double h, double x) {
  const double start = p[0], end = p[1];
  if (is_eq(start, end)) return h * 0.0;
  if (is_lt(start, end)) {
    if (is_le(x, start)) return h * 0.0;
    if (is_ge(x, end)) return h * 1.0;
    return h * (x - start) / (end - start);
  }
  if (is_ge(x, start)) return h * 0.0;
  if (is_le(x, end)) return h * 1.0;
  return h * (start - x) / (start - end);
}

double square(double v) {
  return v * v;  // what std::pow(v, 2) compiles to, spelled out so that every path agrees
}

double s_shape(double start, double end, double x) {
  if (is_le(x, start)) return 0.0;
  if (is_le(x, 0.5 * (start + end))) return 2.0 * square((x - start) / (end - start));
  if (is_lt(x, end)) return 1.0 - 2.0 * square((x - end) / (end - start));
  return 1.0;
}

double z_shape(double start, double end, double x) {
  if (is_le(x, start)) return 1.0;
  if (is_le(x, 0.5 * (start + end))) return 1.0 - 2.0 * square((x - start) / (end - start));
  if (is_lt(x, end)) return 2.0 * square((x - end) / (end - start));
  return 0.0;
}

double concave(const double* p, double h, double x) {
  const double i = p[0], e = p[1];
  if (is_le(i, e)) return is_lt(x, e) ? h * (e - i) / (2.0 * e - i - x) : h * 1.0;
  return is_gt(x, e) ? h * (i - e) / (i - 2.0 * e + x) : h * 1.0;
}

double discrete(const double* xy, std::size_t count, double x) {
  const std::size_t n = count / 2;
  if (n == 1) return xy[1];
  if (is_le(x, xy[0])) return xy[1];
  if (is_ge(x, xy[2 * (n - 1)])) return xy[2 * n - 1];
  std::size_t upper = 0;
  while (upper < n && xy[2 * upper] <= x) ++upper;  // first with x_i > x
  const std::size_t lower = upper - 1;
  return scale(x, xy[2 * lower], xy[2 * upper], xy[2 * lower + 1], xy[2 * upper + 1]);
}

// fuzzylite keeps only the direction's sign relative to the start (+inf, -inf or undefined).
double binary(double start, double direction, double x) {
  if (direction > start) return is_ge(x, start) ? 1.0 : 0.0;
  if (direction < start) return is_le(x, start) ? 1.0 : 0.0;
  return 0.0;
}

double sigmoid(double inflection, double slope, double x) {
  return 1.0 / (1.0 + std::exp(-slope * (x - inflection)));
}

}  // namespace

double membership(const Term& t, double x) {
  return membership(t.kind, t.parameters.data(), t.parameters.size(), t.height, x);
}

double membership(TermKind kind, const double* p, std::size_t count, double h, double x) {
  if (std::isnan(x)) return std::numeric_limits<double>::quiet_NaN();
  switch (kind) {
    case TermKind::kTriangle:
      return triangle(p, h, x);
    case TermKind::kTrapezoid:
      return trapezoid(p, h, x);
    case TermKind::kRectangle:
      return h * ((is_ge(x, p[0]) && is_le(x, p[1])) ? 1.0 : 0.0);
    case TermKind::kRamp:
      return ramp(p, h, x);
    case TermKind::kGaussian:
      return h * std::exp((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1]));
    case TermKind::kGaussianProduct: {
      double a = 1.0, b = 1.0;
      if (is_lt(x, p[0])) a = std::exp((-(x - p[0]) * (x - p[0])) / (2.0 * p[1] * p[1]));
      if (is_gt(x, p[2])) b = std::exp((-(x - p[2]) * (x - p[2])) / (2.0 * p[3] * p[3]));
      return h * a * b;
    }
    case TermKind::kBell:
      return h * (1.0 / (1.0 + std::pow(std::fabs((x - p[0]) / p[1]), 2.0 * p[2])));
    case TermKind::kSigmoid:
      return h * 1.0 / (1.0 + std::exp(-p[1] * (x - p[0])));
    case TermKind::kSigmoidDifference:
      return h * std::fabs(sigmoid(p[0], p[1], x) - sigmoid(p[3], p[2], x));
    case TermKind::kSigmoidProduct:
      return h * 1.0 /
             ((1.0 + std::exp(-p[1] * (x - p[0]))) * (1.0 + std::exp(-p[2] * (x - p[3]))));
    case TermKind::kPiShape:
      return h * s_shape(p[0], p[1], x) * z_shape(p[2], p[3], x);
    case TermKind::kSShape:
      return h * s_shape(p[0], p[1], x);
    case TermKind::kZShape:
      return h * z_shape(p[0], p[1], x);
    case TermKind::kCosine: {
      if (is_lt(x, p[0] - 0.5 * p[1]) || is_gt(x, p[0] + 0.5 * p[1])) return 0.0;
      return h * (0.5 * (1.0 + std::cos(2.0 / p[1] * std::numbers::pi * (x - p[0]))));
    }
    case TermKind::kConcave:
      return concave(p, h, x);
    case TermKind::kSpike:
      return h * std::exp(-std::fabs(10.0 / p[1] * (x - p[0])));
    case TermKind::kBinary:
      return h * binary(p[0], p[1], x);
    case TermKind::kDiscrete:
      return h * discrete(p, count, x);
    case TermKind::kConstant:
      return p[0];
    case TermKind::kLinear:
    case TermKind::kFunction:
      break;  // need the engine's variables: see Evaluator
  }
  return std::numeric_limits<double>::quiet_NaN();
}

bool norm_from_name(const std::string& name, Norm& norm) {
  static const std::pair<const char*, Norm> kNames[] = {
      {"", Norm::kNone},
      {"Minimum", Norm::kMinimum},
      {"AlgebraicProduct", Norm::kAlgebraicProduct},
      {"BoundedDifference", Norm::kBoundedDifference},
      {"DrasticProduct", Norm::kDrasticProduct},
      {"EinsteinProduct", Norm::kEinsteinProduct},
      {"HamacherProduct", Norm::kHamacherProduct},
      {"NilpotentMinimum", Norm::kNilpotentMinimum},
      {"Maximum", Norm::kMaximum},
      {"AlgebraicSum", Norm::kAlgebraicSum},
      {"BoundedSum", Norm::kBoundedSum},
      {"DrasticSum", Norm::kDrasticSum},
      {"EinsteinSum", Norm::kEinsteinSum},
      {"HamacherSum", Norm::kHamacherSum},
      {"NilpotentMaximum", Norm::kNilpotentMaximum},
      {"NormalizedSum", Norm::kNormalizedSum},
      {"UnboundedSum", Norm::kUnboundedSum}};
  return detail::lookup_name(kNames, name, norm);
}

bool is_tnorm(Norm n) {
  return n >= Norm::kMinimum && n <= Norm::kNilpotentMinimum;
}

bool hedge_from_name(const std::string& name, Hedge& hedge) {
  if (name == "not")
    hedge = Hedge::kNot;
  else if (name == "extremely")
    hedge = Hedge::kExtremely;
  else if (name == "seldom")
    hedge = Hedge::kSeldom;
  else if (name == "somewhat")
    hedge = Hedge::kSomewhat;
  else if (name == "very")
    hedge = Hedge::kVery;
  else
    return false;
  return true;
}

double apply_hedge(Hedge h, double x) {
  switch (h) {
    case Hedge::kNot:
      return 1.0 - x;
    case Hedge::kExtremely:
      return is_le(x, 0.5) ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
    case Hedge::kSeldom:
      return is_le(x, 0.5) ? std::sqrt(0.5 * x) : 1.0 - std::sqrt(0.5 * (1.0 - x));
    case Hedge::kSomewhat:
      return std::sqrt(x);
    case Hedge::kVery:
      return x * x;
  }
  return x;
}

double tsukamoto(const Term& t, double w, double minimum, double maximum) {
  const double* p = t.parameters.data();
  switch (t.kind) {
    case TermKind::kRamp:
      return scale(w, 0.0, 1.0, p[0], p[1]);
    case TermKind::kSigmoid: {
      if (is_eq(w, 1.0)) return is_ge(p[1], 0.0) ? maximum : minimum;
      if (is_eq(w, 0.0)) return is_ge(p[1], 0.0) ? minimum : maximum;
      return p[0] + (std::log(1.0 / w - 1.0) / -p[1]);
    }
    // fuzzylite 6 inverts S and Z shapes by taking, of two candidate points, the one whose
    // membership is closer to w (its second candidate lies past the end of the shape, which
    // matters on the upper half); reproduced for compatibility.
    case TermKind::kSShape:
    case TermKind::kZShape: {
      const double diff = p[1] - p[0];
      const bool s_shape = t.kind == TermKind::kSShape;
      const double a = p[0] + std::sqrt((s_shape ? 0.5 * w : -0.5 * (w - 1.0)) * diff * diff);
      const double b = p[1] + std::sqrt((s_shape ? -0.5 * (w - 1.0) : 0.5 * w) * diff * diff);
      return std::fabs(w - membership(t, a)) < std::fabs(w - membership(t, b)) ? a : b;
    }
    case TermKind::kConcave: {
      const double i = p[0], e = p[1];
      return (i - e) / membership(t, w) + 2.0 * e - i;
    }
    default:
      return membership(t, w);
  }
}

}  // namespace pfnav::fuzzy
