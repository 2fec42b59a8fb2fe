#include "pfnav/petri/invariants.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <numeric>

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
  void spend(std::uint64_t units) {
    used += units;
    if (used > limit) throw BudgetExceeded{};
  }
  struct BudgetExceeded {};
};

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

}  // namespace

InvariantSet minimal_semiflows(const std::vector<std::vector<std::int64_t>>& matrix,
                               std::size_t constraint_count, const InvariantLimits& limits) {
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
  InvariantSet result;
  std::vector<bool> done(constraint_count, false);
  Budget budget{0, limits.max_work};
  try {
    for (std::size_t step = 0; step < constraint_count; ++step) {
      const std::size_t col = choose_column(rows, done);
      done[col] = true;
      std::vector<Row> zero, pos, neg, made;
      for (auto& r : rows) {
        auto& bucket = r.constraint[col] == 0 ? zero : (r.constraint[col] > 0 ? pos : neg);
        bucket.push_back(std::move(r));
      }
      for (const auto& p : pos) {
        for (const auto& n : neg) {
          std::vector<std::uint64_t> u(words);
          for (std::size_t w = 0; w < words; ++w) u[w] = p.support[w] | n.support[w];
          // Cheap pre-filter: a union that already contains a zero row's support is not minimal.
          budget.spend(zero.size() * words + 1);
          bool dominated = false;
          for (const auto& z : zero) {
            if (contains(u, z.support)) {
              dominated = true;
              break;
            }
          }
          if (dominated) continue;
          budget.spend(p.constraint.size() + p.item.size());
          // Candidates are held until the minimality filter: bound their memory too.
          if (made.size() >= 4 * limits.max_rows) throw RowLimit{};
          made.push_back(combine(p, n, col));
        }
      }
      keep_minimal(zero, made, budget);
      rows = std::move(zero);
      if (rows.size() > limits.max_rows) throw RowLimit{};
    }
  } catch (const OverflowError&) {
    result.complete = false;
    result.incomplete_reason = "integer overflow in exact arithmetic";
    return result;
  } catch (const RowLimit&) {
    result.complete = false;
    result.incomplete_reason = "row limit " + std::to_string(limits.max_rows) + " reached";
    return result;
  } catch (const Budget::BudgetExceeded&) {
    result.complete = false;
    result.incomplete_reason = "work limit " + std::to_string(limits.max_work) + " reached";
    return result;
  }
  for (auto& r : rows) result.vectors.push_back(std::move(r.item));
  std::sort(result.vectors.begin(), result.vectors.end(), [](const auto& a, const auto& b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if ((a[i] != 0) != (b[i] != 0)) return a[i] != 0;
    }
    return a < b;
  });
  return result;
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
