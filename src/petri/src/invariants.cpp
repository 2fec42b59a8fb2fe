#include "pfnav/petri/invariants.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>

namespace pfnav::petri {

namespace {

struct OverflowError {};
struct RowLimit {};

std::int64_t checked_mul(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_mul_overflow(a, b, &r)) throw OverflowError{};
  return r;
}
std::int64_t checked_add(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_add_overflow(a, b, &r)) throw OverflowError{};
  return r;
}

// A row of the Farkas tableau: constraint values (to be zeroed) and item coefficients (the
// invariant being built), with the support of the item part as a bitset.
struct Row {
  std::vector<std::int64_t> constraint;
  std::vector<std::int64_t> item;
  std::vector<std::uint64_t> support;
};

bool contains(const std::vector<std::uint64_t>& big, const std::vector<std::uint64_t>& small) {
  for (std::size_t w = 0; w < big.size(); ++w) {
    if ((small[w] & ~big[w]) != 0) return false;
  }
  return true;
}

std::size_t popcount(const std::vector<std::uint64_t>& bits) {
  std::size_t n = 0;
  for (auto w : bits) n += static_cast<std::size_t>(std::popcount(w));
  return n;
}

void normalise(Row& r) {
  std::int64_t g = 0;
  for (auto v : r.constraint) g = std::gcd(g, v);
  for (auto v : r.item) g = std::gcd(g, v);
  if (g > 1) {
    for (auto& v : r.constraint) v /= g;
    for (auto& v : r.item) v /= g;
  }
}

Row combine(const Row& pos, const Row& neg, std::size_t col) {
  const std::int64_t a = pos.constraint[col];
  const std::int64_t b = -neg.constraint[col];
  const std::int64_t g = std::gcd(a, b);
  const std::int64_t fp = b / g;  // multiplies pos
  const std::int64_t fn = a / g;  // multiplies neg
  Row r;
  r.constraint.resize(pos.constraint.size());
  r.item.resize(pos.item.size());
  for (std::size_t k = 0; k < r.constraint.size(); ++k) {
    r.constraint[k] =
        checked_add(checked_mul(fp, pos.constraint[k]), checked_mul(fn, neg.constraint[k]));
  }
  for (std::size_t k = 0; k < r.item.size(); ++k) {
    r.item[k] = checked_add(checked_mul(fp, pos.item[k]), checked_mul(fn, neg.item[k]));
  }
  r.support.resize(pos.support.size());
  for (std::size_t w = 0; w < r.support.size(); ++w) r.support[w] = pos.support[w] | neg.support[w];
  normalise(r);
  return r;
}

// Martinez–Silva: the column whose elimination adds the fewest rows.
std::size_t choose_column(const std::vector<Row>& rows, const std::vector<bool>& done) {
  std::size_t best = done.size();
  std::int64_t best_cost = std::numeric_limits<std::int64_t>::max();
  for (std::size_t c = 0; c < done.size(); ++c) {
    if (done[c]) continue;
    std::int64_t pos = 0, neg = 0;
    for (const auto& r : rows) {
      pos += r.constraint[c] > 0;
      neg += r.constraint[c] < 0;
    }
    const std::int64_t cost = pos * neg - pos - neg;
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  }
  return best;
}

struct Budget {
  std::uint64_t used = 0;
  std::uint64_t limit = 0;
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::uint64_t calls = 0;
  void spend(std::uint64_t units) {
    used += units;
    if (used > limit) throw BudgetExceeded{};
    if (deadline && (++calls & 0x3FF) == 0 && std::chrono::steady_clock::now() > *deadline)
      throw TimeExceeded{};
  }
  struct BudgetExceeded {};
  struct TimeExceeded {};
};

bool finished(const Row& r, std::size_t constraint_count) {
  return r.constraint.size() == constraint_count &&
         std::all_of(r.constraint.begin(), r.constraint.end(),
                     [](std::int64_t c) { return c == 0; });
}

// Drops candidates whose support contains the support of a kept row or of an earlier
// candidate (equal supports mean proportional minimal invariants: keep one).
void keep_minimal(std::vector<Row>& kept, std::vector<Row>& candidates, Budget& budget) {
  std::sort(candidates.begin(), candidates.end(),
            [](const Row& a, const Row& b) { return popcount(a.support) < popcount(b.support); });
  for (auto& c : candidates) {
    budget.spend(kept.size() * c.support.size() + 1);
    bool minimal = true;
    for (std::size_t k = 0; k < kept.size() && minimal; ++k) {
      if (contains(c.support, kept[k].support)) minimal = false;
    }
    if (minimal) kept.push_back(std::move(c));
  }
}

