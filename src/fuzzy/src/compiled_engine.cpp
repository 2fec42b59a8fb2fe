#include "compiled_engine.hpp"
#include "kernel_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

#include "fll_grammar.hpp"
#include "sampled_defuzzifiers.hpp"
#include "shape_kernels.hpp"
#include "tolerant.hpp"

namespace pfnav::fuzzy::detail {

namespace {

// Tables hold resolution × terms doubles per output; beyond this the reference evaluator runs.
constexpr std::size_t kMaxTableSamples = std::size_t{1} << 22;
constexpr std::size_t kMaxGridCells = std::size_t{1} << 16;
// From this many rules on, a block that is a grid walks only its non-zero cells.
constexpr std::size_t kGridRules = 8;
// Up to this many activated terms, Centroid sums in one pass without a scratch buffer.
constexpr std::size_t kFusedTerms = 4;

bool is_integral(const std::string& kind) {
  return kind == "Centroid" || kind == "Bisector" || kind == "MeanOfMaximum" ||
         kind == "SmallestOfMaximum" || kind == "LargestOfMaximum";
}
bool is_weighted(const std::string& kind) {
  return kind == "WeightedAverage" || kind == "WeightedSum";
}
bool is_sugeno_term(TermKind k) {
  return k == TermKind::kConstant || k == TermKind::kLinear || k == TermKind::kFunction;
}
Norm norm_named(const std::string& name) {
  Norm n = Norm::kNone;
  norm_from_name(name, n);
  return n;
}

// Four or two doubles at once (GCC/Clang vector extension). The hot loops below come in both
// widths: a `?:` on four doubles is one blend with 256-bit vectors but is lowered lane by lane,
// through the stack, on the SSE2 baseline, where two-double vectors are native. Which width
// runs is chosen with the kernel path (CompiledEngine::wide_); both give the same bits, since
// each lane's sums run in the same order.
using V4 = double __attribute__((vector_size(32)));
using V2 = double __attribute__((vector_size(16)));
template <class V>
constexpr std::size_t kLanes = sizeof(V) / sizeof(double);
template <class V>
inline V load_v(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
inline V splat_v(double a) {
  return V{} + a;
}
template <class V>
inline V max_v(V a, V b) {
  return a < b ? b : a;  // std::max(a, b), lane by lane
}
inline V4 load4(const double* p) {
  return load_v<V4>(p);
}
inline V4 splat4(double a) {
  return splat_v<V4>(a);
}

// The implications with a vector form; each also works on one double.
struct MinimumImplication {
  static double apply(double m, double a) { return min_of(m, a); }
  template <class V>
  static V apply(V m, V a) {
    return a < m ? a : m;
  }
};
struct ProductImplication {
  static double apply(double m, double a) { return m * a; }
  template <class V>
  static V apply(V m, V a) {
    return m * a;
  }
};

// Σ y_i and Σ y_i·x_i over samples from..to of the maximum of K terms, each clipped (or
// scaled) at its degree: tables are zero outside a term's support, so one pass over the union
// of the supports is exact. Two vector accumulators hide the adds' latency; the epilogue is a
// short tree instead of a horizontal reduction through memory.
template <int K, class Implication, class V>
void centroid_sums(const double* const* tables, const double* degrees, const double* x,
                   std::uint32_t from, std::uint32_t to, double& area, double& xc) {
  // Eight samples per step in 8 / L vectors of L lanes; sample i adds to lane i mod 8 and the
  // lanes meet in the same tree whatever L is.
  constexpr std::size_t L = kLanes<V>, N = 8 / L;
  const double* t[K];
  double a[K];
  V av[K];
  for (int k = 0; k < K; ++k) {
    t[k] = tables[k] + from;
    a[k] = degrees[k];
    av[k] = splat_v<V>(a[k]);
  }
  const double* xs = x + from;
  const std::size_t n = to > from ? to - from : 0;
  V s[N], sx[N];
  for (std::size_t q = 0; q < N; ++q) s[q] = sx[q] = splat_v<V>(0.0);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    for (std::size_t q = 0; q < N; ++q) {
      V y = Implication::apply(load_v<V>(t[0] + i + q * L), av[0]);
      for (int k = 1; k < K; ++k)
        y = max_v(y, Implication::apply(load_v<V>(t[k] + i + q * L), av[k]));
      s[q] += y;
      sx[q] += y * load_v<V>(xs + i + q * L);
    }
  }
  double lane_s[8], lane_sx[8];
  std::memcpy(lane_s, s, sizeof lane_s);
  std::memcpy(lane_sx, sx, sizeof lane_sx);
  double sum = ((lane_s[0] + lane_s[4]) + (lane_s[1] + lane_s[5])) +
               ((lane_s[2] + lane_s[6]) + (lane_s[3] + lane_s[7]));
  double sum_x = ((lane_sx[0] + lane_sx[4]) + (lane_sx[1] + lane_sx[5])) +
                 ((lane_sx[2] + lane_sx[6]) + (lane_sx[3] + lane_sx[7]));
  for (; i < n; ++i) {
    double y = Implication::apply(t[0][i], a[0]);
    for (int k = 1; k < K; ++k) y = std::max(y, Implication::apply(t[k][i], a[k]));
    sum_x += y * xs[i];
    sum += y;
  }
  area += sum;
  xc += sum_x;
}

// Any implication, one sample at a time.
template <class Implication>
void centroid_sums_scalar(const double* const* tables, const double* degrees, std::size_t k,
                          const double* x, std::uint32_t from, std::uint32_t to,
                          Implication implication, double& area, double& xc) {
  for (std::uint32_t i = from; i < to; ++i) {
    double y = 0.0;
    for (std::size_t j = 0; j < k; ++j) y = std::max(y, implication(tables[j][i], degrees[j]));
    xc += y * x[i];
    area += y;
  }
}

template <class Implication>
void max_into(double* scratch, const double* table, std::uint32_t from, std::uint32_t to, double a,
              Implication implication) {
  double* y = scratch + from;
  const double* t = table + from;
  const std::size_t n = to > from ? to - from : 0;
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) y[i] = max_of(y[i], implication(t[i], a));
}

void sums_of(const double* y, const double* x, std::uint32_t from, std::uint32_t to, double& area,
             double& xc) {
  const double* ys = y + from;
  const double* xs = x + from;
  const std::size_t n = to > from ? to - from : 0;
  // Fixed-width accumulators, not an `omp simd reduction`: the association of the sums must
  // not depend on the vector width, so every kernel path gives the same bits.
  V4 s0 = splat4(0.0), s1 = s0, sx0 = s0, sx1 = s0;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const V4 y0 = load4(ys + i), y1 = load4(ys + i + 4);
    s0 += y0;
    s1 += y1;
    sx0 += y0 * load4(xs + i);
    sx1 += y1 * load4(xs + i + 4);
  }
  const V4 s4 = s0 + s1, sx4 = sx0 + sx1;
  double s = (s4[0] + s4[1]) + (s4[2] + s4[3]), sx = (sx4[0] + sx4[1]) + (sx4[2] + sx4[3]);
  for (; i < n; ++i) {
    sx += ys[i] * xs[i];
    s += ys[i];
  }
  area += s;
  xc += sx;
}

// Calls f with the implication as a function object the compiler can inline and vectorise.
template <class F>
void with_implication(Norm n, F&& f) {
  if (n == Norm::kMinimum)
    f([](double m, double a) { return min_of(m, a); });
  else if (n == Norm::kAlgebraicProduct)
    f([](double m, double a) { return m * a; });
  else  // a term that did not fire (a = 0) contributes nothing, whatever the t-norm
    f([n](double m, double a) { return a > 0.0 ? apply_norm(n, m, a) : 0.0; });
}

}  // namespace

