// Breadth-first exploration on one thread: states are expanded a window at a time and their
// successors inserted together, in the same order as one by one, so indices (and the graph) are
// those of a plain BFS; the insertions are software-pipelined so that their cache misses overlap.

#include <algorithm>

#include "exploration_run.hpp"

namespace pfnav::petri::detail {

namespace {

class SequentialExplorer {
 public:
  explicit SequentialExplorer(ExplorationRun& run)
      : run_(run),
        program_(run.net, run.codec),
        expander_(run.net, run.codec, program_, run.limits.max_deadlocks_kept,
                  run.visitor != nullptr) {}

  std::optional<Overflow> explore() {
    bool go_on = true;
    if (auto o = run_.start(go_on)) return o;
    if (go_on) {
      if (auto o = expand_all()) return o;
    }
    const ExpansionTally* tallies[] = {&expander_.tally};
    run_.finish(tallies);
    return std::nullopt;
  }

 private:
  static constexpr std::uint32_t kWindow = 128;

  std::optional<Overflow> expand_all() {
    auto& store = *run_.out.store;
    batch_.reset(run_.codec.words());
    for (std::uint32_t i = 0; i < store.size();) {
      const auto end =
          static_cast<std::uint32_t>(std::min<std::size_t>(store.size(), std::size_t{i} + kWindow));
      successors_in_window_.clear();
      for (std::uint32_t v = i; v < end; ++v) {
        const std::size_t before = batch_.size();
        if (auto o = expander_.expand(v, store[v], store, batch_)) return o;
        successors_in_window_.push_back(batch_.size() - before);
      }
      if (!flush_batch()) {
        run_.stop_by_visitor();
        return std::nullopt;
      }
      i = end;
      if (run_.over_limits()) return std::nullopt;
    }
    return std::nullopt;
  }

  // Software pipeline: the home slot of the successor 32 ahead and the candidate state of the
  // one 16 ahead are fetched while the current one is inserted, so many cache misses are in
  // flight at once. Insertion keeps batch order. False: the visitor stopped the exploration.
  bool flush_batch() {
    constexpr std::size_t kSlotAhead = 32, kCandidateAhead = 16;
    auto& store = *run_.out.store;
    auto* visitor = run_.visitor;
    const std::size_t n = batch_.size();
    if (probes_.size() < n) probes_.resize(2 * n);
    index_of_.resize(n);
    for (std::size_t k = 0; k < n + kSlotAhead; ++k) {
      if (k < n) store.prefetch_slot(batch_.hashes[k]);
      if (k >= kCandidateAhead && k - kCandidateAhead < n) {
        probes_[k - kCandidateAhead] = store.probe_ahead(batch_.hashes[k - kCandidateAhead]);
      }
      if (k >= kSlotAhead && k - kSlotAhead < n) {
        const auto at = k - kSlotAhead;
        const auto [index, fresh] =
            store.insert_from(batch_.state(at), batch_.hashes[at], probes_[at]);
        index_of_[at] = index;
        if (visitor && fresh) {
          run_.codec.decode(reinterpret_cast<const std::uint64_t*>(batch_.state(at)),
                            run_.marking.data());
          if (!visitor->discovered(index, batch_.parents[at], batch_.transitions[at],
                                   run_.marking.data())) {
            return false;
          }
        }
      }
    }
    if (run_.limits.build_graph) {
      std::size_t k = 0;
      for (const auto count : successors_in_window_) {
        run_.out.edge_target.append(index_of_.data() + k, index_of_.data() + k + count);
        k += count;
        run_.out.edge_start.push_back(run_.out.edge_target.size());
      }
    }
    batch_.reset(batch_.stride);
    return true;
  }

  ExplorationRun& run_;
  TransitionProgram program_;
  Expander expander_;
  SuccessorBatch batch_;
  std::vector<std::size_t> successors_in_window_;
  std::vector<StateStore::Probe> probes_;
  std::vector<std::uint32_t> index_of_;
};

}  // namespace

std::optional<Overflow> explore_sequentially(ExplorationRun& run) {
  return SequentialExplorer(run).explore();
}

}  // namespace pfnav::petri::detail