// One row per item: the item's own unit vector, its constraints the matrix's row.
std::vector<Row> unit_rows(const std::vector<std::vector<std::int64_t>>& matrix) {
  const std::size_t items = matrix.size();
  const std::size_t words = (items + 63) / 64;
  std::vector<Row> rows(items);
  for (std::size_t i = 0; i < items; ++i) {
    rows[i].constraint = matrix[i];
    rows[i].item.assign(items, 0);
    rows[i].item[i] = 1;
    rows[i].support.assign(words, 0);
    rows[i].support[i / 64] |= std::uint64_t{1} << (i % 64);
  }
  return rows;
}

// One Farkas step on column `col`: the rows that are zero there stay (into `zero`), each pair
// of a positive and a negative row is combined to cancel it unless a zero row's support is
// inside the pair's; the minimal combinations join `zero`.
void eliminate(std::vector<Row>& rows, std::size_t col, std::vector<Row>& zero, Budget& budget,
               std::size_t max_rows) {
  zero.clear();
  std::vector<Row> pos, neg, made;
  for (auto& r : rows) {
    auto& bucket = r.constraint[col] == 0 ? zero : (r.constraint[col] > 0 ? pos : neg);
    bucket.push_back(std::move(r));
  }
  for (const auto& p : pos) {
    for (const auto& n : neg) {
      const std::size_t words = p.support.size();
      std::vector<std::uint64_t> u(words);
      for (std::size_t w = 0; w < words; ++w) u[w] = p.support[w] | n.support[w];
      // Cheap pre-filter: a union that already contains a zero row's support is not minimal.
      budget.spend(zero.size() * words + 1);
      const bool dominated = std::any_of(zero.begin(), zero.end(),
                                         [&](const Row& z) { return contains(u, z.support); });
      if (dominated) continue;
      budget.spend(p.constraint.size() + p.item.size());
      // Candidates are held until the minimality filter: bound their memory too.
      if (made.size() >= 4 * max_rows) throw RowLimit{};
      made.push_back(combine(p, n, col));
    }
  }
  keep_minimal(zero, made, budget);
}

// Invariants by support (earlier items first), then by value: a stable order.
void sort_by_support(std::vector<std::vector<std::int64_t>>& vectors) {
  std::sort(vectors.begin(), vectors.end(), [](const auto& a, const auto& b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if ((a[i] != 0) != (b[i] != 0)) return a[i] != 0;
    }
    return a < b;
  });
}

}  // namespace

InvariantSet minimal_semiflows(const std::vector<std::vector<std::int64_t>>& matrix,
                               std::size_t constraint_count, const InvariantLimits& limits) {
  std::vector<Row> rows = unit_rows(matrix);
  InvariantSet result;
  std::vector<bool> done(constraint_count, false);
  Budget budget{0, limits.max_work, std::nullopt, 0};
  if (limits.max_seconds > 0)
    budget.deadline = std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(limits.max_seconds));
  std::vector<Row> zero;  // out here: what a stopped enumeration had finished is in it or rows
  // Stopped: keep the semiflows already finished (a row whose constraints are all zero is never
  // combined again), and give a basis of the whole solution space.
  const auto stopped = [&](std::string why) {
    result.complete = false;
    result.incomplete_reason = std::move(why);
    for (auto* set : {&rows, &zero})
      for (auto& r : *set)
        if (finished(r, constraint_count)) result.vectors.push_back(std::move(r.item));
    result.basis = solution_basis(matrix, constraint_count);
  };
  try {
    for (std::size_t step = 0; step < constraint_count; ++step) {
      const std::size_t col = choose_column(rows, done);
      done[col] = true;
      eliminate(rows, col, zero, budget, limits.max_rows);
      rows = std::move(zero);
      if (rows.size() > limits.max_rows) throw RowLimit{};
    }
  } catch (const OverflowError&) {
    stopped("integer overflow in exact arithmetic");
  } catch (const RowLimit&) {
    stopped("row limit " + std::to_string(limits.max_rows) + " reached");
  } catch (const Budget::BudgetExceeded&) {
    stopped("work limit " + std::to_string(limits.max_work) + " reached");
  } catch (const Budget::TimeExceeded&) {
    char text[64];
    std::snprintf(text, sizeof text, "time limit %g s reached", limits.max_seconds);
    stopped(text);
  }
  if (result.complete)
    for (auto& r : rows) result.vectors.push_back(std::move(r.item));
  sort_by_support(result.vectors);
  return result;
}