// The fast path assumes every degree stays in [0, 1] (then a hedge never makes a NaN, the
// minimum and maximum need not skip NaNs as fuzzylite's do, and an activated term is never
// negative): memberships with heights, constants and discrete values in [0, 1], rule weights
// in [0, 1], no unbounded disjunction; and output terms that are never negative. NaN inputs
// are left to the reference evaluator row by row (Evaluator::process).
namespace {
std::string degree_range_reason(const Engine& e) {
  const auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };
  // Output Constant and Linear terms are values (Takagi–Sugeno), not degrees.
  const auto term_reason = [&](const Variable& v, bool output) -> std::string {
    for (const auto& t : v.terms) {
      bool ok = unit(t.height);
      if (t.kind == TermKind::kConstant) ok = output || unit(t.parameters[0]);
      if (t.kind == TermKind::kLinear) ok = output;
      if (t.kind == TermKind::kDiscrete) {
        for (std::size_t i = 1; i < t.parameters.size(); i += 2) ok = ok && unit(t.parameters[i]);
      }
      if (!ok) return "term '" + t.name + "' of '" + v.name + "' reaches outside [0, 1]";
    }
    return "";
  };
  for (const auto& v : e.inputs) {
    if (auto r = term_reason(v, false); !r.empty()) return r;
  }
  for (const auto& v : e.outputs) {
    if (auto r = term_reason(v, true); !r.empty()) return r;
  }
  for (const auto& block : e.rule_blocks) {
    if (!block.enabled) continue;
    if (block.disjunction == "UnboundedSum")
      return "rule block '" + block.name + "' disjoins with UnboundedSum (degrees above 1)";
    for (const auto& rule : block.rules) {
      if (!(rule.weight >= 0.0 && rule.weight <= 1.0))
        return "rule '" + rule.text + "' has a weight outside [0, 1]";
    }
  }
  return "";
}
}  // namespace

std::string CompiledEngine::unsupported_reason(const Engine& e, WeightedSemantics semantics) {
  for (const auto& v : e.inputs) {
    for (const auto& t : v.terms) {
      if (t.kind == TermKind::kFunction || t.kind == TermKind::kLinear)
        return "input '" + v.name + "' has a " + term_kind_name(t.kind) + " term";
    }
  }
  if (auto r = degree_range_reason(e); !r.empty()) return r;
  for (const auto& block : e.rule_blocks) {
    if (!block.enabled) continue;
    const auto activation = trim(block.activation);
    if (!activation.empty() && activation != "General")
      return "rule block '" + block.name + "' uses activation " + activation;
    for (const auto& rule : block.rules) {
      for (const auto& node : rule.antecedent) {
        if (node.kind == Expression::Kind::kProposition && node.proposition.output)
          return "rule '" + rule.text + "' reads an output variable";
      }
    }
  }
  for (std::size_t o = 0; o < e.outputs.size(); ++o) {
    const auto& v = e.outputs[o];
    for (const auto& t : v.terms) {
      if (t.kind == TermKind::kFunction) return "output '" + v.name + "' has a Function term";
    }
    const auto& kind = v.defuzzifier.kind;
    if (is_weighted(kind)) {
      if (semantics == WeightedSemantics::kPerTerm && v.aggregation != "Maximum")
        return "output '" + v.name + "': the per-term semantics needs Maximum aggregation here";
      if (v.defuzzifier.type == "Automatic" && !v.terms.empty()) {
        const bool sugeno = is_sugeno_term(v.terms.front().kind);
        for (const auto& t : v.terms) {
          if (is_sugeno_term(t.kind) != sugeno)
            return "output '" + v.name + "' mixes Takagi-Sugeno and Tsukamoto terms";
        }
      }
    }
    if (!is_integral(kind) || !std::isfinite(v.minimum + v.maximum)) continue;
    if (v.aggregation != "Maximum")
      return "output '" + v.name + "' aggregates with " +
             (v.aggregation.empty() ? std::string("none") : v.aggregation);
    for (const auto& t : v.terms) {
      if (t.kind == TermKind::kLinear) return "output '" + v.name + "' has a Linear term";
    }
    if (static_cast<std::size_t>(v.defuzzifier.resolution) * v.terms.size() > kMaxTableSamples)
      return "output '" + v.name + "': resolution × terms is too large for tables";
    std::string implication;
    bool seen = false;
    for (const auto& block : e.rule_blocks) {
      if (!block.enabled) continue;
      bool concludes = false;
      for (const auto& rule : block.rules) {
        for (const auto& c : rule.consequent) concludes = concludes || c.variable == o;
      }
      if (!concludes) continue;
      if (block.implication.empty()) return "output '" + v.name + "' has no implication";
      if (seen && block.implication != implication)
        return "output '" + v.name + "' is concluded with two implications";
      implication = block.implication;
      seen = true;
    }
  }
  return "";
}

CompiledEngine::CompiledEngine(const Engine& engine, WeightedSemantics semantics,
                               KernelPath kernels)
    : engine_(engine) {
  wide_ = kernels != KernelPath::kBaseline;
#if PFNAV_KERNEL_CLONES
  if (kernels == KernelPath::kAvx2) {
    infer_ = &CompiledEngine::infer_v3;
    infer_batch_ = &CompiledEngine::infer_batch_v3;
  } else if (kernels == KernelPath::kAvx512) {
    infer_ = &CompiledEngine::infer_v4;
    infer_batch_ = &CompiledEngine::infer_batch_v4;
  }
#else
  (void)kernels;
#endif
  std::uint32_t base = 0;
  for (std::size_t o = 0; o < engine.outputs.size(); ++o) {
    auto& out = outputs_.emplace_back();
    out.term_base = base;
    out.term_count = static_cast<std::uint32_t>(engine.outputs[o].terms.size());
    out.per_term = semantics == WeightedSemantics::kPerTerm;
    base += out.term_count;
  }
  for (std::size_t o = 0; o < engine.outputs.size(); ++o) {
    for (const auto& t : engine.outputs[o].terms) output_terms_.push_back(flatten(t));
  }
  term_degree_.assign(base, 0.0);
  linear_value_.assign(base, 0.0);
  output_state_.resize(engine.outputs.size());
  // Outputs first: a block's conclusions are grouped by what their outputs are.
  for (std::size_t o = 0; o < engine.outputs.size(); ++o) compile_output(o, engine.outputs[o]);
  for (std::size_t i = 0; i < engine.rule_blocks.size(); ++i) {
    if (!engine.rule_blocks[i].enabled) continue;
    compile_block(engine.rule_blocks[i]);
    blocks_.back().model_index = i;
    blocks_.back().rule_base = rule_degree_.size();
    rule_degree_.resize(rule_degree_.size() + engine.rule_blocks[i].rules.size(), 0.0);
  }
  leaf_value_.assign(leaves_.size(), 0.0);
  group_leaves();
  prepare_batch();
  std::size_t terms = 0;
  for (const auto& out : outputs_) terms = std::max<std::size_t>(terms, out.term_count);
  active_.assign(terms, 0);
}

CompiledEngine::FlatTerm CompiledEngine::flatten(const Term& t) {
  FlatTerm f{t.kind, static_cast<std::uint32_t>(params_.size()),
             static_cast<std::uint32_t>(t.parameters.size()), t.height};
  params_.insert(params_.end(), t.parameters.begin(), t.parameters.end());
  return f;
}

double CompiledEngine::term_value(const FlatTerm& t, double x) const {
  return membership(t.kind, params_.data() + t.offset, t.count, t.height, x);
}

std::uint32_t CompiledEngine::add_leaf(const Proposition& p) {
  // A disabled variable's propositions are all 0, hedged or not, `any` included: one leaf
  // per variable.
  if (!engine_.inputs[p.variable].enabled) {
    for (std::uint32_t i = 0; i < leaves_.size(); ++i) {
      if (leaves_[i].kind == Leaf::Kind::kDisabled && leaves_[i].input == p.variable) return i;
    }
    Leaf leaf{};
    leaf.kind = Leaf::Kind::kDisabled;
    leaf.input = static_cast<std::uint32_t>(p.variable);
    leaves_.push_back(leaf);
    leaf_term_.push_back(0);
    return static_cast<std::uint32_t>(leaves_.size() - 1);
  }
  std::vector<Hedge> hedges;
  for (const auto& h : p.hedges) {
    Hedge hedge;
    hedge_from_name(h, hedge);  // validated by the reference evaluator
    hedges.push_back(hedge);
  }
  // Equal propositions share a leaf, so each membership is computed once per evaluation.
  for (std::uint32_t i = 0; i < leaves_.size(); ++i) {
    const auto& l = leaves_[i];
    const bool same_hedges =
        std::equal(hedges.begin(), hedges.end(), hedges_.begin() + l.hedge_begin,
                   hedges_.begin() + l.hedge_end);
    if (!same_hedges) continue;
    if (p.any && l.kind == Leaf::Kind::kAny) return i;
    if (!p.any && l.kind == Leaf::Kind::kMembership && l.input == p.variable &&
        leaf_term_[i] == p.term)
      return i;
  }
  Leaf leaf{};
  leaf.kind = Leaf::Kind::kAny;
  if (!p.any) {
    const auto& v = engine_.inputs[p.variable];
    leaf.kind = Leaf::Kind::kMembership;
    leaf.input = static_cast<std::uint32_t>(p.variable);
    leaf.term = flatten(v.terms[p.term]);
  }
  leaf.hedge_begin = static_cast<std::uint32_t>(hedges_.size());
  hedges_.insert(hedges_.end(), hedges.begin(), hedges.end());
  leaf.hedge_end = static_cast<std::uint32_t>(hedges_.size());
  leaves_.push_back(leaf);
  leaf_term_.push_back(p.any ? 0 : p.term);
  return static_cast<std::uint32_t>(leaves_.size() - 1);
}

