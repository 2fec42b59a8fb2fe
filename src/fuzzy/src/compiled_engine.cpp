#include "compiled_engine.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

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
std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}
Norm norm_named(const std::string& name) {
  Norm n = Norm::kNone;
  norm_from_name(name, n);
  return n;
}

// Σ y_i and Σ y_i·x_i over samples from..to of the maximum of K terms, each clipped (or
// scaled) at its degree: tables are zero outside a term's support, so one pass over the union
// of the supports is exact. (Indices are size_t and the spans start at zero so that the loop
// vectorises without gathers.)
template <int K, class Implication>
void centroid_sums(const double* const* tables, const double* degrees, const double* x,
                   std::uint32_t from, std::uint32_t to, Implication implication, double& area,
                   double& xc) {
  const double* t[K];
  double a[K];
  for (int k = 0; k < K; ++k) {
    t[k] = tables[k] + from;
    a[k] = degrees[k];
  }
  const double* xs = x + from;
  const std::size_t n = to > from ? to - from : 0;
  double s = 0.0, sx = 0.0;
#pragma omp simd reduction(+ : s, sx)
  for (std::size_t i = 0; i < n; ++i) {
    double y = implication(t[0][i], a[0]);
    for (int k = 1; k < K; ++k) y = std::max(y, implication(t[k][i], a[k]));
    sx += y * xs[i];
    s += y;
  }
  area += s;
  xc += sx;
}

template <class Implication>
void max_into(double* scratch, const double* table, std::uint32_t from, std::uint32_t to, double a,
              Implication implication) {
  double* y = scratch + from;
  const double* t = table + from;
  const std::size_t n = to > from ? to - from : 0;
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) y[i] = std::max(y[i], implication(t[i], a));
}

void sums_of(const double* y, const double* x, std::uint32_t from, std::uint32_t to, double& area,
             double& xc) {
  const double* ys = y + from;
  const double* xs = x + from;
  const std::size_t n = to > from ? to - from : 0;
  double s = 0.0, sx = 0.0;
#pragma omp simd reduction(+ : s, sx)
  for (std::size_t i = 0; i < n; ++i) {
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
    f([](double m, double a) { return std::min(m, a); });
  else if (n == Norm::kAlgebraicProduct)
    f([](double m, double a) { return m * a; });
  else  // a term that did not fire (a = 0) contributes nothing, whatever the t-norm
    f([n](double m, double a) { return a > 0.0 ? apply_norm(n, m, a) : 0.0; });
}

}  // namespace

