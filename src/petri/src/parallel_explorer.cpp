// Breadth-first exploration on several threads, with the sequential explorer's numbering.
//
// Rounds: the states [a, b) (b at most the states known) are split into one contiguous slice
// per thread. (1) Each thread expands its slice into its own batch. (2) Each thread looks its
// successors up in the shared table, claiming a slot for each new one with a pending id (its
// position among the round's successors); the bytes stay in the batch. (3) One thread scans the
// successors in slice order, which is the order the sequential explorer inserts them in, and
// gives each pending state, at its first occurrence, the next index: exactly the sequential
// index. (4) The threads copy the new states into the store and rewrite their slots, and
// translate their successors' pending ids into indices for the graph. The steps are separated by
// a barrier whose completion step runs on one thread.

#include <algorithm>
#include <barrier>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "exploration_run.hpp"

namespace pfnav::petri::detail {

namespace {

constexpr std::uint32_t kUnnumbered = 0xFFFFFFFFu;
// States expanded per round: large enough that a barrier (a few microseconds) is noise, small
// enough that a round's successors stay in the cache between their steps.
constexpr std::size_t kRoundStates = 4096;

struct Worker {
  Worker(const ExplorationRun& run, const TransitionProgram& program)
      : expander(run.net, run.codec, program, run.limits.max_deadlocks_kept,
                 run.visitor != nullptr) {}
  Expander expander;
  SuccessorBatch batch;
  std::vector<std::uint32_t> successor_count;  // per state of the slice
  std::vector<std::uint32_t> found;            // per successor: its index, or its pending id
  std::vector<std::uint64_t> claimed_at;       // per successor this worker claimed: the slot
  std::optional<Overflow> overflow;
  std::uint32_t slice_begin = 0, slice_end = 0;
  std::uint32_t first_pending = 0;  // the pending id of the batch's first successor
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
      for (std::size_t j = 1; j < workers_.size(); ++j)
        helpers.emplace_back([this, j] { work(workers_[j]); });
      work(workers_[0]);
      helpers.clear();  // joins
      if (error_) std::rethrow_exception(error_);
      if (overflow_) return overflow_;
    }
    std::vector<const ExpansionTally*> tallies;
    for (const auto& w : workers_) tallies.push_back(&w.expander.tally);
    run_.finish(tallies);
    return std::nullopt;
  }

 private:
  // The barrier's completion step: the serial part between two parallel steps.
  struct Completion {
    ParallelExplorer* self;
    void operator()() noexcept { self->between_steps(); }
  };
  enum class Step { kExpand, kClaim, kCommit };

  StateStore& store() { return *run_.out.store; }