void CompiledEngine::compile_block(const RuleBlock& block) {
  Block& b = blocks_.emplace_back();
  b.conjunction = norm_named(block.conjunction);
  b.disjunction = norm_named(block.disjunction);
  const Norm implication = norm_named(block.implication);
  b.rule_begin.push_back(0);
  b.consequent_begin.push_back(0);
  std::size_t depth = 0;
  for (const auto& rule : block.rules) {
    // Postfix, children before their operator: the reference evaluator's order of operations.
    std::size_t stack = 0;
    for (const auto& node : rule.antecedent) {
      // Nodes are stored children first, so the array is already in postfix order.
      if (node.kind == Expression::Kind::kProposition) {
        b.program.push_back({Op::Kind::kLeaf, add_leaf(node.proposition)});
        depth = std::max(depth, ++stack);
      } else {
        b.program.push_back(
            {node.kind == Expression::Kind::kAnd ? Op::Kind::kAnd : Op::Kind::kOr, 0});
        --stack;
      }
    }
    b.rule_begin.push_back(static_cast<std::uint32_t>(b.program.size()));
    b.weight.push_back(rule.weight);
    for (const auto& c : rule.consequent) {
      Consequent k{static_cast<std::uint32_t>(c.variable), static_cast<std::uint32_t>(c.term),
                   static_cast<std::uint32_t>(hedges_.size()), 0};
      for (const auto& h : c.hedges) {
        Hedge hedge;
        hedge_from_name(h, hedge);
        hedges_.push_back(hedge);
      }
      k.hedge_end = static_cast<std::uint32_t>(hedges_.size());
      b.consequents.push_back(k);
      auto& out = outputs_[c.variable];
      if (out.implication == Norm::kNone) out.implication = implication;
    }
    b.consequent_begin.push_back(static_cast<std::uint32_t>(b.consequents.size()));
  }
  stack_.resize(std::max(stack_.size(), depth));
  build_grid(b, block);
  build_chains(b);
}

void CompiledEngine::build_chains(Block& b) {
  const std::size_t rules = b.weight.size();
  if (rules == 0) return;
  const std::uint32_t length = (b.rule_begin[1] - b.rule_begin[0] + 1) / 2;
  Op::Kind op = Op::Kind::kLeaf;
  std::vector<std::uint32_t> leaves;
  for (std::size_t r = 0; r < rules; ++r) {
    const auto begin = b.rule_begin[r], end = b.rule_begin[r + 1];
    if (end - begin != 2 * length - 1) return;
    for (auto i = begin; i < end; ++i) {
      const Op& o = b.program[i];
      const bool leaf_expected = i == begin || (i - begin) % 2 == 1;
      if ((o.kind == Op::Kind::kLeaf) != leaf_expected) return;
      if (leaf_expected) {
        leaves.push_back(o.leaf);
      } else {
        if (op != Op::Kind::kLeaf && o.kind != op) return;
        op = o.kind;
      }
    }
  }
  b.chain = length;
  b.chain_norm = op == Op::Kind::kOr ? b.disjunction : b.conjunction;
  b.chain_leaves = std::move(leaves);
  for (const auto& c : b.consequents) {
    if (c.hedge_end > c.hedge_begin) return;
  }
  // Group the conclusions by output term, and by weighted output (rule order kept).
  using Target = Block::Target;
  for (std::uint32_t o = 0; o < outputs_.size(); ++o) {
    const Output& out = outputs_[o];
    for (std::uint32_t t = 0; t < out.term_count; ++t) {
      Target target{o, t, static_cast<std::uint32_t>(b.target_rules.size()), 0};
      for (std::uint32_t r = 0; r < rules; ++r) {
        for (auto c = b.consequent_begin[r]; c < b.consequent_begin[r + 1]; ++c) {
          if (b.consequents[c].output == o && b.consequents[c].term == t)
            b.target_rules.push_back(r);
        }
      }
      target.end = static_cast<std::uint32_t>(b.target_rules.size());
      if (target.end > target.begin) b.term_targets.push_back(target);
    }
    if (out.mode != Mode::kWeighted || out.per_term) continue;
    Target target{o, 0, static_cast<std::uint32_t>(b.target_rules.size()), 0};
    for (std::uint32_t r = 0; r < rules; ++r) {
      for (auto c = b.consequent_begin[r]; c < b.consequent_begin[r + 1]; ++c) {
        if (b.consequents[c].output != o) continue;
        b.target_rules.push_back(r);
        b.target_terms.resize(b.target_rules.size());
        b.target_terms.back() = b.consequents[c].term;
      }
    }
    target.end = static_cast<std::uint32_t>(b.target_rules.size());
    if (target.end > target.begin) b.weighted_targets.push_back(target);
  }
  b.target_terms.resize(b.target_rules.size());
  b.dense = true;
}

// The grid needs every rule to be a left-deep chain of `and` over one proposition of each of
// the same inputs, with a conjunction for which a zero degree makes the rule not fire.
void CompiledEngine::build_grid(Block& b, const RuleBlock& block) {
  const std::size_t rules = block.rules.size();
  if (rules < kGridRules) return;
  if (b.conjunction != Norm::kMinimum && b.conjunction != Norm::kAlgebraicProduct) return;
  std::vector<std::vector<std::uint32_t>> chains(rules);
  for (std::size_t r = 0; r < rules; ++r) {
    const auto begin = b.program.begin() + b.rule_begin[r],
               end = b.program.begin() + b.rule_begin[r + 1];
    for (auto it = begin; it != end; ++it) {
      const bool leaf_expected = it == begin || (it - begin) % 2 == 1;
      if ((it->kind == Op::Kind::kLeaf) != leaf_expected) return;
      if (!leaf_expected && it->kind != Op::Kind::kAnd) return;
      if (leaf_expected) {
        if (leaves_[it->leaf].kind == Leaf::Kind::kAny) return;
        chains[r].push_back(it->leaf);
      }
    }
    if ((end - begin) % 2 == 0) return;
    if (chains[r].size() != chains[0].size()) return;
    for (std::size_t j = 0; j < chains[r].size(); ++j) {
      if (leaves_[chains[r][j]].input != leaves_[chains[0][j]].input) return;
    }
  }
  const std::size_t axes = chains[0].size();
  Grid g;
  std::vector<std::vector<std::uint32_t>> axis(axes);
  std::vector<std::vector<std::uint32_t>> local(rules, std::vector<std::uint32_t>(axes));
  for (std::size_t r = 0; r < rules; ++r) {
    for (std::size_t j = 0; j < axes; ++j) {
      auto it = std::find(axis[j].begin(), axis[j].end(), chains[r][j]);
      if (it == axis[j].end()) it = axis[j].insert(axis[j].end(), chains[r][j]);
      local[r][j] = static_cast<std::uint32_t>(it - axis[j].begin());
    }
  }
  std::size_t cells = 1;
  for (std::size_t j = axes; j-- > 0;) {
    g.stride.insert(g.stride.begin(), static_cast<std::uint32_t>(cells));
    cells *= axis[j].size();
    if (cells > kMaxGridCells) return;
  }
  for (const auto& a : axis) {
    g.axis_begin.push_back(static_cast<std::uint32_t>(g.axis_leaves.size()));
    g.axis_leaves.insert(g.axis_leaves.end(), a.begin(), a.end());
  }
  g.axis_begin.push_back(static_cast<std::uint32_t>(g.axis_leaves.size()));
  std::vector<std::vector<std::uint32_t>> in_cell(cells);
  for (std::size_t r = 0; r < rules; ++r) {
    std::size_t cell = 0;
    for (std::size_t j = 0; j < axes; ++j) cell += local[r][j] * g.stride[j];
    in_cell[cell].push_back(static_cast<std::uint32_t>(r));
  }
  g.cell_begin.push_back(0);
  for (const auto& c : in_cell) {
    g.cell_rules.insert(g.cell_rules.end(), c.begin(), c.end());
    g.cell_begin.push_back(static_cast<std::uint32_t>(g.cell_rules.size()));
  }
  nonzero_.resize(std::max(nonzero_.size(), g.axis_leaves.size()));
  odometer_.resize(std::max(odometer_.size(), 3 * axes));
  prefix_.resize(std::max(prefix_.size(), axes));
  b.grid = std::move(g);
  b.has_grid = true;
}

