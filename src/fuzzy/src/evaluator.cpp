#include "pfnav/fuzzy/evaluator.hpp"

#include "compiled_engine.hpp"
#include "function_slot.hpp"
#include "name_table.hpp"
#include "sampled_defuzzifiers.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pfnav::fuzzy {

Evaluator::Evaluator(Engine engine, const std::string& file, WeightedSemantics semantics,
                     Execution execution, KernelPath kernels)
    : engine_(std::move(engine)), semantics_(semantics) {
  if (kernels == KernelPath::kAuto) kernels = best_kernel_path();
  if (!kernel_path_available(kernels)) {
    throw std::invalid_argument(std::string("the ") + kernel_path_name(kernels) +
                                " kernels are not available on this CPU or in this build");
  }
  compile(file);
  fast_path_note_ = detail::CompiledEngine::unsupported_reason(engine_, semantics_);
  if (execution == Execution::kReference) {
    fast_path_note_ = "the reference evaluator was asked for";
  } else if (fast_path_note_.empty()) {
    fast_ = std::make_unique<detail::CompiledEngine>(engine_, semantics_, kernels);
    kernel_path_ = kernels;
  }
}
Evaluator::~Evaluator() = default;

std::optional<std::size_t> Evaluator::find_input(const std::string& name) const {
  for (std::size_t i = 0; i < engine_.inputs.size(); ++i) {
    if (engine_.inputs[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> Evaluator::find_output(const std::string& name) const {
  for (std::size_t i = 0; i < engine_.outputs.size(); ++i) {
    if (engine_.outputs[i].name == name) return i;
  }
  return std::nullopt;
}

void Evaluator::set_input(std::size_t i, double value) {
  const auto& v = engine_.inputs[i];
  if (v.lock_range && !std::isnan(value)) value = std::clamp(value, v.minimum, v.maximum);
  input_values_[i] = value;
}

double Evaluator::term_membership(const Term& t, double x) const {
  if (t.kind == TermKind::kLinear) {
    double result = 0.0;
    const std::size_t n = engine_.inputs.size();
    for (std::size_t i = 0; i < n && i < t.parameters.size(); ++i)
      result += t.parameters[i] * input_values_[i];
    if (t.parameters.size() > n) result += t.parameters.back();
    return result;
  }
  if (t.kind == TermKind::kFunction) {
    function_x_ = x;
    return functions_[static_cast<std::size_t>(t.parameters[0])]->parser.Eval();
  }
  return membership(t, x);
}

double Evaluator::term_activation(std::size_t o, std::size_t term) const {
  if (last_fast_) return fast_->term_activation(o, term);
  double result = 0.0;
  for (const auto& a : activated_[o]) {
    if (a.term != term) continue;
    result = aggregation_[o] == Norm::kNone ? result + a.degree
                                            : apply_norm(aggregation_[o], result, a.degree);
  }
  return result;
}

double Evaluator::proposition_degree(const CompiledProposition& p) const {
  // A disabled variable's propositions are 0 before any hedge, even `any` (fuzzylite 6).
  const bool enabled =
      p.output ? engine_.outputs[p.variable].enabled : engine_.inputs[p.variable].enabled;
  if (!enabled) return 0.0;
  double result;
  if (p.any) {
    result = 1.0;
  } else if (!p.output) {
    result = term_membership(engine_.inputs[p.variable].terms[p.term], input_values_[p.variable]);
  } else {
    // An output in an antecedent: the degree its term has been activated with so far.
    result = term_activation(p.variable, p.term);
  }
  for (auto it = p.hedges.rbegin(); it != p.hedges.rend(); ++it) result = apply_hedge(*it, result);
  return result;
}

double Evaluator::antecedent_degree(const Rule& rule, const std::vector<CompiledProposition>& props,
                                    int node, const CompiledBlock& block) const {
  const auto& e = rule.antecedent[static_cast<std::size_t>(node)];
  if (e.kind == Expression::Kind::kProposition)
    return proposition_degree(props[static_cast<std::size_t>(node)]);
  const double a = antecedent_degree(rule, props, e.left, block);
  const double b = antecedent_degree(rule, props, e.right, block);
  return apply_norm(e.kind == Expression::Kind::kAnd ? block.conjunction : block.disjunction, a, b);
}

double Evaluator::output_membership(std::size_t o, double x) const {
  const auto& v = engine_.outputs[o];
  double mu = 0.0;
  for (const auto& a : activated_[o]) {
    const double y = apply_norm(a.implication, term_membership(v.terms[a.term], x), a.degree);
    mu = aggregation_[o] == Norm::kNone ? mu + y : apply_norm(aggregation_[o], mu, y);
  }
  return mu;
}

double Evaluator::defuzzify(std::size_t o) const {
  const auto& v = engine_.outputs[o];
  const auto& d = v.defuzzifier;
  const double lo = v.minimum, hi = v.maximum;
  const Defuzz kind = defuzzifier_[o];
  if (kind == Defuzz::kWeightedAverage || kind == Defuzz::kWeightedSum) {
    if (activated_[o].empty()) return kNaN;
    const auto& first = v.terms[activated_[o].front().term];
    bool sugeno = weighted_type_[o] == WeightedType::kTakagiSugeno;
    if (weighted_type_[o] == WeightedType::kAutomatic) {
      sugeno = first.kind == TermKind::kConstant || first.kind == TermKind::kLinear ||
               first.kind == TermKind::kFunction;
    }
    double sum = 0.0, weights = 0.0;
    if (semantics_ == WeightedSemantics::kPerTerm) {
      const Norm agg = aggregation_[o] == Norm::kNone ? Norm::kMaximum : aggregation_[o];
      for (std::size_t t = 0; t < v.terms.size(); ++t) {
        double w = 0.0;
        bool fired = false;
        for (const auto& a : activated_[o]) {
          if (a.term != t) continue;
          w = fired ? apply_norm(agg, w, a.degree) : a.degree;
          fired = true;
        }
        if (!fired) continue;
        const double z = sugeno ? term_membership(v.terms[t], w) : tsukamoto(v.terms[t], w, lo, hi);
        sum += w * z;
        weights += w;
      }
      return kind == Defuzz::kWeightedAverage ? sum / weights : sum;
    }
    for (const auto& a : activated_[o]) {
      const auto& t = v.terms[a.term];
      const double z = sugeno ? term_membership(t, a.degree) : tsukamoto(t, a.degree, lo, hi);
      sum += a.degree * z;
      weights += a.degree;
    }
    return kind == Defuzz::kWeightedAverage ? sum / weights : sum;
  }
  if (!std::isfinite(lo + hi)) return kNaN;
  const int resolution = d.resolution;
  const double dx = (hi - lo) / resolution;
  const auto y = [&](int, double x) { return output_membership(o, x); };
  switch (kind) {
    case Defuzz::kCentroid:
      return detail::sampled_centroid(resolution, lo, dx, y);
    case Defuzz::kBisector:
      return detail::sampled_bisector(resolution, lo, hi, dx,
                                      [&](double x) { return output_membership(o, x); });
    case Defuzz::kSmallestOfMaximum:
      return detail::sampled_maximum(detail::Maximum::kSmallest, resolution, lo, hi, dx, y);
    case Defuzz::kLargestOfMaximum:
      return detail::sampled_maximum(detail::Maximum::kLargest, resolution, lo, hi, dx, y);
    default:
      return detail::sampled_maximum(detail::Maximum::kMean, resolution, lo, hi, dx, y);
  }
}

double Evaluator::rule_degree(std::size_t b, std::size_t r) {
  const auto& rule = engine_.rule_blocks[b].rules[r];
  const double d =
      rule.weight * antecedent_degree(rule, antecedents_[b][r],
                                      static_cast<int>(rule.antecedent.size()) - 1, blocks_[b]);
  rule_log_[b][r] = d;
  return d;
}

double Evaluator::rule_activation(std::size_t b, std::size_t r) const {
  if (last_fast_) return fast_->rule_activation(b, r);
  return engine_.rule_blocks[b].enabled ? rule_log_[b][r] : 0.0;
}

void Evaluator::trigger(std::size_t b, std::size_t r, double degree) {
  if (!is_gt(degree, 0.0)) return;
  // fuzzylite 6 hedges the degree in place, so a hedge on one conclusion carries over to the
  // conclusions after it in the same rule; kept for compatibility (docs/fis-design.md).
  double d = degree;
  for (const auto& c : consequents_[b][r]) {
    if (!engine_.outputs[c.variable].enabled) continue;
    for (auto it = c.hedges.rbegin(); it != c.hedges.rend(); ++it) d = apply_hedge(*it, d);
    activated_[c.variable].push_back(
        {static_cast<std::uint32_t>(c.term), d, blocks_[b].implication});
  }
}

bool Evaluator::passes_threshold(const CompiledBlock& cb, double d) {
  const double t = cb.threshold;
  switch (cb.comparison) {
    case Comparison::kEqual:
      return is_eq(d, t);
    case Comparison::kNotEqual:
      return !is_eq(d, t);
    case Comparison::kLess:
      return !is_eq(d, t) && d < t;
    case Comparison::kLessEqual:
      return is_le(d, t);
    case Comparison::kGreater:
      return is_gt(d, t);
    case Comparison::kGreaterEqual:
      break;
  }
  return is_ge(d, t);
}

// General, Threshold, First and Last trigger each rule as soon as its degree is known (a later
// rule of the block sees the outputs of the earlier ones, as in fuzzylite 6); Proportional,
// Highest and Lowest look at all degrees first.
void Evaluator::activate_block(std::size_t b) {
  const auto& cb = blocks_[b];
  const std::size_t n = engine_.rule_blocks[b].rules.size();
  if (cb.activation == Activation::kGeneral) {
    for (std::size_t r = 0; r < n; ++r) trigger(b, r, rule_degree(b, r));
    return;
  }
  if (cb.activation == Activation::kThreshold) {
    for (std::size_t r = 0; r < n; ++r) {
      const double d = rule_degree(b, r);
      if (passes_threshold(cb, d)) trigger(b, r, d);
    }
    return;
  }
  if (cb.activation == Activation::kFirst || cb.activation == Activation::kLast) {
    int done = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t r = cb.activation == Activation::kFirst ? k : n - 1 - k;
      const double d = rule_degree(b, r);
      if (done < cb.count && is_gt(d, 0.0) && is_ge(d, cb.threshold)) {
        trigger(b, r, d);
        ++done;
      }
    }
    return;
  }
  double sum = 0.0;
  for (std::size_t r = 0; r < n; ++r) {
    degrees_[r] = rule_degree(b, r);
    sum += degrees_[r];
  }
  switch (cb.activation) {
    case Activation::kProportional:
      for (std::size_t r = 0; r < n; ++r) trigger(b, r, degrees_[r] / sum);
      return;
    default: {
      // Highest, Lowest: the `count` strongest (weakest) rules that fired. fuzzylite keeps them
      // in a binary heap filled in rule order; among equal degrees its pop order decides which
      // rule wins, so the same heap operations are used here to break ties the same way.
      const bool highest = cb.activation == Activation::kHighest;
      const auto before = [&](std::uint32_t x, std::uint32_t y) {
        return highest ? degrees_[x] < degrees_[y] : degrees_[x] > degrees_[y];
      };
      order_.clear();
      for (std::size_t r = 0; r < n; ++r) {
        if (!is_gt(degrees_[r], 0.0)) continue;
        order_.push_back(static_cast<std::uint32_t>(r));
        std::push_heap(order_.begin(), order_.end(), before);
      }
      for (int k = 0; k < cb.count && !order_.empty(); ++k) {
        std::pop_heap(order_.begin(), order_.end(), before);
        const auto r = order_.back();
        order_.pop_back();
        trigger(b, r, degrees_[r]);
      }
    }
  }
}

void Evaluator::finish_output(std::size_t o, bool fired, double defuzzified) {
  const auto& v = engine_.outputs[o];
  if (!v.enabled) return;
  if (std::isfinite(output_values_[o])) previous_values_[o] = output_values_[o];
  double result = kNaN;
  if (fired) {
    result = defuzzified;
  } else if (v.lock_previous && !std::isnan(previous_values_[o])) {
    result = previous_values_[o];
  } else {
    result = v.default_value;
  }
  if (v.lock_range && !std::isnan(result)) result = std::clamp(result, v.minimum, v.maximum);
  output_values_[o] = result;
}

void Evaluator::process() {
  // The compiled path assumes no NaN degrees (see CompiledEngine::unsupported_reason): a row
  // with a NaN input is interpreted, as fuzzylite does, skipping NaNs in minima and maxima.
  last_fast_ = fast_ && std::none_of(input_values_.begin(), input_values_.end(),
                                     [](double x) { return std::isnan(x); });
  if (last_fast_) {
    fast_->infer(input_values_.data());
    for (std::size_t o = 0; o < engine_.outputs.size(); ++o)
      finish_output(o, fast_->fired(o), fast_->defuzzified(o));
    return;
  }
  for (auto& a : activated_) a.clear();
  for (std::size_t b = 0; b < engine_.rule_blocks.size(); ++b) {
    if (engine_.rule_blocks[b].enabled) activate_block(b);
  }
  for (std::size_t o = 0; o < engine_.outputs.size(); ++o) {
    const bool fired = !activated_[o].empty() && defuzzifier_[o] != Defuzz::kNone;
    finish_output(o, fired, fired && engine_.outputs[o].enabled ? defuzzify(o) : kNaN);
  }
}

void Evaluator::process_batch(const double* inputs, std::size_t rows, double* outputs) {
  const std::size_t n_in = engine_.inputs.size(), n_out = engine_.outputs.size();
  const bool independent = std::none_of(engine_.outputs.begin(), engine_.outputs.end(),
                                        [](const OutputVariable& o) { return o.lock_previous; });
  const bool has_nan =
      std::any_of(inputs, inputs + rows * n_in, [](double x) { return std::isnan(x); });
  if (fast_ && fast_->batchable() && independent && !has_nan && rows > 0) {
    // Rows are independent: the compiled path takes them a chunk at a time. Inputs are
    // lock-ranged and outputs finished (default, lock-range) here as set_input() and
    // finish_output() would, without a call per value.
    batch_inputs_.assign(inputs, inputs + rows * n_in);
    for (std::size_t i = 0; i < n_in; ++i) {
      const auto& v = engine_.inputs[i];
      if (!v.lock_range) continue;
      for (std::size_t r = 0; r < rows; ++r) {
        double& x = batch_inputs_[r * n_in + i];
        if (!std::isnan(x)) x = std::clamp(x, v.minimum, v.maximum);
      }
    }
    batch_fired_.resize(rows * n_out);
    fast_->infer_batch(batch_inputs_.data(), rows, outputs, batch_fired_.data());
    for (std::size_t o = 0; o < n_out; ++o) {
      const auto& v = engine_.outputs[o];
      for (std::size_t r = 0; r < rows; ++r) {
        double& y = outputs[r * n_out + o];
        if (!v.enabled) {
          y = output_values_[o];
          continue;
        }
        if (!batch_fired_[r * n_out + o]) y = v.default_value;
        if (v.lock_range && !std::isnan(y)) y = std::clamp(y, v.minimum, v.maximum);
      }
    }
    // Leave the evaluator as process() on the rows would have.
    last_fast_ = true;
    for (std::size_t i = 0; i < n_in; ++i) input_values_[i] = batch_inputs_[(rows - 1) * n_in + i];
    for (std::size_t o = 0; o < n_out; ++o) {
      if (!engine_.outputs[o].enabled) continue;
      // previous: the last finite output before the last row (or before this batch).
      bool found = false;
      for (std::size_t r = rows - 1; r-- > 0 && !found;) {
        if (std::isfinite(outputs[r * n_out + o])) {
          previous_values_[o] = outputs[r * n_out + o];
          found = true;
        }
      }
      if (!found && std::isfinite(output_values_[o])) previous_values_[o] = output_values_[o];
      output_values_[o] = outputs[(rows - 1) * n_out + o];
    }
    return;
  }
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t i = 0; i < n_in; ++i) set_input(i, inputs[r * n_in + i]);
    process();
    for (std::size_t o = 0; o < n_out; ++o) outputs[r * n_out + o] = output_values_[o];
  }
}

}  // namespace pfnav::fuzzy
