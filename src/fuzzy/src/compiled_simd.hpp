#pragma once
// The vector helpers of the compiled evaluator's hot loops (compiled_kernels.cpp): loads and
// splats in two widths, the implications as inlinable function objects, the fused Centroid sums.

#include <cstddef>
#include <cstdint>

#include "compiled_engine.hpp"
#include "shape_kernels.hpp"

namespace pfnav::fuzzy::detail::simd {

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

inline void sums_of(const double* y, const double* x, std::uint32_t from, std::uint32_t to,
                    double& area, double& xc) {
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

}  // namespace pfnav::fuzzy::detail::simd