  void work(Worker& w) {
    for (;;) {
      guarded([&] { expand(w); });
      barrier_.arrive_and_wait();
      if (done_) return;
      guarded([&] { claim(w); });
      barrier_.arrive_and_wait();
      if (done_) return;
      guarded([&] { commit(w); });
      barrier_.arrive_and_wait();
      if (done_) return;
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

  void between_steps() {
    const Step step = step_;
    guarded([&] {
      if (error_) return;
      switch (step) {
        case Step::kExpand:
          after_expansion();
          break;
        case Step::kClaim:
          number_new_states();
          break;
        case Step::kCommit:
          after_commit();
          break;
      }
    });
    if (error_) done_ = true;
    step_ = step == Step::kExpand  ? Step::kClaim
            : step == Step::kClaim ? Step::kCommit
                                   : Step::kExpand;
  }

  // The next round's slices: the states not yet expanded, up to kRoundStates.
  void plan_round() {
    const auto known = static_cast<std::uint32_t>(store().size());
    const auto end = static_cast<std::uint32_t>(
        std::min<std::size_t>(known, std::size_t{next_state_} + kRoundStates));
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
    round_base_ = static_cast<std::uint32_t>(store().size());
    std::size_t successors = 0;
    for (auto& w : workers_) {
      w.first_pending = static_cast<std::uint32_t>(round_base_ + successors);
      successors += w.batch.size();
    }
    store().reserve_pending(successors);
    round_successors_ = successors;
  }

  // Where the bytes of a pending state are: in the batch of the worker whose range holds it.
  const std::uint8_t* pending_state(std::uint32_t id) const {
    std::size_t j = workers_.size() - 1;
    while (id < workers_[j].first_pending) --j;
    return workers_[j].batch.state(id - workers_[j].first_pending);
  }

  void claim(Worker& w) {
    constexpr std::size_t kAhead = 16;
    auto& s = store();
    const std::size_t n = w.batch.size();
    w.found.resize(n);
    w.claimed_at.resize(n);
    const auto pending = [this](std::uint32_t id) { return pending_state(id); };
    for (std::size_t k = 0; k < n; ++k) {
      if (k + kAhead < n) s.prefetch_slot(w.batch.hashes[k + kAhead]);
      w.found[k] =
          s.claim(w.batch.state(k), w.batch.hashes[k],
                  static_cast<std::uint32_t>(w.first_pending + k), pending, w.claimed_at[k]);
    }
  }

  // Each pending state's index: the next one at its first occurrence in slice order.
  void number_new_states() {
    number_.assign(round_successors_, kUnnumbered);
    new_states_.clear();
    parents_.clear();
    via_.clear();
    const bool visited = run_.visitor != nullptr;
    for (const auto& w : workers_) {
      for (std::size_t k = 0; k < w.found.size(); ++k) {
        const std::uint32_t id = w.found[k];
        if (id < round_base_) continue;
        auto& number = number_[id - round_base_];
        if (number != kUnnumbered) continue;
        number = static_cast<std::uint32_t>(new_states_.size());
        new_states_.push_back(id);
        if (visited) {
          parents_.push_back(w.batch.parents[k]);
          via_.push_back(w.batch.transitions[k]);
        }
      }
    }
    store().reserve_states(new_states_.size());
  }

  void commit(Worker& w) {
    auto& s = store();
    const std::size_t J = workers_.size(), j = static_cast<std::size_t>(&w - workers_.data());
    const std::size_t n = new_states_.size();
    for (std::size_t i = n * j / J; i < n * (j + 1) / J; ++i) {
      const std::uint32_t id = new_states_[i];
      const std::uint32_t index = round_base_ + static_cast<std::uint32_t>(i);
      s.commit(index, pending_state(id), claimed_slot(id));
    }
    for (auto& id : w.found) {
      if (id >= round_base_) id = round_base_ + number_[id - round_base_];
    }
  }

  std::uint64_t claimed_slot(std::uint32_t id) const {
    std::size_t j = workers_.size() - 1;
    while (id < workers_[j].first_pending) --j;
    return workers_[j].claimed_at[id - workers_[j].first_pending];
  }

  void after_commit() {
    auto& s = store();
    s.end_round(new_states_.size());
    if (run_.limits.build_graph) {
      auto& out = run_.out;
      for (const auto& w : workers_) {
        std::size_t k = 0;
        for (const auto count : w.successor_count) {
          out.edge_target.append(w.found.data() + k, w.found.data() + k + count);
          k += count;
          out.edge_start.push_back(out.edge_target.size());
        }
      }
    }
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
    std::vector<std::uint64_t>& packed = packed_;
    packed.assign(run_.codec.words(), 0);
    for (std::size_t i = 0; i < new_states_.size(); ++i) {
      const auto index = static_cast<std::uint32_t>(round_base_ + i);
      std::memcpy(packed.data(), s[index], run_.codec.bytes());
      run_.codec.decode(packed.data(), run_.marking.data());
      if (!run_.visitor->discovered(index, parents_[i], via_[i], run_.marking.data())) return false;
    }
    return true;
  }

  ExplorationRun& run_;
  TransitionProgram program_;
  std::vector<Worker> workers_;
  std::barrier<Completion> barrier_;
  Step step_ = Step::kExpand;
  bool done_ = false;  // written by the completion step only; read after the barrier
  std::optional<Overflow> overflow_;
  std::exception_ptr error_;
  std::mutex error_mutex_;
  std::uint32_t next_state_ = 0;  // the first state no round has expanded
  std::uint32_t round_base_ = 0;  // the store's size when the round began
  std::size_t round_successors_ = 0;
  std::vector<std::uint32_t> number_;         // per pending id - round_base_: its new index - base
  std::vector<std::uint32_t> new_states_;     // pending ids in index order
  std::vector<std::uint32_t> parents_, via_;  // per new state, for the visitor
  std::vector<std::uint64_t> packed_;
};

}  // namespace

std::optional<Overflow> explore_in_parallel(ExplorationRun& run, unsigned jobs) {
  return ParallelExplorer(run, jobs).explore();
}

}  // namespace pfnav::petri::detail
