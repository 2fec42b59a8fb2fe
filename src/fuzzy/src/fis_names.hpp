#pragma once
// The names MATLAB's .fis files and FLL give the same things (operators, defuzzifiers, term
// shapes) and the parameter orders that differ: shared by fis_reader.cpp and fis_writer.cpp.

#include <cstddef>
#include <string>
#include <vector>

#include "name_table.hpp"
#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy::detail::fis {

using Names = NamePair;  // {fll, fis}
inline constexpr Names kNorms[] = {{"Minimum", "min"},
                                   {"AlgebraicProduct", "prod"},
                                   {"BoundedDifference", "bounded_difference"},
                                   {"DrasticProduct", "drastic_product"},
                                   {"EinsteinProduct", "einstein_product"},
                                   {"HamacherProduct", "hamacher_product"},
                                   {"NilpotentMinimum", "nilpotent_minimum"},
                                   {"Maximum", "max"},
                                   {"AlgebraicSum", "probor"},
                                   {"BoundedSum", "bounded_sum"},
                                   {"NormalizedSum", "normalized_sum"},
                                   {"DrasticSum", "drastic_sum"},
                                   {"EinsteinSum", "einstein_sum"},
                                   {"HamacherSum", "hamacher_sum"},
                                   {"NilpotentMaximum", "nilpotent_maximum"},
                                   {"UnboundedSum", "sum"}};
inline constexpr Names kDefuzzifiers[] = {
    {"Centroid", "centroid"}, {"Bisector", "bisector"},     {"LargestOfMaximum", "lom"},
    {"MeanOfMaximum", "mom"}, {"SmallestOfMaximum", "som"}, {"WeightedAverage", "wtaver"},
    {"WeightedSum", "wtsum"}};
inline constexpr Names kTerms[] = {{"Concave", "concavemf"},
                                   {"Constant", "constant"},
                                   {"Cosine", "cosinemf"},
                                   {"Discrete", "discretemf"},
                                   {"Function", "function"},
                                   {"Bell", "gbellmf"},
                                   {"Gaussian", "gaussmf"},
                                   {"GaussianProduct", "gauss2mf"},
                                   {"Linear", "linear"},
                                   {"PiShape", "pimf"},
                                   {"Ramp", "rampmf"},
                                   {"Rectangle", "rectmf"},
                                   {"SShape", "smf"},
                                   {"Sigmoid", "sigmf"},
                                   {"SigmoidDifference", "dsigmf"},
                                   {"SigmoidProduct", "psigmf"},
                                   {"Spike", "spikemf"},
                                   {"Trapezoid", "trapmf"},
                                   {"Triangle", "trimf"},
                                   {"ZShape", "zmf"}};

template <std::size_t N>
std::string to_fis(const Names (&table)[N], const std::string& fll) {
  return to_other(table, fll);
}
template <std::size_t N>
std::string from_fis(const Names (&table)[N], const std::string& fis) {
  return from_other(table, fis);
}

// FIS orders some parameters differently from FLL: index i of the FIS list is FLL's order[i].
inline std::vector<int> fis_order(TermKind kind) {
  switch (kind) {
    case TermKind::kBell:
      return {1, 2, 0};  // [width slope center]
    case TermKind::kGaussian:
      return {1, 0};  // [sigma mean]
    case TermKind::kGaussianProduct:
      return {1, 0, 3, 2};
    case TermKind::kSigmoid:
      return {1, 0};  // [slope inflection]
    case TermKind::kSigmoidDifference:
    case TermKind::kSigmoidProduct:
      return {1, 0, 2, 3};  // [rising left falling right]
    default:
      return {};
  }
}

inline bool is_integral(const std::string& d) {
  return d == "Centroid" || d == "Bisector" || d == "MeanOfMaximum" || d == "SmallestOfMaximum" ||
         d == "LargestOfMaximum";
}
inline bool is_monotonic(TermKind k) {
  return k == TermKind::kConcave || k == TermKind::kRamp || k == TermKind::kSigmoid ||
         k == TermKind::kSShape || k == TermKind::kZShape;
}
inline bool is_sugeno(TermKind k) {
  return k == TermKind::kConstant || k == TermKind::kLinear || k == TermKind::kFunction;
}

}  // namespace pfnav::fuzzy::detail::fis
