// Breadth-first exploration on several threads, with the sequential explorer's numbering.
//
// Rounds: the next states to expand (up to kRoundStates of those known) are split into one
// contiguous slice per thread; the successors of the round, slice after slice, are in the order
// the sequential explorer inserts them, and a successor's *position* is its place in that order.
// Five steps, each on every thread, separated by a barrier whose completion runs the short serial
// part on one thread:
//   expand  each thread makes its slice's successors in its own batch;
//   rehash  when the table must grow for them, each thread re-inserts a share of the states;
//   claim   each thread looks its successors up, claiming a slot for a new one under a pending
//           id (its position; the bytes stay in the batch) and lowering the id's first position
//           to its own (an atomic min);
//   number  each thread numbers the successors that are their pending id's first position, in
//           order: a new state's index is the threads' counts before it plus its number, which is
//           exactly its sequential index;
//   commit  each thread copies the new states it numbered into the store and rewrites their
//           slots, and writes its part of the graph with every pending id translated.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "exploration_run.hpp"
#include "spin_barrier.hpp"

namespace pfnav::petri::detail {

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;
// States expanded per round: enough that a barrier (microseconds) is noise, few enough that a
// round's successors stay in the cache from one step to the next.
constexpr std::size_t kRoundStates = 8192;
// Fewer when the round's successors (each may be new) would not fit in half the table's free
// slots: the table then grows only when a sequential exploration's would, and stays at most
// three quarters full while claims probe it.
constexpr std::size_t kFewestRoundStates = 64;

struct alignas(128) Worker {  // its own cache lines: no false sharing between threads
  Worker(const ExplorationRun& run, const TransitionProgram& program)
      : expander(run.net, run.codec, program, run.limits.max_deadlocks_kept,
                 run.visitor != nullptr) {}
  Expander expander;
  SuccessorBatch batch;
  std::vector<std::uint32_t> successor_count;  // per state of the slice
  std::vector<std::uint32_t> found;            // per successor: its index, or its pending id
  std::vector<std::uint64_t> claimed_at;       // per successor this thread claimed: the slot
  std::vector<std::uint32_t> pending;          // successors that have a pending id
  std::vector<std::uint32_t> firsts;           // successors that are a new state's first
  std::optional<Overflow> overflow;
  std::uint32_t slice_begin = 0, slice_end = 0;
  std::uint32_t first_position = 0;  // of the batch's first successor in the round
  std::uint32_t first_new = 0;       // the index of the first new state it numbered
  std::uint64_t first_edge = 0;      // where its edges start in the graph
};

class ParallelExplorer {
 public:
  ParallelExplorer(ExplorationRun& run, unsigned jobs)
      : run_(run), program_(run.net, run.codec), barrier_(jobs, Completion{this}) {
    workers_.reserve(jobs);
    for (unsigned j = 0; j < jobs; ++j) workers_.emplace_back(run, program_);
  }

  std::optional<Overflow> explore() {
    bool go_on = true;
    if (auto o = run_.start(go_on)) return o;
    if (go_on) {
      plan_round();
      std::vector<std::jthread> helpers;
      try {
        for (std::size_t j = 1; j < workers_.size(); ++j)
          helpers.emplace_back([this, j] {
            started_.wait(false);
            if (!abandoned_) work(workers_[j]);
          });
      } catch (...) {  // no thread for them all: release those that started, then give up
        abandoned_ = true;
        release_helpers();
        throw;
      }
      release_helpers();
      work(workers_[0]);
      helpers.clear();  // joins
      if (error_) std::rethrow_exception(error_);
      if (overflow_) return overflow_;
    }
    if (run_.out.store) run_.out.store->end_rounds();
    std::vector<const ExpansionTally*> tallies;
    for (const auto& w : workers_) tallies.push_back(&w.expander.tally);
    run_.finish(tallies);
    return std::nullopt;
  }

 private:
  enum Step { kExpand, kRehash, kClaim, kNumber, kCommit, kSteps };

  // The barrier's completion: the serial part after a step.
  struct Completion {
    ParallelExplorer* self;
    void operator()() noexcept { self->after_step(); }
  };

  void release_helpers() {
    started_ = true;
    started_.notify_all();
  }

  StateStore& store() { return *run_.out.store; }
  std::size_t index_of(const Worker& w) const {
    return static_cast<std::size_t>(&w - workers_.data());
  }

  void work(Worker& w) {
    for (int step = kExpand;; step = (step + 1) % kSteps) {
      guarded([&] { run_step(static_cast<Step>(step), w); });
      barrier_.arrive_and_wait();
      if (done_) return;
    }
  }

