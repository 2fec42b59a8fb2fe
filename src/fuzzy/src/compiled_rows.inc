// The compiled evaluator, one row at a time: leaves, rule blocks (chains, dense conclusions,
// grids), the weighted and integral defuzzifiers. Part of compiled_kernels.cpp's translation
// unit (its per-target entry points inline all of it).

namespace pfnav::fuzzy::detail {

using namespace simd;

namespace {
// Up to this many activated terms, Centroid sums in one pass without a scratch buffer.
constexpr std::size_t kFusedTerms = 4;
}  // namespace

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

// An integral defuzzifier on an output whose terms are constant over runs of samples (each
// run's value is the aggregate of a few terms' constants).
double CompiledEngine::plateau_integral(const Output& out) const {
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

// Centroid over the samples [from, to) of the terms in active_: up to kFusedTerms in one pass
// (the vector width chosen with the kernel path), more through the scratch buffer.
double CompiledEngine::centroid_integral(Output& out, std::uint32_t from, std::uint32_t to) {
  const auto n = static_cast<std::size_t>(out.resolution);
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

double CompiledEngine::defuzzify_integral(Output& out) {
  if (out.plateaus && out.integral != Output::Integral::kBisector) return plateau_integral(out);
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
  if (out.integral == Output::Integral::kCentroid) return centroid_integral(out, from, to);
  aggregate_into_scratch(out, 0, static_cast<std::uint32_t>(n));
  const auto kind = out.integral == Output::Integral::kSmallest  ? Maximum::kSmallest
                    : out.integral == Output::Integral::kLargest ? Maximum::kLargest
                                                                 : Maximum::kMean;
  return sampled_maximum(kind, out.resolution, out.lo, out.hi, out.dx,
                         [&](int i, double) { return out.scratch[static_cast<std::size_t>(i)]; });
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