void CompiledEngine::compile_output(std::size_t o, const OutputVariable& v) {
  Output& out = outputs_[o];
  out.enabled = v.enabled;
  out.aggregation = norm_named(v.aggregation);
  const auto& d = v.defuzzifier;
  if (is_weighted(d.kind)) {
    out.mode = Mode::kWeighted;
    out.weighted_average = d.kind == "WeightedAverage";
    out.sugeno = d.type == "TakagiSugeno" ||
                 (d.type == "Automatic" && (v.terms.empty() || is_sugeno_term(v.terms[0].kind)));
    out.lo = v.minimum;
    out.hi = v.maximum;
    return;
  }
  if (!is_integral(d.kind)) return;
  if (!std::isfinite(v.minimum + v.maximum)) {
    out.mode = Mode::kNaN;
    return;
  }
  out.mode = Mode::kIntegral;
  out.integral = d.kind == "Centroid"            ? Output::Integral::kCentroid
                 : d.kind == "Bisector"          ? Output::Integral::kBisector
                 : d.kind == "SmallestOfMaximum" ? Output::Integral::kSmallest
                 : d.kind == "LargestOfMaximum"  ? Output::Integral::kLargest
                                                 : Output::Integral::kMean;
  const int n = d.resolution;
  const auto un = static_cast<std::uint32_t>(n);
  out.resolution = n;
  out.lo = v.minimum;
  out.hi = v.maximum;
  out.dx = (out.hi - out.lo) / n;
  out.x.resize(un);
  for (int i = 0; i < n; ++i) out.x[static_cast<std::size_t>(i)] = sample_x(out.lo, out.dx, i);
  out.table.resize(std::size_t{un} * out.term_count);
  for (std::uint32_t t = 0; t < out.term_count; ++t) {
    double* row = out.table.data() + std::size_t{t} * un;
    std::uint32_t first = un, end = 0;
    for (std::uint32_t i = 0; i < un; ++i) {
      row[i] = membership(v.terms[t], out.x[i]);
      if (row[i] != 0.0) {
        first = std::min(first, i);
        end = i + 1;
      }
    }
    out.first.push_back(std::min(first, end));
    out.end.push_back(end);
  }
  out.scratch.assign(un, 0.0);
  // Runs of samples where no term's membership changes.
  out.run_begin.push_back(0);
  for (std::uint32_t i = 1; i < un; ++i) {
    for (std::uint32_t t = 0; t < out.term_count; ++t) {
      const double* row = out.table.data() + std::size_t{t} * un;
      if (row[i] != row[i - 1]) {
        out.run_begin.push_back(i);
        break;
      }
    }
  }
  out.run_begin.push_back(un);
  const std::size_t runs = out.run_begin.size() - 1;
  out.plateaus = runs * 4 <= un;
  if (!out.plateaus) return;
  out.run_terms_begin.push_back(0);
  for (std::size_t r = 0; r < runs; ++r) {
    double sum_x = 0.0;
    for (std::uint32_t i = out.run_begin[r]; i < out.run_begin[r + 1]; ++i) sum_x += out.x[i];
    out.run_sum_x.push_back(sum_x);
    for (std::uint32_t t = 0; t < out.term_count; ++t) {
      const double mu = out.table[std::size_t{t} * un + out.run_begin[r]];
      if (mu == 0.0) continue;
      out.run_terms.push_back(t);
      out.run_term_value.push_back(mu);
    }
    out.run_terms_begin.push_back(static_cast<std::uint32_t>(out.run_terms.size()));
  }
}

double CompiledEngine::leaf_membership(const Leaf& leaf, const double* inputs) const {
  if (leaf.kind == Leaf::Kind::kDisabled) return 0.0;
  if (leaf.kind == Leaf::Kind::kAny) return 1.0;
  return term_value(leaf.term, inputs[leaf.input]);
}

void CompiledEngine::group_leaves() {
  for (std::uint32_t i = 0; i < leaves_.size(); ++i) {
    const Leaf& leaf = leaves_[i];
    if (leaf.hedge_end > leaf.hedge_begin) hedged_leaves_.push_back(i);
    if (leaf.kind != Leaf::Kind::kMembership || !has_shape_kernel(leaf.term.kind)) {
      other_leaves_.push_back(i);
      continue;
    }
    auto g = std::find_if(shape_groups_.begin(), shape_groups_.end(),
                          [&](const ShapeGroup& s) { return s.kind == leaf.term.kind; });
    if (g == shape_groups_.end()) {
      g = shape_groups_.insert(shape_groups_.end(), ShapeGroup{});
      g->kind = leaf.term.kind;
    }
    const double* p = params_.data() + leaf.term.offset;
    const auto param = [&](std::uint32_t k) { return k < leaf.term.count ? p[k] : 0.0; };
    g->p0.push_back(param(0));
    g->p1.push_back(param(1));
    g->p2.push_back(param(2));
    g->p3.push_back(param(3));
    g->height.push_back(leaf.term.height);
    g->input.push_back(leaf.input);
    g->leaf.push_back(i);
  }
  for (auto& g : shape_groups_) {
    g.x.assign(g.leaf.size(), 0.0);
    g.value.assign(g.leaf.size(), 0.0);
  }
}

namespace {
template <TermKind Kind>
void evaluate_group(const double* p0, const double* p1, const double* p2, const double* p3,
                    const double* h, const double* x, double* out, std::size_t n) {
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i)
    out[i] = shape_kernel<Kind>(p0[i], p1[i], p2[i], p3[i], h[i], x[i]);
}
}  // namespace

void CompiledEngine::evaluate_leaves(const double* inputs) {
  for (auto& g : shape_groups_) {
    const std::size_t n = g.leaf.size();
    for (std::size_t i = 0; i < n; ++i) g.x[i] = inputs[g.input[i]];
    with_shape_kind(g.kind, [&](auto kind) {
      evaluate_group<decltype(kind)::value>(g.p0.data(), g.p1.data(), g.p2.data(), g.p3.data(),
                                            g.height.data(), g.x.data(), g.value.data(), n);
    });
    for (std::size_t i = 0; i < n; ++i) leaf_value_[g.leaf[i]] = g.value[i];
  }
  for (const auto i : other_leaves_) leaf_value_[i] = leaf_membership(leaves_[i], inputs);
  for (const auto i : hedged_leaves_) {
    const Leaf& leaf = leaves_[i];
    if (leaf.kind == Leaf::Kind::kDisabled) continue;  // 0, unhedged, as the reference
    double& d = leaf_value_[i];
    for (auto h = leaf.hedge_end; h-- > leaf.hedge_begin;) d = apply_hedge(hedges_[h], d);
  }
}

double CompiledEngine::rule_degree(const Block& b, std::size_t r) const {
  std::size_t top = 0;
  for (auto i = b.rule_begin[r]; i < b.rule_begin[r + 1]; ++i) {
    const Op& op = b.program[i];
    if (op.kind == Op::Kind::kLeaf) {
      stack_[top++] = leaf_value_[op.leaf];
    } else {
      --top;
      stack_[top - 1] = apply_norm(op.kind == Op::Kind::kAnd ? b.conjunction : b.disjunction,
                                   stack_[top - 1], stack_[top]);
    }
  }
  return stack_[0];
}

// Branch-free: whether the rule fires is data, so it selects rather than branches (a degree
// fires when is_gt(degree, 0), i.e. degree >= tolerance; NaN does not).
void CompiledEngine::trigger(const Block& b, std::size_t r, double degree) {
  const bool fires = degree >= kTolerance;
  double d = degree;  // hedges carry over to later conclusions, as in fuzzylite 6
  for (auto c = b.consequent_begin[r]; c < b.consequent_begin[r + 1]; ++c) {
    const Consequent& k = b.consequents[c];
    Output& out = outputs_[k.output];
    if (!out.enabled) continue;
    for (auto h = k.hedge_end; h-- > k.hedge_begin;) d = apply_hedge(hedges_[h], d);
    double& acc = term_degree_[out.term_base + k.term];
    const double aggregated = out.aggregation == Norm::kMaximum ? std::max(acc, d)
                              : out.aggregation == Norm::kNone
                                  ? acc + d
                                  : apply_norm(out.aggregation, acc, d);
    acc = pick(fires, aggregated, acc);
    OutputState& s = output_state_[k.output];
    s.fired = s.fired | fires;
    if (out.mode == Mode::kWeighted && !out.per_term) {
      s.sum += pick(fires, d * weighted_value(out, k.term, d), 0.0);
      s.weights += pick(fires, d, 0.0);
    }
  }
}