std::vector<std::vector<std::int64_t>> solution_basis(
    const std::vector<std::vector<std::int64_t>>& matrix, std::size_t constraint_count) {
  const std::size_t items = matrix.size();
  // A = matrixᵀ: one row per constraint, one column per item; its kernel is the answer.
  std::vector<std::vector<std::int64_t>> a(constraint_count, std::vector<std::int64_t>(items));
  for (std::size_t i = 0; i < items; ++i)
    for (std::size_t c = 0; c < constraint_count; ++c) a[c][i] = matrix[i][c];
  const auto reduce = [](std::vector<std::int64_t>& row) {
    std::int64_t g = 0;
    for (const auto x : row) g = std::gcd(g, x);
    if (g > 1)
      for (auto& x : row) x /= g;
  };
  try {
    std::vector<std::size_t> pivot_col;  // per pivot row
    std::size_t rank = 0;
    for (std::size_t col = 0; col < items && rank < constraint_count; ++col) {
      std::size_t r = rank;
      while (r < constraint_count && a[r][col] == 0) ++r;
      if (r == constraint_count) continue;
      std::swap(a[r], a[rank]);
      for (std::size_t k = 0; k < constraint_count; ++k) {
        if (k == rank || a[k][col] == 0) continue;
        const std::int64_t g = std::gcd(a[rank][col], a[k][col]);
        const std::int64_t fk = a[rank][col] / g, fp = a[k][col] / g;
        for (std::size_t j = 0; j < items; ++j)
          a[k][j] = checked_add(checked_mul(fk, a[k][j]), checked_mul(-fp, a[rank][j]));
        reduce(a[k]);
      }
      reduce(a[rank]);
      pivot_col.push_back(col);
      ++rank;
    }
    std::vector<bool> is_pivot(items, false);
    for (const auto c : pivot_col) is_pivot[c] = true;
    std::vector<std::vector<std::int64_t>> basis;
    for (std::size_t free = 0; free < items; ++free) {
      if (is_pivot[free]) continue;
      // x_free = L, x_pivot(r) = -L·a[r][free] / a[r][pivot(r)], L the lcm of the pivots used.
      std::int64_t l = 1;
      for (std::size_t r = 0; r < rank; ++r)
        if (a[r][free] != 0)
          l = checked_mul(l / std::gcd(l, a[r][pivot_col[r]]), a[r][pivot_col[r]]);
      std::vector<std::int64_t> x(items, 0);
      x[free] = l;
      for (std::size_t r = 0; r < rank; ++r)
        if (a[r][free] != 0) x[pivot_col[r]] = -checked_mul(l / a[r][pivot_col[r]], a[r][free]);
      reduce(x);
      basis.push_back(std::move(x));
    }
    return basis;
  } catch (const OverflowError&) {
    return {};
  }
}

InvariantSet p_invariants(const Net& net, const InvariantLimits& limits) {
  std::vector<std::vector<std::int64_t>> m(net.place_count(),
                                           std::vector<std::int64_t>(net.transition_count(), 0));
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    for (const auto& e : net.effect(t)) m[e.place][t] = e.delta;
  }
  return minimal_semiflows(m, net.transition_count(), limits);
}

InvariantSet t_invariants(const Net& net, const InvariantLimits& limits) {
  std::vector<std::vector<std::int64_t>> m(net.transition_count(),
                                           std::vector<std::int64_t>(net.place_count(), 0));
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    for (const auto& e : net.effect(t)) m[t][e.place] = e.delta;
  }
  return minimal_semiflows(m, net.place_count(), limits);
}

std::vector<std::uint64_t> structural_bounds(const Net& net, const InvariantSet& inv) {
  std::vector<std::uint64_t> bound(net.place_count(), std::numeric_limits<std::uint64_t>::max());
  constexpr auto kSaturated = std::numeric_limits<std::uint64_t>::max();
  for (const auto& x : inv.vectors) {
    // x·m0, saturating: a huge weighted sum only gives a weaker (still valid) bound.
    std::uint64_t weighted = 0;
    for (std::size_t p = 0; p < x.size(); ++p) {
      std::uint64_t term;
      if (__builtin_mul_overflow(static_cast<std::uint64_t>(x[p]), net.initial_marking()[p],
                                 &term) ||
          __builtin_add_overflow(weighted, term, &weighted)) {
        weighted = kSaturated;
        break;
      }
    }
    if (weighted == kSaturated) continue;
    for (std::size_t p = 0; p < x.size(); ++p) {
      if (x[p] > 0) bound[p] = std::min(bound[p], weighted / static_cast<std::uint64_t>(x[p]));
    }
  }
  return bound;
}

}  // namespace pfnav::petri
