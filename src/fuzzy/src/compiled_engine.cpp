// The compiled evaluator's lowering: an Engine checked for what the fast path supports, then
// flattened into terms, leaves, rule blocks (chains or grids) and output tables. The inference
// that runs on them is compiled_kernels.cpp's.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

#include "compiled_engine.hpp"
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

}  // namespace pfnav::fuzzy::detail
