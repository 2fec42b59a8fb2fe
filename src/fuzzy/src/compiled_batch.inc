// The compiled evaluator on many rows at once (Evaluator::process_batch): leaves and rule
// blocks over kBatch rows, the defuzzifiers with rows in vector lanes. Part of
// compiled_kernels.cpp's translation unit (its per-target entry points inline all of it).

namespace pfnav::fuzzy::detail {

using namespace simd;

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

namespace {

// MaximumScan::run for every row of a batch, lane by lane, one loop per kind so that each
// vectorises: the run [xf, xl] of aggregate values v against each row's maximum so far.
void scan_rows(Maximum kind, const double* v, double xf, double xl, std::size_t rows, double* ymax,
               double* x_small, double* x_large, double* same) {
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

}  // namespace

// A piecewise-constant output for every row at once: each run's aggregated value across rows,
// then MaximumScan's (or the centroid's) step with the rows in vector lanes.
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
      scan_rows(kind, v, xf, xl, rows, ymax, x_small, x_large, same);
    }
  });
  for (std::size_t k = 0; k < rows; ++k) {
    value[k] = centroid                     ? x_small[k] / ymax[k]
               : kind == Maximum::kSmallest ? x_small[k]
               : kind == Maximum::kLargest  ? x_large[k]
                                            : 0.5 * (x_large[k] + x_small[k]);
  }
}

}  // namespace pfnav::fuzzy::detail
