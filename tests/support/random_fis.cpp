#include "support/random_fis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

namespace pfnav::testing {

namespace {

class Dice {
 public:
  explicit Dice(std::uint64_t seed) : rng_(seed) {}
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double between(double lo, double hi) { return lo + (hi - lo) * unit(); }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }
  bool chance(double p) { return unit() < p; }
  template <class T, std::size_t N>
  const T& pick(const std::array<T, N>& options) {
    return options[below(N)];
  }

 private:
  std::mt19937_64 rng_;
};

// Three decimals: what both readers parse to the same double.
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}
double rounded(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

constexpr std::array<const char*, 7> kTNorms = {
    "Minimum",         "AlgebraicProduct", "BoundedDifference", "DrasticProduct",
    "EinsteinProduct", "HamacherProduct",  "NilpotentMinimum"};
constexpr std::array<const char*, 9> kSNorms = {
    "Maximum",     "AlgebraicSum",     "BoundedSum",    "DrasticSum",  "EinsteinSum",
    "HamacherSum", "NilpotentMaximum", "NormalizedSum", "UnboundedSum"};
constexpr std::array<const char*, 5> kHedges = {"not", "extremely", "seldom", "somewhat", "very"};
constexpr std::array<const char*, 5> kIntegral = {"Centroid", "Bisector", "MeanOfMaximum",
                                                  "SmallestOfMaximum", "LargestOfMaximum"};
constexpr std::array<const char*, 18> kShapes = {
    "Triangle", "Trapezoid", "Rectangle",         "Ramp",           "Gaussian", "GaussianProduct",
    "Bell",     "Sigmoid",   "SigmoidDifference", "SigmoidProduct", "PiShape",  "SShape",
    "ZShape",   "Cosine",    "Concave",           "Spike",          "Discrete", "Binary"};
constexpr std::array<const char*, 5> kMonotonic = {"Ramp", "Sigmoid", "SShape", "ZShape",
                                                   "Concave"};

struct Range {
  double lo, hi;
  double width() const { return hi - lo; }
};

struct Writer {
  Dice& dice;
  bool fast_path;
  std::vector<std::string> inputs, outputs;

  std::vector<double> sorted_points(Range r, std::size_t n) {
    std::vector<double> p(n);
    for (auto& v : p) v = rounded(dice.between(r.lo - 0.1 * r.width(), r.hi + 0.1 * r.width()));
    std::sort(p.begin(), p.end());
    if (n > 1 && dice.chance(0.1)) p[1] = p[0];  // a vertical edge
    return p;
  }
  double spread(Range r) { return rounded(dice.between(0.05, 0.5) * r.width()) + 0.001; }
  double slope(Range r) {
    const double s = dice.between(2.0, 40.0) / r.width();
    return rounded(dice.chance(0.5) ? s : -s) + (s > 0 ? 0.001 : -0.001);
  }
  double inside(Range r) { return rounded(dice.between(r.lo, r.hi)); }

  std::string shape(const std::string& kind, Range r) {
    std::vector<double> p;
    if (kind == "Triangle" || kind == "Trapezoid" || kind == "Rectangle" || kind == "PiShape") {
      p = sorted_points(r, kind == "Triangle" ? 3 : kind == "Rectangle" ? 2 : 4);
    } else if (kind == "Ramp") {
      p = {inside(r), inside(r)};
      if (p[0] == p[1]) p[1] += 1.0;
    } else if (kind == "Gaussian" || kind == "Spike" || kind == "Cosine") {
      p = {inside(r), spread(r)};
    } else if (kind == "GaussianProduct") {
      auto m = sorted_points(r, 2);
      p = {m[0], spread(r), m[1], spread(r)};
    } else if (kind == "Bell") {
      p = {inside(r), spread(r), rounded(dice.between(0.5, 5.0))};
    } else if (kind == "Sigmoid") {
      p = {inside(r), slope(r)};
    } else if (kind == "SigmoidDifference" || kind == "SigmoidProduct") {
      auto m = sorted_points(r, 2);
      const double s = std::fabs(slope(r));
      p = {m[0], s, -s, m[1]};
      if (dice.chance(0.3)) p[2] = std::fabs(slope(r));
    } else if (kind == "SShape" || kind == "ZShape") {
      p = sorted_points(r, 2);
      if (p[0] == p[1]) p[1] += 1.0;
    } else if (kind == "Concave") {
      p = {inside(r), inside(r)};
      if (p[0] == p[1]) p[1] += 1.0;
    } else if (kind == "Discrete") {
      const std::size_t n = 2 + dice.below(4);
      auto xs = sorted_points(r, n);
      for (std::size_t i = 1; i < n; ++i) xs[i] = std::max(xs[i], xs[i - 1] + 0.01);
      for (double x : xs) {
        p.push_back(rounded(x));
        p.push_back(rounded(dice.unit()));
      }
    } else if (kind == "Binary") {
      const double start = inside(r);
      const double direction = dice.chance(0.5)
                                   ? (dice.chance(0.5) ? INFINITY : -INFINITY)
                                   : rounded(start + dice.between(-1.0, 1.0) * r.width());
      p = {start, direction};
    }
    std::string s = kind;
    for (double v : p) s += " " + num(v);
    if (dice.chance(0.2)) s += " " + num(rounded(dice.between(0.3, 1.0)));  // height
    return s;
  }

  // A formula of x and the engine's variables, in [0, 1]-ish, of the operators and functions
  // both fuzzylite's and muparser's parsers know with the same precedence.
  std::string formula(Range r, bool use_variables) {
    const std::string x =
        use_variables && !inputs.empty() ? inputs[dice.below(inputs.size())] : std::string("x");
    const std::string w = num(rounded(r.width()) + 1.0), lo = num(rounded(r.lo));
    switch (dice.below(5)) {
      case 0:
        return "0.5 + 0.5 * sin(" + x + " / " + w + ")";
      case 1:
        return "exp((" + lo + " - " + x + ") / " + w + ")";
      case 2:
        return "fabs(" + x + " - " + lo + ") / " + w;
      case 3:
        return "sqrt(fabs(" + x + ")) / " + num(std::sqrt(std::fabs(r.lo) + r.width()) + 1.0);
      default:
        return "cos(" + x + " * " + num(3.0 / (r.width() + 1.0)) + ") * " + x + " / " + w;
    }
  }

  std::string input_term(Range r) {
    const double u = dice.unit();
    if (u < 0.04) return "Constant " + num(rounded(dice.unit()));
    if (u < 0.08 && !fast_path) return "Function " + formula(r, false);
    return shape(kShapes[dice.below(kShapes.size())], r);
  }

  std::string sugeno_term(Range r) {
    const double u = dice.unit();
    if (u < 0.45) return "Constant " + num(inside(r));
    if (u < 0.85 || fast_path) {
      std::string s = "Linear";
      for (std::size_t i = 0; i <= inputs.size(); ++i) s += " " + num(rounded(dice.between(-2, 2)));
      return s;
    }
    return "Function " + formula(r, true) + " * " + num(rounded(r.width()));
  }
};

std::string antecedent(Writer& w, const std::vector<std::vector<std::string>>& in_terms,
                       const std::vector<std::vector<std::string>>& out_terms,
                       std::size_t usable_outputs, int depth) {
  Dice& d = w.dice;
  if (depth > 0 && d.chance(0.45)) {
    const std::string op = d.chance(0.5) ? " and " : " or ";
    std::string left = antecedent(w, in_terms, out_terms, usable_outputs, depth - 1);
    std::string right = antecedent(w, in_terms, out_terms, usable_outputs, depth - 1);
    const std::string e = left + op + right;
    return d.chance(0.4) ? "(" + e + ")" : e;
  }
  std::string hedges;
  const std::size_t n = d.chance(0.6) ? 0 : 1 + d.below(2);
  for (std::size_t i = 0; i < n; ++i) hedges += std::string(d.pick(kHedges)) + " ";
  if (usable_outputs > 0 && !w.fast_path &&
      d.chance(0.12)) {  // chained: an output's activation so far
    const std::size_t o = d.below(usable_outputs);
    return w.outputs[o] + " is " + hedges + out_terms[o][d.below(out_terms[o].size())];
  }
  const std::size_t i = d.below(w.inputs.size());
  if (d.chance(0.04)) return w.inputs[i] + " is " + hedges + "any";
  return w.inputs[i] + " is " + hedges + in_terms[i][d.below(in_terms[i].size())];
}

std::string activation(Dice& d, bool fast_path) {
  if (fast_path) return "General";
  switch (d.below(12)) {
    case 0:
      return "First";
    case 1:
      return "First " + std::to_string(1 + d.below(3)) + " " + num(rounded(d.between(0, 0.5)));
    case 2:
      return "Last";
    case 3:
      return "Last " + std::to_string(1 + d.below(3)) + " " + num(rounded(d.between(0, 0.5)));
    case 4:
      return "Highest " + std::to_string(1 + d.below(3));
    case 5:
      return "Lowest " + std::to_string(1 + d.below(3));
    case 6:
      return "Proportional";
    case 7: {
      constexpr std::array<const char*, 6> kCmp = {"<", "<=", "==", "!=", ">=", ">"};
      return std::string("Threshold ") + d.pick(kCmp) + " " + num(rounded(d.between(0, 0.8)));
    }
    default:
      return "General";
  }
}

// Input variable i: its range (into fis.ranges) and 2 to 4 terms.
void write_input(Writer& w, Dice& dice, std::ostream& out, std::size_t i,
                 std::vector<std::string>& terms_of, RandomFis& fis) {
  const double lo = dice.chance(0.5) ? 0.0 : rounded(dice.between(-50, 50));
  const Range r{lo, lo + rounded(dice.between(1, 200))};
  fis.ranges.push_back({r.lo, r.hi});
  out << "InputVariable: " << w.inputs[i] << "\n"
      << "  enabled: " << (dice.chance(0.95) ? "true" : "false") << "\n"
      << "  range: " << num(r.lo) << " " << num(r.hi) << "\n"
      << "  lock-range: " << (dice.chance(0.5) ? "true" : "false") << "\n";
  const std::size_t terms = 2 + dice.below(3);
  for (std::size_t t = 0; t < terms; ++t) {
    terms_of.push_back(w.inputs[i] + "t" + std::to_string(t));
    out << "  term: " << terms_of[t] << " " << w.input_term(r) << "\n";
  }
}

// Output variable o: Mamdani, Takagi–Sugeno or Tsukamoto, and 2 to 4 terms.
void write_output(Writer& w, Dice& dice, std::ostream& out, std::size_t o, bool fast_path,
                  std::vector<std::string>& terms_of) {
  const double lo = dice.chance(0.5) ? 0.0 : rounded(dice.between(-50, 50));
  const Range r{lo, lo + rounded(dice.between(1, 200))};
  const std::size_t style = dice.below(3);  // Mamdani, Takagi–Sugeno, Tsukamoto
  out << "OutputVariable: " << w.outputs[o] << "\n"
      << "  enabled: " << (dice.chance(0.95) ? "true" : "false") << "\n"
      << "  range: " << num(r.lo) << " " << num(r.hi) << "\n"
      << "  lock-range: " << (dice.chance(0.3) ? "true" : "false") << "\n";
  if (style == 0) {
    out << "  aggregation: " << (fast_path ? "Maximum" : dice.pick(kSNorms)) << "\n"
        << "  defuzzifier: " << dice.pick(kIntegral) << " "
        << std::array<int, 4>{50, 100, 200, 500}[dice.below(4)] << "\n";
  } else {
    const char* type = style == 1 ? "TakagiSugeno" : "Tsukamoto";
    out << "  aggregation: " << (dice.chance(0.5) ? "none" : dice.pick(kSNorms)) << "\n"
        << "  defuzzifier: " << (dice.chance(0.5) ? "WeightedAverage" : "WeightedSum") << " "
        << (dice.chance(0.3) ? "Automatic" : type) << "\n";
  }
  out << "  default: " << (dice.chance(0.3) ? std::string("nan") : num(w.inside(r))) << "\n"
      << "  lock-previous: " << (dice.chance(0.2) ? "true" : "false") << "\n";
  const std::size_t terms = 2 + dice.below(3);
  for (std::size_t t = 0; t < terms; ++t) {
    terms_of.push_back(w.outputs[o] + "t" + std::to_string(t));
    std::string term = style == 0   ? w.shape(kShapes[dice.below(kShapes.size() - 1)], r)
                       : style == 1 ? w.sugeno_term(r)
                                    : w.shape(dice.pick(kMonotonic), r);
    out << "  term: " << terms_of[t] << " " << term << "\n";
  }
}

// Rule block b: its operators and rules, a table of the first inputs' terms or free rules.
void write_block(Writer& w, Dice& dice, std::ostream& out, std::size_t b, bool fast_path,
                 const std::string& implication,
                 const std::vector<std::vector<std::string>>& in_terms,
                 const std::vector<std::vector<std::string>>& out_terms) {
  const std::size_t n_in = in_terms.size(), n_out = out_terms.size();
  std::string disjunction = dice.pick(kSNorms);
  if (fast_path && disjunction == "UnboundedSum") disjunction = "Maximum";
  out << "RuleBlock: block" << b << "\n"
      << "  enabled: " << (b == 0 || dice.chance(0.8) ? "true" : "false") << "\n"
      << "  conjunction: " << dice.pick(kTNorms) << "\n"
      << "  disjunction: " << disjunction << "\n"
      << "  implication: " << (fast_path ? implication : dice.pick(kTNorms)) << "\n"
      << "  activation: " << activation(dice, fast_path) << "\n";
  // A table: every combination of one term of each of the first inputs, in order (the
  // compiled evaluator walks such a block as a grid), else free rules.
  const bool table = fast_path && dice.chance(0.5);
  const std::size_t axes = std::min<std::size_t>(n_in, 1 + dice.below(3));
  std::size_t cells = 1;
  for (std::size_t i = 0; i < axes; ++i) cells *= in_terms[i].size();
  const std::size_t rules = table ? cells : 2 + dice.below(10);
  const std::string conj = dice.chance(0.5) ? " and " : " or ";
  for (std::size_t r = 0; r < rules; ++r) {
    std::string condition;
    if (table) {
      for (std::size_t i = 0, rest = r; i < axes; ++i) {
        condition +=
            (i ? conj : "") + w.inputs[i] + " is " + in_terms[i][rest % in_terms[i].size()];
        rest /= in_terms[i].size();
      }
    } else {
      condition = antecedent(w, in_terms, out_terms, n_out, 2);
    }
    out << "  rule: if " << condition << " then ";
    std::vector<std::size_t> targets;
    for (std::size_t o = 0; o < n_out; ++o) {
      if (dice.chance(0.5)) targets.push_back(o);
    }
    if (targets.empty()) targets.push_back(dice.below(n_out));
    if (dice.chance(0.5)) std::reverse(targets.begin(), targets.end());
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const std::size_t o = targets[k];
      out << (k ? " and " : "") << w.outputs[o] << " is "
          << (dice.chance(table ? 0.03 : 0.15) ? std::string(dice.pick(kHedges)) + " " : "")
          << out_terms[o][dice.below(out_terms[o].size())];
    }
    if (dice.chance(0.25)) out << " with " << num(rounded(dice.between(0.1, 1.0)));
    out << "\n";
  }
}

}  // namespace

