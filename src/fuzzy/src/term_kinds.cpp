#include <array>
#include <utility>

#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy {

namespace {
struct KindInfo {
  TermKind kind;
  const char* name;
  int parameters;
};
constexpr std::array<KindInfo, 21> kKinds{{
    {TermKind::kTriangle, "Triangle", 3},
    {TermKind::kTrapezoid, "Trapezoid", 4},
    {TermKind::kRectangle, "Rectangle", 2},
    {TermKind::kRamp, "Ramp", 2},
    {TermKind::kGaussian, "Gaussian", 2},
    {TermKind::kGaussianProduct, "GaussianProduct", 4},
    {TermKind::kBell, "Bell", 3},
    {TermKind::kSigmoid, "Sigmoid", 2},
    {TermKind::kSigmoidDifference, "SigmoidDifference", 4},
    {TermKind::kSigmoidProduct, "SigmoidProduct", 4},
    {TermKind::kPiShape, "PiShape", 4},
    {TermKind::kSShape, "SShape", 2},
    {TermKind::kZShape, "ZShape", 2},
    {TermKind::kCosine, "Cosine", 2},
    {TermKind::kConcave, "Concave", 2},
    {TermKind::kSpike, "Spike", 2},
    {TermKind::kBinary, "Binary", 2},
    {TermKind::kDiscrete, "Discrete", -1},
    {TermKind::kConstant, "Constant", 1},
    {TermKind::kLinear, "Linear", -1},
    {TermKind::kFunction, "Function", 0},
}};
}  // namespace

const char* term_kind_name(TermKind kind) {
  for (const auto& k : kKinds) {
    if (k.kind == kind) return k.name;
  }
  return "?";
}

bool term_kind_from_name(const std::string& name, TermKind& kind) {
  for (const auto& k : kKinds) {
    if (name == k.name) {
      kind = k.kind;
      return true;
    }
  }
  return false;
}

int term_parameter_count(TermKind kind) {
  for (const auto& k : kKinds) {
    if (k.kind == kind) return k.parameters;
  }
  return 0;
}

}  // namespace pfnav::fuzzy