template <class Norm2>
void CompiledEngine::chain_degrees(const Block& b, Norm2 norm) {
  const std::size_t rules = b.weight.size(), length = b.chain;
  const std::uint32_t* leaves = b.chain_leaves.data();
  for (std::size_t r = 0; r < rules; ++r, leaves += length) {
    double d = leaf_value_[leaves[0]];
    for (std::size_t j = 1; j < length; ++j) d = norm(d, leaf_value_[leaves[j]]);
    rule_degree_[b.rule_base + r] = b.weight[r] * d;
  }
}

// Every rule's degree is known: each output term aggregates its rules' degrees, and each
// weighted output sums its rules in rule order, in registers and without branches.
void CompiledEngine::conclude_dense(const Block& b) {
  for (const auto& target : b.term_targets) {
    Output& out = outputs_[target.output];
    if (!out.enabled) continue;
    double acc = term_degree_[out.term_base + target.term];
    bool fired = false;
    for (auto i = target.begin; i < target.end; ++i) {
      const double d = rule_degree_[b.rule_base + b.target_rules[i]];
      const bool fires = d >= kTolerance;
      const double aggregated = out.aggregation == Norm::kMaximum ? std::max(acc, d)
                                : out.aggregation == Norm::kNone
                                    ? acc + d
                                    : apply_norm(out.aggregation, acc, d);
      acc = pick(fires, aggregated, acc);
      fired = fired | fires;
    }
    term_degree_[out.term_base + target.term] = acc;
    output_state_[target.output].fired = output_state_[target.output].fired | fired;
  }
  for (const auto& target : b.weighted_targets) {
    const Output& out = outputs_[target.output];
    if (!out.enabled) continue;
    double sum = 0.0, weights = 0.0;
    for (auto i = target.begin; i < target.end; ++i) {
      const double d = rule_degree_[b.rule_base + b.target_rules[i]];
      const bool fires = d >= kTolerance;
      sum += pick(fires, d * weighted_value(out, b.target_terms[i], d), 0.0);
      weights += pick(fires, d, 0.0);
    }
    OutputState& s = output_state_[target.output];
    s.sum += sum;
    s.weights += weights;
  }
}

void CompiledEngine::run_block(const Block& b) {
  if (b.has_grid) {
    run_grid(b);
    return;
  }
  if (b.chain > 0) {
    const Norm n = b.chain_norm;
    if (n == Norm::kMinimum)
      chain_degrees(b, [](double x, double y) { return std::min(x, y); });
    else if (n == Norm::kAlgebraicProduct)
      chain_degrees(b, [](double x, double y) { return x * y; });
    else if (n == Norm::kMaximum)
      chain_degrees(b, [](double x, double y) { return std::max(x, y); });
    else
      chain_degrees(b, [n](double x, double y) { return apply_norm(n, x, y); });
    if (b.dense) {
      conclude_dense(b);
    } else {
      for (std::size_t r = 0; r < b.weight.size(); ++r)
        trigger(b, r, rule_degree_[b.rule_base + r]);
    }
    return;
  }
  for (std::size_t r = 0; r + 1 < b.rule_begin.size(); ++r) {
    rule_degree_[b.rule_base + r] = b.weight[r] * rule_degree(b, r);
    trigger(b, r, rule_degree_[b.rule_base + r]);
  }
}

// Walks the cells whose every proposition has a non-zero degree (an odometer over the axes);
// the others cannot fire, since the conjunction of anything with zero is zero.
void CompiledEngine::run_grid(const Block& b) {
  const Grid& g = b.grid;
  const std::size_t axes = g.stride.size();
  std::fill_n(rule_degree_.begin() + static_cast<std::ptrdiff_t>(b.rule_base), b.weight.size(),
              0.0);
  std::uint32_t* count = odometer_.data();
  std::uint32_t* index = count + axes;
  std::uint32_t* cell = index + axes;
  for (std::size_t j = 0; j < axes; ++j) {
    count[j] = 0;
    for (auto k = g.axis_begin[j]; k < g.axis_begin[j + 1]; ++k) {
      if (leaf_value_[g.axis_leaves[k]] != 0.0) nonzero_[g.axis_begin[j] + count[j]++] = k;
    }
    if (count[j] == 0) return;
  }
  std::size_t j = 0;
  index[0] = 0;
  for (;;) {
    const std::uint32_t k = nonzero_[g.axis_begin[j] + index[j]];
    const double v = leaf_value_[g.axis_leaves[k]];
    const std::uint32_t here = (k - g.axis_begin[j]) * g.stride[j];
    prefix_[j] = j == 0 ? v : apply_norm(b.conjunction, prefix_[j - 1], v);
    cell[j] = j == 0 ? here : cell[j - 1] + here;
    if (j + 1 < axes) {
      index[++j] = 0;
      continue;
    }
    const std::uint32_t c = cell[j];
    for (auto i = g.cell_begin[c]; i < g.cell_begin[c + 1]; ++i) {
      const std::uint32_t r = g.cell_rules[i];
      rule_degree_[b.rule_base + r] = b.weight[r] * prefix_[j];
      trigger(b, r, rule_degree_[b.rule_base + r]);
    }
    while (++index[j] == count[j]) {
      if (j == 0) return;
      --j;
    }
  }
}

double CompiledEngine::weighted_value(const Output& out, std::size_t t, double w) const {
  const std::size_t o = static_cast<std::size_t>(&out - outputs_.data());
  const FlatTerm& term = output_terms_[out.term_base + t];
  if (!out.sugeno) return tsukamoto(engine_.outputs[o].terms[t], w, out.lo, out.hi);
  if (term.kind == TermKind::kLinear) return linear_value_[out.term_base + t];
  return term_value(term, w);
}

double CompiledEngine::defuzzify_weighted(std::size_t o) const {
  const Output& out = outputs_[o];
  const OutputState& s = output_state_[o];
  double sum = s.sum, weights = s.weights;
  if (out.per_term) {
    sum = weights = 0.0;
    for (std::uint32_t t = 0; t < out.term_count; ++t) {
      const double w = term_degree_[out.term_base + t];
      if (w == 0.0) continue;
      sum += w * weighted_value(out, t, w);
      weights += w;
    }
  }
  return out.weighted_average ? sum / weights : sum;
}

double CompiledEngine::aggregate_at(const Output& out, double x) const {
  double mu = 0.0;
  for (std::size_t j = 0; j < active_count_; ++j) {
    const auto t = active_[j];
    const double a = term_degree_[out.term_base + t];
    mu = std::max(mu,
                  apply_norm(out.implication, term_value(output_terms_[out.term_base + t], x), a));
  }
  return mu;
}

void CompiledEngine::aggregate_into_scratch(Output& out, std::uint32_t from, std::uint32_t to) {
  double* y = out.scratch.data();
  std::fill(y + from, y + to, 0.0);
  const auto n = static_cast<std::size_t>(out.resolution);
  with_implication(out.implication, [&](auto implication) {
    for (std::size_t j = 0; j < active_count_; ++j) {
      const auto t = active_[j];
      max_into(y, out.table.data() + t * n, std::max(from, out.first[t]), std::min(to, out.end[t]),
               term_degree_[out.term_base + t], implication);
    }
  });
}