RandomFis random_fis(std::uint64_t seed, bool fast_path, std::size_t row_count) {
  Dice dice(seed * 0x9E3779B97F4A7C15ull + (fast_path ? 2 : 1));
  Writer w{dice, fast_path, {}, {}};
  RandomFis fis;
  std::ostringstream out;
  out << "Engine: random" << seed << "\n";

  const std::size_t n_in = 1 + dice.below(4), n_out = 1 + dice.below(3);
  std::vector<std::vector<std::string>> in_terms(n_in), out_terms(n_out);
  for (std::size_t i = 0; i < n_in; ++i) w.inputs.push_back("in" + std::to_string(i));
  for (std::size_t o = 0; o < n_out; ++o) w.outputs.push_back("out" + std::to_string(o));
  for (std::size_t i = 0; i < n_in; ++i) write_input(w, dice, out, i, in_terms[i], fis);
  for (std::size_t o = 0; o < n_out; ++o) write_output(w, dice, out, o, fast_path, out_terms[o]);
  const std::size_t blocks = 1 + dice.below(2);
  const std::string implication = dice.pick(kTNorms);  // one for all blocks on the fast path
  for (std::size_t b = 0; b < blocks; ++b)
    write_block(w, dice, out, b, fast_path, implication, in_terms, out_terms);
  fis.fll = out.str();
  fis.inputs = w.inputs;
  for (std::size_t row = 0; row < row_count; ++row) {
    std::vector<double> values;
    for (const auto& [lo, hi] : fis.ranges) {
      const double u = dice.unit();
      // Mostly inside the range; some outside it (lock-range), a few exactly on an edge.
      double v = u < 0.05  ? lo
                 : u < 0.1 ? hi
                           : dice.between(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo));
      values.push_back(std::round(v * 1e6) / 1e6);
    }
    fis.rows.push_back(values);
  }
  return fis;
}

}  // namespace pfnav::testing