  void run_step(Step step, Worker& w) {
    switch (step) {
      case kExpand:
        return expand(w);
      case kRehash:
        return rehash(w);
      case kClaim:
        return claim(w);
      case kNumber:
        return number(w);
      case kCommit:
        return commit(w);
      case kSteps:
        return;
    }
  }

  template <typename F>
  void guarded(F&& f) {
    try {
      f();
    } catch (...) {
      const std::lock_guard lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }

  void after_step() {
    const Step step = step_;
    step_ = static_cast<Step>((step + 1) % kSteps);
    guarded([&] {
      if (error_) return;
      if (step == kExpand) after_expansion();
      if (step == kNumber) after_numbering();
      if (step == kCommit) after_commit();
    });
    if (error_) done_ = true;
  }

  // The next round's slices: the states not yet expanded, as many as fit (kRoundStates).
  void plan_round() {
    const auto known = static_cast<std::uint32_t>(store().size());
    std::size_t slots = store().slot_count();
    while (known * std::size_t{2} > slots) slots *= 2;
    const double degree = std::max(1.0, successors_per_state_);
    const auto fit = static_cast<std::size_t>(static_cast<double>(slots - known) / 2 / degree);
    const auto states = std::clamp(fit, kFewestRoundStates, kRoundStates);
    const auto end =
        static_cast<std::uint32_t>(std::min<std::size_t>(known, std::size_t{next_state_} + states));
    const std::size_t n = end - next_state_, J = workers_.size();
    for (std::size_t j = 0; j < J; ++j) {
      workers_[j].slice_begin = static_cast<std::uint32_t>(next_state_ + n * j / J);
      workers_[j].slice_end = static_cast<std::uint32_t>(next_state_ + n * (j + 1) / J);
    }
    next_state_ = end;
  }

  void expand(Worker& w) {
    auto& s = store();
    w.batch.reset(run_.codec.words());
    w.successor_count.clear();
    for (std::uint32_t v = w.slice_begin; v < w.slice_end; ++v) {
      const std::size_t before = w.batch.size();
      if (auto o = w.expander.expand(v, s[v], s, w.batch)) {
        w.overflow = o;
        return;
      }
      w.successor_count.push_back(static_cast<std::uint32_t>(w.batch.size() - before));
    }
  }

  void after_expansion() {
    for (const auto& w : workers_) {
      if (w.overflow) {
        overflow_ = w.overflow;  // the first in state order, as the sequential explorer meets it
        done_ = true;
        return;
      }
    }
    base_ = static_cast<std::uint32_t>(store().size());
    std::size_t successors = 0;
    for (auto& w : workers_) {
      w.first_position = static_cast<std::uint32_t>(successors);
      successors += w.batch.size();
    }
    const auto expanded = workers_.back().slice_end - workers_.front().slice_begin;
    if (expanded > 0) successors_per_state_ = static_cast<double>(successors) / expanded;
    rehashing_ = store().reserve_pending(successors);
    first_.resize(successors);
    number_.resize(successors);
  }

  void rehash(Worker& w) {
    std::fill_n(first_.begin() + w.first_position, w.batch.size(), kNone);
    if (!rehashing_) return;
    const std::size_t n = base_, J = workers_.size(), j = index_of(w);
    store().rehash(static_cast<std::uint32_t>(n * j / J),
                   static_cast<std::uint32_t>(n * (j + 1) / J));
  }

  // The worker whose range of positions holds `position`.
  const Worker& owner(std::uint32_t position) const {
    std::size_t j = workers_.size() - 1;
    while (position < workers_[j].first_position) --j;
    return workers_[j];
  }
  const std::uint8_t* pending_state(std::uint32_t id) const {
    const auto position = id - base_;
    const auto& w = owner(position);
    return w.batch.state(position - w.first_position);
  }

  void claim(Worker& w) {
    constexpr std::size_t kAhead = 16;
    auto& s = store();
    const std::size_t n = w.batch.size();
    w.found.resize(n);
    w.claimed_at.resize(n);
    w.pending.clear();
    const auto pending = [this](std::uint32_t id) { return pending_state(id); };
    for (std::size_t k = 0; k < n; ++k) {
      if (k + kAhead < n) s.prefetch_slot(w.batch.hashes[k + kAhead]);
      const auto position = static_cast<std::uint32_t>(w.first_position + k);
      const auto id =
          s.claim(w.batch.state(k), w.batch.hashes[k], base_ + position, pending, w.claimed_at[k]);
      w.found[k] = id;
      if (id < base_) continue;
      w.pending.push_back(static_cast<std::uint32_t>(k));
      std::atomic_ref<std::uint32_t> first(first_[id - base_]);
      for (auto seen = first.load(std::memory_order_relaxed);
           position < seen &&
           !first.compare_exchange_weak(seen, position, std::memory_order_relaxed);) {
      }
    }
  }

  void number(Worker& w) {
    w.firsts.clear();
    for (const std::uint32_t k : w.pending) {
      const std::uint32_t id = w.found[k];
      if (first_[id - base_] != w.first_position + k) continue;
      number_[id - base_] = static_cast<std::uint32_t>(w.firsts.size());
      w.firsts.push_back(static_cast<std::uint32_t>(k));
    }
  }

  void after_numbering() {
    std::uint32_t next = base_;
    for (auto& w : workers_) {
      w.first_new = next;
      next += static_cast<std::uint32_t>(w.firsts.size());
    }
    new_states_ = next - base_;
    store().reserve_states(new_states_);
    if (run_.limits.build_graph) {
      auto& out = run_.out;
      for (auto& w : workers_) w.first_edge = out.edge_target.size() + w.first_position;
      out.edge_target.extend(first_.size());
      out.edge_start.extend(workers_.back().slice_end - workers_.front().slice_begin);
    }
  }

  std::uint64_t claimed_slot(std::uint32_t id) const {
    const auto position = id - base_;
    const auto& w = owner(position);
    return w.claimed_at[position - w.first_position];
  }

  void commit(Worker& w) {
    auto& s = store();
    for (std::size_t c = 0; c < w.firsts.size(); ++c) {
      const std::uint32_t k = w.firsts[c];
      s.commit(w.first_new + static_cast<std::uint32_t>(c), w.batch.state(k),
               claimed_slot(w.found[k]));
    }
    // Only now that every claim is numbered; the other successors have their index already.
    for (const std::uint32_t k : w.pending) {
      auto& id = w.found[k];
      id = owner(first_[id - base_]).first_new + number_[id - base_];
    }
    if (!run_.limits.build_graph) return;
    auto& out = run_.out;
    std::copy(w.found.begin(), w.found.end(), out.edge_target.data() + w.first_edge);
    std::uint64_t end = w.first_edge;
    std::uint64_t* start = out.edge_start.data() + w.slice_begin + 1;
    for (const auto count : w.successor_count) *start++ = end += count;
  }

  void after_commit() {
    auto& s = store();
    s.end_round(new_states_);
    if (run_.visitor && !show_new_states()) {
      run_.stop_by_visitor();
      done_ = true;
      return;
    }
    if (run_.over_limits() || next_state_ == s.size()) {
      done_ = true;
      return;
    }
    plan_round();
  }

  // The round's new states to the visitor, in index order. False: it stopped the search.
  bool show_new_states() {
    auto& s = store();
    packed_.assign(run_.codec.words(), 0);
    for (const auto& w : workers_) {
      for (std::size_t c = 0; c < w.firsts.size(); ++c) {
        const auto index = w.first_new + static_cast<std::uint32_t>(c);
        std::memcpy(packed_.data(), s[index], run_.codec.bytes());
        run_.codec.decode(packed_.data(), run_.marking.data());
        const auto k = w.firsts[c];
        if (!run_.visitor->discovered(index, w.batch.parents[k], w.batch.transitions[k],
                                      run_.marking.data())) {
          return false;
        }
      }
    }
    return true;
  }

  ExplorationRun& run_;
  TransitionProgram program_;
  std::vector<Worker> workers_;
  SpinBarrier<Completion> barrier_;
  Step step_ = kExpand;  // the step the threads are in; changed by the completion only
  bool done_ = false;    // written by the completion only, read after the barrier
  std::optional<Overflow> overflow_;
  std::atomic<bool> started_{false};  // every helper thread exists: they may go
  bool abandoned_ = false;            // written before `started_`
  std::exception_ptr error_;
  std::mutex error_mutex_;
  std::uint32_t next_state_ = 0;       // the first state no round has expanded
  std::uint32_t base_ = 0;             // the store's size when the round began
  bool rehashing_ = false;             // the table grew this round: the threads refill it
  double successors_per_state_ = 0;    // in the last round
  std::uint32_t new_states_ = 0;       // of the round
  std::vector<std::uint32_t> first_;   // per pending id - base_: the first position it occurs at
  std::vector<std::uint32_t> number_;  // per pending id - base_: its number at that position
  std::vector<std::uint64_t> packed_;
};

}  // namespace

std::optional<Overflow> explore_in_parallel(ExplorationRun& run, unsigned jobs) {
  return ParallelExplorer(run, jobs).explore();
}

}  // namespace pfnav::petri::detail