// NOLINTNEXTLINE(readability-function-size): over 80 lines, to be split (issue 18, item 6)
double CompiledEngine::defuzzify_integral(Output& out) {
  if (out.plateaus && out.integral != Output::Integral::kBisector) {
    const std::size_t runs = out.run_begin.size() - 1;
    const double* degree = term_degree_.data() + out.term_base;
    double area = 0.0, xc = 0.0;
    MaximumScan scan(out.lo, out.hi);
    const auto kind = out.integral == Output::Integral::kSmallest  ? Maximum::kSmallest
                      : out.integral == Output::Integral::kLargest ? Maximum::kLargest
                                                                   : Maximum::kMean;
    with_implication(out.implication, [&](auto implication) {
      for (std::size_t r = 0; r < runs; ++r) {
        // A term that did not fire has degree 0, and any t-norm with 0 is 0.
        double v = 0.0;
        for (auto k = out.run_terms_begin[r]; k < out.run_terms_begin[r + 1]; ++k)
          v = std::max(v, implication(out.run_term_value[k], degree[out.run_terms[k]]));
        const auto b = out.run_begin[r], e = out.run_begin[r + 1];
        if (out.integral == Output::Integral::kCentroid) {
          area += v * (e - b);
          xc += v * out.run_sum_x[r];
        } else {
          scan.run(kind, v, out.x[b], out.x[e - 1]);
        }
      }
    });
    return out.integral == Output::Integral::kCentroid ? xc / area : scan.result(kind);
  }
  const auto n = static_cast<std::size_t>(out.resolution);
  active_count_ = 0;
  std::uint32_t from = static_cast<std::uint32_t>(out.resolution), to = 0;
  for (std::uint32_t t = 0; t < out.term_count; ++t) {
    if (term_degree_[out.term_base + t] > 0.0 && out.first[t] < out.end[t]) {
      active_[active_count_++] = t;
      from = std::min(from, out.first[t]);
      to = std::max(to, out.end[t]);
    }
  }
  from = std::min(from, to);
  if (out.integral == Output::Integral::kBisector) {
    return sampled_bisector(out.resolution, out.lo, out.hi, out.dx,
                            [&](double x) { return aggregate_at(out, x); });
  }
  if (out.integral == Output::Integral::kCentroid) {
    double area = 0.0, xc = 0.0;
    const double* tables[kFusedTerms];
    double degrees[kFusedTerms];
    const std::size_t k = active_count_;
    for (std::size_t j = 0; j < k && j < kFusedTerms; ++j) {
      tables[j] = out.table.data() + active_[j] * n;
      degrees[j] = term_degree_[out.term_base + active_[j]];
    }
    const double* x = out.x.data();
    const auto fused = [&](auto implication_tag) {
      using I = decltype(implication_tag);
      switch (k) {
        case 0:
          break;
        case 1:
          if (wide_)
            centroid_sums<1, I, V4>(tables, degrees, x, from, to, area, xc);
          else
            centroid_sums<1, I, V2>(tables, degrees, x, from, to, area, xc);
          break;
        case 2:
          if (wide_)
            centroid_sums<2, I, V4>(tables, degrees, x, from, to, area, xc);
          else
            centroid_sums<2, I, V2>(tables, degrees, x, from, to, area, xc);
          break;
        case 3:
          if (wide_)
            centroid_sums<3, I, V4>(tables, degrees, x, from, to, area, xc);
          else
            centroid_sums<3, I, V2>(tables, degrees, x, from, to, area, xc);
          break;
        case 4:
          if (wide_)
            centroid_sums<4, I, V4>(tables, degrees, x, from, to, area, xc);
          else
            centroid_sums<4, I, V2>(tables, degrees, x, from, to, area, xc);
          break;
        default:
          aggregate_into_scratch(out, from, to);
          sums_of(out.scratch.data(), x, from, to, area, xc);
      }
    };
    if (out.implication == Norm::kMinimum) {
      fused(MinimumImplication{});
    } else if (out.implication == Norm::kAlgebraicProduct) {
      fused(ProductImplication{});
    } else if (k <= kFusedTerms) {
      with_implication(out.implication, [&](auto implication) {
        centroid_sums_scalar(tables, degrees, k, x, from, to, implication, area, xc);
      });
    } else {
      aggregate_into_scratch(out, from, to);
      sums_of(out.scratch.data(), x, from, to, area, xc);
    }
    return xc / area;
  }
  aggregate_into_scratch(out, 0, static_cast<std::uint32_t>(n));
  const auto kind = out.integral == Output::Integral::kSmallest  ? Maximum::kSmallest
                    : out.integral == Output::Integral::kLargest ? Maximum::kLargest
                                                                 : Maximum::kMean;
  return sampled_maximum(kind, out.resolution, out.lo, out.hi, out.dx,
                         [&](int i, double) { return out.scratch[static_cast<std::size_t>(i)]; });
}

double CompiledEngine::rule_activation(std::size_t block, std::size_t r) const {
  for (const auto& b : blocks_) {
    if (b.model_index == block) return rule_degree_[b.rule_base + r];
  }
  return 0.0;
}

void CompiledEngine::prepare_batch() {
  batchable_ = true;
  for (const auto& b : blocks_) batchable_ = batchable_ && b.chain > 0 && b.dense;
  for (const auto& out : outputs_) {
    batchable_ =
        batchable_ && (out.aggregation == Norm::kMaximum || out.aggregation == Norm::kNone);
  }
  if (!batchable_) return;
  std::size_t rules = 0, terms = 0;
  for (const auto& b : blocks_) rules = std::max(rules, b.weight.size());
  rules = std::min<std::size_t>(rules, 1);  // batch_block keeps one rule's degrees at a time
  for (const auto& out : outputs_) terms += out.term_count;
  batch_x_.assign(engine_.inputs.size() * kBatch, 0.0);
  batch_leaf_.assign(leaves_.size() * kBatch, 0.0);
  batch_degree_.assign(rules * kBatch, 0.0);
  batch_term_.assign(terms * kBatch, 0.0);
  batch_sum_.assign(outputs_.size() * kBatch, 0.0);
  batch_weights_.assign(outputs_.size() * kBatch, 0.0);
  batch_fired_.assign(outputs_.size() * kBatch, 0);
  batch_value_.assign(kBatch, 0.0);
  batch_scan_.assign(5 * kBatch, 0.0);
}

namespace {
template <TermKind Kind>
void batch_group(const double* p, double h, const double* x, double* out, std::size_t rows) {
  const double p0 = p[0], p1 = p[1], p2 = p[2], p3 = p[3];
#pragma omp simd
  for (std::size_t r = 0; r < rows; ++r) out[r] = shape_kernel<Kind>(p0, p1, p2, p3, h, x[r]);
}
}  // namespace

// Every leaf for every row: one vector loop across rows per leaf.
void CompiledEngine::batch_leaves(std::size_t rows) {
  for (const auto& g : shape_groups_) {
    for (std::size_t i = 0; i < g.leaf.size(); ++i) {
      const double p[4] = {g.p0[i], g.p1[i], g.p2[i], g.p3[i]};
      const double* x = batch_x_.data() + g.input[i] * kBatch;
      double* out = batch_leaf_.data() + g.leaf[i] * kBatch;
      with_shape_kind(g.kind, [&](auto kind) {
        batch_group<decltype(kind)::value>(p, g.height[i], x, out, rows);
      });
    }
  }
  for (const auto i : other_leaves_) {
    const Leaf& leaf = leaves_[i];
    double* out = batch_leaf_.data() + i * kBatch;
    for (std::size_t r = 0; r < rows; ++r) {
      out[r] = leaf.kind == Leaf::Kind::kDisabled ? 0.0
               : leaf.kind == Leaf::Kind::kAny
                   ? 1.0
                   : term_value(leaf.term, batch_x_[leaf.input * kBatch + r]);
    }
  }
  for (const auto i : hedged_leaves_) {
    const Leaf& leaf = leaves_[i];
    if (leaf.kind == Leaf::Kind::kDisabled) continue;
    double* out = batch_leaf_.data() + i * kBatch;
    for (std::size_t r = 0; r < rows; ++r) {
      for (auto h = leaf.hedge_end; h-- > leaf.hedge_begin;)
        out[r] = apply_hedge(hedges_[h], out[r]);
    }
  }
}