std::string CompiledEngine::unsupported_reason(const Engine& e, WeightedSemantics semantics) {
  for (const auto& v : e.inputs) {
    for (const auto& t : v.terms) {
      if (t.kind == TermKind::kFunction || t.kind == TermKind::kLinear)
        return "input '" + v.name + "' has a " + term_kind_name(t.kind) + " term";
    }
  }
  for (const auto& block : e.rule_blocks) {
    if (!block.enabled) continue;
    const auto activation = trimmed(block.activation);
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

CompiledEngine::CompiledEngine(const Engine& engine, WeightedSemantics semantics)
    : engine_(engine) {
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
  for (const auto& block : engine.rule_blocks) {
    if (block.enabled) compile_block(block);
  }
  leaf_value_.assign(leaves_.size(), 0.0);
  group_leaves();
  std::size_t terms = 0;
  for (const auto& out : outputs_) terms = std::max<std::size_t>(terms, out.term_count);
  active_.reserve(terms);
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
    if (!p.any && l.kind != Leaf::Kind::kAny && l.input == p.variable && leaf_term_[i] == p.term)
      return i;
  }
  Leaf leaf{};
  leaf.kind = Leaf::Kind::kAny;
  if (!p.any) {
    const auto& v = engine_.inputs[p.variable];
    leaf.kind = v.enabled ? Leaf::Kind::kMembership : Leaf::Kind::kDisabled;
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
  degrees_.resize(std::max(degrees_.size(), rules));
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
    const auto run = [&](auto kernel) {
      kernel(g.p0.data(), g.p1.data(), g.p2.data(), g.p3.data(), g.height.data(), g.x.data(),
             g.value.data(), n);
    };
    switch (g.kind) {
      case TermKind::kTriangle:
        run(evaluate_group<TermKind::kTriangle>);
        break;
      case TermKind::kTrapezoid:
        run(evaluate_group<TermKind::kTrapezoid>);
        break;
      case TermKind::kRectangle:
        run(evaluate_group<TermKind::kRectangle>);
        break;
      case TermKind::kSShape:
        run(evaluate_group<TermKind::kSShape>);
        break;
      case TermKind::kZShape:
        run(evaluate_group<TermKind::kZShape>);
        break;
      default:
        run(evaluate_group<TermKind::kPiShape>);
    }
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
    degrees_[r] = b.weight[r] * d;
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
      const double d = degrees_[b.target_rules[i]];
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
      const double d = degrees_[b.target_rules[i]];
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
      for (std::size_t r = 0; r < b.weight.size(); ++r) trigger(b, r, degrees_[r]);
    }
    return;
  }
  for (std::size_t r = 0; r + 1 < b.rule_begin.size(); ++r)
    trigger(b, r, b.weight[r] * rule_degree(b, r));
}

// Walks the cells whose every proposition has a non-zero degree (an odometer over the axes);
// the others cannot fire, since the conjunction of anything with zero is zero.
void CompiledEngine::run_grid(const Block& b) {
  const Grid& g = b.grid;
  const std::size_t axes = g.stride.size();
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
      trigger(b, r, b.weight[r] * prefix_[j]);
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
  for (const auto t : active_) {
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
    for (const auto t : active_) {
      max_into(y, out.table.data() + t * n, std::max(from, out.first[t]), std::min(to, out.end[t]),
               term_degree_[out.term_base + t], implication);
    }
  });
}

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
  active_.clear();
  std::uint32_t from = static_cast<std::uint32_t>(out.resolution), to = 0;
  for (std::uint32_t t = 0; t < out.term_count; ++t) {
    if (term_degree_[out.term_base + t] > 0.0 && out.first[t] < out.end[t]) {
      active_.push_back(t);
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
    const std::size_t k = active_.size();
    for (std::size_t j = 0; j < k && j < kFusedTerms; ++j) {
      tables[j] = out.table.data() + active_[j] * n;
      degrees[j] = term_degree_[out.term_base + active_[j]];
    }
    with_implication(out.implication, [&](auto implication) {
      const double* x = out.x.data();
      switch (k) {
        case 0:
          break;
        case 1:
          centroid_sums<1>(tables, degrees, x, from, to, implication, area, xc);
          break;
        case 2:
          centroid_sums<2>(tables, degrees, x, from, to, implication, area, xc);
          break;
        case 3:
          centroid_sums<3>(tables, degrees, x, from, to, implication, area, xc);
          break;
        case 4:
          centroid_sums<4>(tables, degrees, x, from, to, implication, area, xc);
          break;
        default:
          aggregate_into_scratch(out, from, to);
          sums_of(out.scratch.data(), x, from, to, area, xc);
      }
    });
    return xc / area;
  }
  aggregate_into_scratch(out, 0, static_cast<std::uint32_t>(n));
  const auto kind = out.integral == Output::Integral::kSmallest  ? Maximum::kSmallest
                    : out.integral == Output::Integral::kLargest ? Maximum::kLargest
                                                                 : Maximum::kMean;
  return sampled_maximum(kind, out.resolution, out.lo, out.hi, out.dx,
                         [&](int i, double) { return out.scratch[static_cast<std::size_t>(i)]; });
}

void CompiledEngine::infer(const double* inputs) {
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
