#pragma once
// The names IEC 61131-7 FCL and FLL give the same operators and defuzzifiers, both ways: shared
// by fcl_reader.cpp and fcl_writer.cpp.

#include <cstddef>
#include <string>

#include "name_table.hpp"

namespace pfnav::fuzzy::detail::fcl {

using Names = NamePair;  // {fll, fcl}
inline constexpr Names kNorms[] = {
    {"Minimum", "MIN"},           {"AlgebraicProduct", "PROD"}, {"BoundedDifference", "BDIF"},
    {"DrasticProduct", "DPROD"},  {"EinsteinProduct", "EPROD"}, {"HamacherProduct", "HPROD"},
    {"NilpotentMinimum", "NMIN"}, {"Maximum", "MAX"},           {"AlgebraicSum", "ASUM"},
    {"NormalizedSum", "NSUM"},    {"BoundedSum", "BSUM"},       {"DrasticSum", "DSUM"},
    {"EinsteinSum", "ESUM"},      {"HamacherSum", "HSUM"},      {"NilpotentMaximum", "NMAX"}};
inline constexpr Names kDefuzzifiers[] = {{"Centroid", "COG"},         {"Bisector", "COA"},
                                          {"SmallestOfMaximum", "LM"}, {"LargestOfMaximum", "RM"},
                                          {"MeanOfMaximum", "MM"},     {"WeightedAverage", "COGS"},
                                          {"WeightedSum", "COGSS"}};

template <std::size_t N>
std::string to_fcl(const Names (&table)[N], const std::string& fll) {
  return to_other(table, fll);
}
template <std::size_t N>
std::string from_fcl(const Names (&table)[N], const std::string& fcl) {
  return fcl == "NONE" ? "" : from_other(table, fcl);
}

}  // namespace pfnav::fuzzy::detail::fcl