// A dense chain block for every row, a rule at a time: its degrees across the chunk's rows
// (one vector loop), then each of its conclusions applied while they are still in L1.
void CompiledEngine::batch_block(const Block& b, std::size_t rows) {
  const std::size_t n_rules = b.weight.size(), length = b.chain;
  const Norm norm = b.chain_norm;
  double* d = batch_degree_.data();
  for (std::size_t r = 0; r < n_rules; ++r) {
    const std::uint32_t* leaves = b.chain_leaves.data() + r * length;
    const double w = b.weight[r];
    const double* l0 = batch_leaf_.data() + leaves[0] * kBatch;
    if (length == 1) {
#pragma omp simd
      for (std::size_t k = 0; k < rows; ++k) d[k] = w * l0[k];
    } else if (length == 3 && norm == Norm::kMinimum) {  // the paper's rules, in one pass
      const double* l1 = batch_leaf_.data() + leaves[1] * kBatch;
      const double* l2 = batch_leaf_.data() + leaves[2] * kBatch;
#pragma omp simd
      for (std::size_t k = 0; k < rows; ++k) d[k] = w * min_of(min_of(l0[k], l1[k]), l2[k]);
    } else {
      const double* l1 = batch_leaf_.data() + leaves[1] * kBatch;
      for (std::size_t k = 0; k < rows; ++k) d[k] = apply_norm(norm, l0[k], l1[k]);
      for (std::size_t j = 2; j < length; ++j) {
        const double* v = batch_leaf_.data() + leaves[j] * kBatch;
        for (std::size_t k = 0; k < rows; ++k) d[k] = apply_norm(norm, d[k], v[k]);
      }
#pragma omp simd
      for (std::size_t k = 0; k < rows; ++k) d[k] = w * d[k];
    }
    for (auto c = b.consequent_begin[r]; c < b.consequent_begin[r + 1]; ++c) {
      const Consequent& con = b.consequents[c];
      const Output& out = outputs_[con.output];
      if (!out.enabled) continue;
      if (out.mode == Mode::kWeighted && !out.per_term) {
        // Summed per rule, in rule order; its terms' aggregates are not needed per row.
        double* sum = batch_sum_.data() + con.output * kBatch;
        double* weights = batch_weights_.data() + con.output * kBatch;
        const FlatTerm& term = output_terms_[out.term_base + con.term];
        if (out.sugeno && term.kind == TermKind::kConstant) {
          const double z = params_[term.offset];
          // A rule that did not fire adds 0 · z = +0 (z is finite): the same sums as adding
          // nothing, written without a second select so that every target vectorises it.
#pragma omp simd
          for (std::size_t k = 0; k < rows; ++k) {
            const double fired = pick(d[k] >= kTolerance, d[k], 0.0);
            sum[k] += fired * z;
            weights[k] += fired;
          }
          continue;
        }
        for (std::size_t k = 0; k < rows; ++k) {
          if (term.kind == TermKind::kLinear) {
            double v = 0.0;
            const double* p = params_.data() + term.offset;
            const std::size_t n_in = engine_.inputs.size();
            for (std::size_t j = 0; j < n_in && j < term.count; ++j)
              v += p[j] * batch_x_[j * kBatch + k];
            if (term.count > n_in) v += p[term.count - 1];
            linear_value_[out.term_base + con.term] = v;
          }
          const bool fires = d[k] >= kTolerance;
          const double z = weighted_value(out, con.term, d[k]);
          sum[k] += pick(fires, d[k] * z, 0.0);
          weights[k] += pick(fires, d[k], 0.0);
        }
        continue;
      }
      double* acc = batch_term_.data() + (out.term_base + con.term) * kBatch;
      if (out.aggregation == Norm::kMaximum) {
#pragma omp simd
        for (std::size_t k = 0; k < rows; ++k)
          acc[k] = max_of(acc[k], pick(d[k] >= kTolerance, d[k], 0.0));
      } else {
#pragma omp simd
        for (std::size_t k = 0; k < rows; ++k) acc[k] += pick(d[k] >= kTolerance, d[k], 0.0);
      }
    }
  }
}

void CompiledEngine::infer_batch_body(const double* inputs, std::size_t rows, double* defuzzified,
                                      unsigned char* fired) {
  const std::size_t n_in = engine_.inputs.size(), n_out = outputs_.size();
  for (std::size_t begin = 0; begin < rows; begin += kBatch) {
    const std::size_t m = std::min(kBatch, rows - begin);
    for (std::size_t i = 0; i < n_in; ++i) {
      for (std::size_t k = 0; k < m; ++k) batch_x_[i * kBatch + k] = inputs[(begin + k) * n_in + i];
    }
    batch_leaves(m);
    std::fill(batch_term_.begin(), batch_term_.end(), 0.0);
    std::fill(batch_sum_.begin(), batch_sum_.end(), 0.0);
    std::fill(batch_weights_.begin(), batch_weights_.end(), 0.0);
    std::fill(batch_fired_.begin(), batch_fired_.end(), 0);
    for (const auto& b : blocks_) batch_block(b, m);
    // An output fired where one of its terms was activated, or (summing per rule) where its
    // rules' weights add up to more than zero: a firing degree is >= tolerance.
    for (std::size_t o = 0; o < n_out; ++o) {
      const Output& out = outputs_[o];
      unsigned char* f = batch_fired_.data() + o * kBatch;
      if (out.mode == Mode::kWeighted && !out.per_term) {
        const double* w = batch_weights_.data() + o * kBatch;
        for (std::size_t k = 0; k < m; ++k) f[k] = static_cast<unsigned char>(w[k] > 0.0);
        continue;
      }
      for (std::uint32_t t = 0; t < out.term_count; ++t) {
        const double* acc = batch_term_.data() + (out.term_base + t) * kBatch;
        for (std::size_t k = 0; k < m; ++k)
          f[k] = static_cast<unsigned char>(f[k] | (acc[k] > 0.0));
      }
    }
    for (std::size_t o = 0; o < n_out; ++o) {
      batch_defuzzify(o, m, batch_value_.data());
      const unsigned char* f = batch_fired_.data() + o * kBatch;
      const bool has_defuzzifier = outputs_[o].mode != Mode::kNone;
      for (std::size_t k = 0; k < m; ++k) {
        defuzzified[(begin + k) * n_out + o] = batch_value_[k];
        fired[(begin + k) * n_out + o] = static_cast<unsigned char>(f[k] != 0 && has_defuzzifier);
      }
    }
  }
  // term_activation() describes the last row, as after process() on it.
  if (rows > 0) infer(inputs + (rows - 1) * n_in);
}

void CompiledEngine::batch_defuzzify(std::size_t o, std::size_t rows, double* value) {
  Output& out = outputs_[o];
  const double* sum = batch_sum_.data() + o * kBatch;
  const double* weights = batch_weights_.data() + o * kBatch;
  if (out.mode == Mode::kWeighted && !out.per_term) {
    if (out.weighted_average) {
#pragma omp simd
      for (std::size_t k = 0; k < rows; ++k) value[k] = sum[k] / weights[k];
    } else {
      for (std::size_t k = 0; k < rows; ++k) value[k] = sum[k];
    }
    return;
  }
  if (out.mode == Mode::kIntegral && out.plateaus && out.integral != Output::Integral::kBisector) {
    batch_plateaus(out, rows, value);
    return;
  }
  if (out.mode == Mode::kIntegral && out.integral == Output::Integral::kCentroid &&
      out.term_count <= 2 && out.term_count > 0 &&
      (out.implication == Norm::kMinimum || out.implication == Norm::kAlgebraicProduct)) {
    if (out.implication == Norm::kMinimum)
      if (wide_)
        batch_centroid<MinimumImplication, V4>(out, rows, value);
      else
        batch_centroid<MinimumImplication, V2>(out, rows, value);
    else if (wide_)
      batch_centroid<ProductImplication, V4>(out, rows, value);
    else
      batch_centroid<ProductImplication, V2>(out, rows, value);
    return;
  }
  // Row by row: the integral ones scan their sample tables.
  const unsigned char* fired = batch_fired_.data() + o * kBatch;
  OutputState& s = output_state_[o];
  for (std::size_t k = 0; k < rows; ++k) {
    value[k] = kNaN;
    if (!fired[k]) continue;
    s.sum = sum[k];
    s.weights = weights[k];
    for (std::uint32_t t = 0; t < out.term_count; ++t)
      term_degree_[out.term_base + t] = batch_term_[(out.term_base + t) * kBatch + k];
    value[k] = out.mode == Mode::kWeighted   ? defuzzify_weighted(o)
               : out.mode == Mode::kIntegral ? defuzzify_integral(out)
                                             : kNaN;
  }
}

// Centroid of an output with one or two terms for every row at once: eight rows in vector
// lanes walk the whole sample table together (a term that did not fire has degree 0, so it
// adds nothing), with the sums in registers.
template <class Implication, class V>
void CompiledEngine::batch_centroid(const Output& out, std::size_t rows, double* value) {
  // Eight rows per step, in 8 / L vectors of L lanes; each lane is one row, whose sums run over
  // the samples in order (so the width does not change a bit).
  constexpr std::size_t L = kLanes<V>, N = 8 / L;
  const std::size_t n = static_cast<std::size_t>(out.resolution);
  const double* t0 = out.table.data();
  const double* t1 = out.term_count > 1 ? out.table.data() + n : t0;
  const double* d0 = batch_term_.data() + out.term_base * kBatch;
  const double* d1 = out.term_count > 1 ? d0 + kBatch : d0;
  const double* x = out.x.data();
  const bool two = out.term_count > 1;
  for (std::size_t base = 0; base < rows; base += 8) {  // past `rows`: stale lanes, unread
    V a[N], b[N], area[N], xc[N];
    for (std::size_t q = 0; q < N; ++q) {
      a[q] = load_v<V>(d0 + base + q * L);
      b[q] = load_v<V>(d1 + base + q * L);
      area[q] = xc[q] = splat_v<V>(0.0);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const V m0 = splat_v<V>(t0[i]), m1 = splat_v<V>(t1[i]), xi = splat_v<V>(x[i]);
      for (std::size_t q = 0; q < N; ++q) {
        V y = Implication::apply(m0, a[q]);
        if (two) y = max_v(y, Implication::apply(m1, b[q]));
        area[q] += y;
        xc[q] += y * xi;
      }
    }
    double area_of[8], xc_of[8];
    std::memcpy(area_of, area, sizeof area_of);
    std::memcpy(xc_of, xc, sizeof xc_of);
    for (std::size_t k = 0; k < 8 && base + k < rows; ++k) value[base + k] = xc_of[k] / area_of[k];
  }
}

// A piecewise-constant output for every row at once: each run's aggregated value across rows,
// then MaximumScan's (or the centroid's) step with the rows in vector lanes.
// NOLINTNEXTLINE(readability-function-size): over 80 lines, to be split (issue 18, item 6)
void CompiledEngine::batch_plateaus(const Output& out, std::size_t rows, double* value) {
  const std::size_t runs = out.run_begin.size() - 1;
  double* v = batch_scan_.data();
  double* ymax = v + kBatch;
  double* x_small = ymax + kBatch;
  double* x_large = x_small + kBatch;
  double* same = x_large + kBatch;  // 0 or 1
  const bool centroid = out.integral == Output::Integral::kCentroid;
  const auto kind = out.integral == Output::Integral::kSmallest  ? Maximum::kSmallest
                    : out.integral == Output::Integral::kLargest ? Maximum::kLargest
                                                                 : Maximum::kMean;
  for (std::size_t k = 0; k < rows; ++k) {
    ymax[k] = centroid ? 0.0 : -1.0;       // centroid: area
    x_small[k] = centroid ? 0.0 : out.lo;  // centroid: Σ x·y
    x_large[k] = out.hi;
    same[k] = 0.0;
  }
  with_implication(out.implication, [&](auto implication) {
    for (std::size_t r = 0; r < runs; ++r) {
      // The run's aggregate per row: none of the terms (0), one of them, or their maximum.
      const auto first = out.run_terms_begin[r], last = out.run_terms_begin[r + 1];
      if (first == last) {
        if (r > 0 && out.run_terms_begin[r - 1] == out.run_terms_begin[r]) {
          // still zero from the run before
        } else {
          std::fill(v, v + rows, 0.0);
        }
      } else {
        const double c = out.run_term_value[first];
        const double* degree = batch_term_.data() + (out.term_base + out.run_terms[first]) * kBatch;
#pragma omp simd
        for (std::size_t k = 0; k < rows; ++k) v[k] = implication(c, degree[k]);
      }
      for (auto i = first + 1; i < last; ++i) {
        const double c = out.run_term_value[i];
        const double* degree = batch_term_.data() + (out.term_base + out.run_terms[i]) * kBatch;
#pragma omp simd
        for (std::size_t k = 0; k < rows; ++k) v[k] = max_of(v[k], implication(c, degree[k]));
      }
      const auto b = out.run_begin[r], e = out.run_begin[r + 1];
      const double xf = out.x[b], xl = out.x[e - 1], count = e - b, sum_x = out.run_sum_x[r];
      if (centroid) {
#pragma omp simd
        for (std::size_t k = 0; k < rows; ++k) {
          ymax[k] += v[k] * count;
          x_small[k] += v[k] * sum_x;
        }
        continue;
      }
      // MaximumScan::run, lane by lane, one loop per kind so that each vectorises.
      if (kind == Maximum::kSmallest) {
#pragma omp simd
        for (std::size_t k = 0; k < rows; ++k) {
          const double y = v[k], top = ymax[k];
          const bool gt = y - top >= kTolerance;
          x_small[k] = gt ? xf : x_small[k];
          ymax[k] = gt ? y : top;
        }
      } else if (kind == Maximum::kLargest) {
#pragma omp simd
        for (std::size_t k = 0; k < rows; ++k) {
          const double y = v[k], top = ymax[k];
          const bool ge = (y - top > -kTolerance) | (y == top);
          x_large[k] = ge ? xl : x_large[k];
          ymax[k] = ge ? y : top;
        }
      } else {
#pragma omp simd
        for (std::size_t k = 0; k < rows; ++k) {
          const double y = v[k], top = ymax[k], on = same[k];
          const double gt = y - top >= kTolerance ? 1.0 : 0.0;
          const double eq = ((y == top) | (std::fabs(y - top) < kTolerance)) ? 1.0 : 0.0;
          const double extend = (1.0 - gt) * on * eq;  // 0 or 1
          const double below = (1.0 - gt) * (1.0 - extend) * (y < top ? 1.0 : 0.0);
          x_small[k] = gt > 0.5 ? xf : x_small[k];
          x_large[k] = gt + extend > 0.5 ? xl : x_large[k];
          ymax[k] = gt > 0.5 ? y : top;
          same[k] = gt + on * (1.0 - below) > 0.5 ? 1.0 : 0.0;
        }
      }
    }
  });
  for (std::size_t k = 0; k < rows; ++k) {
    value[k] = centroid                     ? x_small[k] / ymax[k]
               : kind == Maximum::kSmallest ? x_small[k]
               : kind == Maximum::kLargest  ? x_large[k]
                                            : 0.5 * (x_large[k] + x_small[k]);
  }
}

void CompiledEngine::infer_body(const double* inputs) {
  evaluate_leaves(inputs);
  std::fill(term_degree_.begin(), term_degree_.end(), 0.0);
  const std::size_t n_inputs = engine_.inputs.size();
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    output_state_[o] = OutputState{};
    const Output& out = outputs_[o];
    if (out.mode != Mode::kWeighted) continue;
    for (std::uint32_t t = 0; t < out.term_count; ++t) {
      const FlatTerm& term = output_terms_[out.term_base + t];
      if (term.kind != TermKind::kLinear) continue;
      const double* p = params_.data() + term.offset;
      double v = 0.0;
      for (std::size_t i = 0; i < n_inputs && i < term.count; ++i) v += p[i] * inputs[i];
      if (term.count > n_inputs) v += p[term.count - 1];
      linear_value_[out.term_base + t] = v;
    }
  }
  for (const auto& b : blocks_) run_block(b);
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    OutputState& s = output_state_[o];
    if (!s.fired) continue;
    switch (outputs_[o].mode) {
      case Mode::kWeighted:
        s.value = defuzzify_weighted(o);
        break;
      case Mode::kIntegral:
        s.value = defuzzify_integral(outputs_[o]);
        break;
      case Mode::kNaN:
        s.value = kNaN;
        break;
      case Mode::kNone:
        s.fired = false;  // no defuzzifier: the output keeps its default
        break;
    }
  }
}

}  // namespace pfnav::fuzzy::detail

namespace pfnav::fuzzy::detail {

// The entry points per instruction set (kernel_path.hpp): each inlines its body and everything
// the body calls here, compiled for its target.
PFNAV_KERNEL_BASELINE void CompiledEngine::infer_baseline(const double* inputs) {
  infer_body(inputs);
}
PFNAV_KERNEL_BASELINE void CompiledEngine::infer_batch_baseline(const double* inputs,
                                                                std::size_t rows,
                                                                double* defuzzified,
                                                                unsigned char* fired) {
  infer_batch_body(inputs, rows, defuzzified, fired);
}
PFNAV_KERNEL_V3 void CompiledEngine::infer_v3(const double* inputs) {
  infer_body(inputs);
}
PFNAV_KERNEL_V3 void CompiledEngine::infer_batch_v3(const double* inputs, std::size_t rows,
                                                    double* defuzzified, unsigned char* fired) {
  infer_batch_body(inputs, rows, defuzzified, fired);
}
PFNAV_KERNEL_V4 void CompiledEngine::infer_v4(const double* inputs) {
  infer_body(inputs);
}
PFNAV_KERNEL_V4 void CompiledEngine::infer_batch_v4(const double* inputs, std::size_t rows,
                                                    double* defuzzified, unsigned char* fired) {
  infer_batch_body(inputs, rows, defuzzified, fired);
}

}  // namespace pfnav::fuzzy::detail
