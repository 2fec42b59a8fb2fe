#pragma once
// The evaluator's fast path: the model compiled into flat arrays. Membership degrees of the
// input terms are computed once per evaluation into a leaf array; rules are index programs
// over it; a block whose rules all conjoin one term of each of the same inputs (the paper's
// 4×3×3 table) is a dense grid walked only over its non-zero terms; output terms are sampled
// once at build time, so an integral defuzzifier reads tables (piecewise-constant outputs a
// plateau at a time) instead of evaluating memberships. Results equal the reference
// evaluator's up to the order of floating-point sums (tested on every example).

#include <cstdint>
#include <string>
#include <vector>

#include "pfnav/fuzzy/engine.hpp"
#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/operators.hpp"

namespace pfnav::fuzzy::detail {

class CompiledEngine {
 public:
  // Why a (validated) model cannot take the fast path; empty when it can.
  static std::string unsupported_reason(const Engine& engine, WeightedSemantics semantics);

  // `engine` must outlive this object; `kernels` must be available (kernel_path_available).
  CompiledEngine(const Engine& engine, WeightedSemantics semantics,
                 KernelPath kernels = KernelPath::kBaseline);

  // Runs the rule blocks and defuzzifies every enabled output that received an activation:
  // defuzzified(o) is then valid where fired(o) is true.
  void infer(const double* inputs) { (this->*infer_)(inputs); }
  bool fired(std::size_t o) const { return output_state_[o].fired; }
  double defuzzified(std::size_t o) const { return output_state_[o].value; }
  // Many independent rows at once, each stage vectorised across rows (chunks of kBatch):
  // inputs are rows of lock-ranged input values, `defuzzified` and `fired` rows of one per
  // output. Only for models batchable() says yes to (every block a dense chain), and rows must
  // not depend on each other (no lock-previous: the caller checks). term_activation() then
  // describes the last row.
  static constexpr std::size_t kBatch = 128;
  bool batchable() const { return batchable_; }
  void infer_batch(const double* inputs, std::size_t rows, double* defuzzified,
                   unsigned char* fired) {
    (this->*infer_batch_)(inputs, rows, defuzzified, fired);
  }

  // The firing degree (weight × antecedent) of rule r of the model's block `block` in the
  // last evaluation; 0 for a disabled block.
  double rule_activation(std::size_t block, std::size_t r) const;

  double term_activation(std::size_t o, std::size_t t) const {
    return term_degree_[outputs_[o].term_base + t];
  }

 private:
  struct FlatTerm {
    TermKind kind;
    std::uint32_t offset, count;  // parameters in params_
    double height;
  };
  struct Leaf {
    enum class Kind : std::uint8_t { kMembership, kAny, kDisabled } kind;
    std::uint32_t input;
    FlatTerm term;
    std::uint32_t hedge_begin, hedge_end;  // hedges_, applied right to left
  };
  // Leaves of one kind with a branch-free kernel, as columns, evaluated in one vector loop.
  struct ShapeGroup {
    TermKind kind;
    std::vector<double> p0, p1, p2, p3, height, x, value;
    std::vector<std::uint32_t> input, leaf;
  };
  struct Op {
    enum class Kind : std::uint8_t { kLeaf, kAnd, kOr } kind;
    std::uint32_t leaf;
  };
  struct Consequent {
    std::uint32_t output, term;
    std::uint32_t hedge_begin, hedge_end;
  };
  // A block whose rules are all `in_0 is a and in_1 is b and ...` over the same inputs.
  struct Grid {
    std::vector<std::uint32_t> axis_begin;  // per position: its leaves in axis_leaves
    std::vector<std::uint32_t> axis_leaves;
    std::vector<std::uint32_t> stride;
    std::vector<std::uint32_t> cell_begin, cell_rules;  // rules per cell, in rule order
  };
  struct Block {
    std::size_t model_index = 0;  // in the engine's rule blocks
    std::size_t rule_base = 0;    // its rules' degrees in rule_degree_
    Norm conjunction, disjunction;
    std::vector<Op> program;
    std::vector<std::uint32_t> rule_begin;  // program span of each rule
    std::vector<double> weight;
    std::vector<std::uint32_t> consequent_begin;
    std::vector<Consequent> consequents;
    bool has_grid = false;
    Grid grid;
    // When every rule is one chain `l0 op l1 op ...` of the same length and operator: its
    // leaves, rule-major (then rules are evaluated without the program's dispatch).
    std::uint32_t chain = 0;
    Norm chain_norm = Norm::kNone;
    std::vector<std::uint32_t> chain_leaves;
    // Chains without hedged conclusions conclude per output term, from all degrees at once:
    // each term's rules, and each weighted output's (rule, term) pairs in rule order.
    bool dense = false;
    struct Target {
      std::uint32_t output, term, begin, end;  // rules in target_rules
    };
    std::vector<Target> term_targets, weighted_targets;
    std::vector<std::uint32_t> target_rules, target_terms;
  };
  enum class Mode : std::uint8_t { kNone, kWeighted, kIntegral, kNaN };
  struct Output {
    Mode mode = Mode::kNone;
    bool enabled = true;
    Norm aggregation = Norm::kNone;  // kNone: a sum, as the reference evaluator
    Norm implication = Norm::kNone;
    std::uint32_t term_base = 0, term_count = 0;
    // kWeighted
    bool weighted_average = true, sugeno = true, per_term = false;
    // kIntegral
    enum class Integral : std::uint8_t {
      kCentroid,
      kBisector,
      kSmallest,
      kMean,
      kLargest
    } integral = Integral::kCentroid;
    int resolution = 0;
    double lo = 0, hi = 0, dx = 0;
    std::vector<double> x;                  // sample points
    std::vector<double> table;              // term-major membership at each sample
    std::vector<std::uint32_t> first, end;  // per term: its non-zero samples
    std::vector<double> scratch;            // the aggregate, per sample
    // Piecewise-constant outputs: runs of samples where every term's table is constant.
    bool plateaus = false;
    std::vector<std::uint32_t> run_begin;                   // runs + 1 entries
    std::vector<std::uint32_t> run_terms_begin, run_terms;  // per run: terms not zero on it
    std::vector<double> run_term_value;                     // their membership
    std::vector<double> run_sum_x;
  };
  struct OutputState {
    bool fired = false;
    double value = kNaN;
    double sum = 0, weights = 0;  // kWeighted, per rule
  };

  // infer() and infer_batch() for each instruction set (kernel_path.hpp): the same bodies,
  // compiled once per target; the constructor picks one of each.
  using InferFn = void (CompiledEngine::*)(const double*);
  using InferBatchFn = void (CompiledEngine::*)(const double*, std::size_t, double*,
                                                unsigned char*);
  InferFn infer_ = &CompiledEngine::infer_baseline;
  bool wide_ = false;  // 256-bit vector helpers (kernel paths above the baseline)
  InferBatchFn infer_batch_ = &CompiledEngine::infer_batch_baseline;
  void infer_body(const double* inputs);
  void infer_batch_body(const double* inputs, std::size_t rows, double* defuzzified,
                        unsigned char* fired);
  void infer_baseline(const double* inputs);
  void infer_batch_baseline(const double* inputs, std::size_t rows, double* defuzzified,
                            unsigned char* fired);
  void infer_v3(const double* inputs);
  void infer_batch_v3(const double* inputs, std::size_t rows, double* defuzzified,
                      unsigned char* fired);
  void infer_v4(const double* inputs);
  void infer_batch_v4(const double* inputs, std::size_t rows, double* defuzzified,
                      unsigned char* fired);

  std::uint32_t add_leaf(const Proposition& p);
  FlatTerm flatten(const Term& t);
  void compile_block(const RuleBlock& block);
  void compile_output(std::size_t o, const OutputVariable& v);
  void build_grid(Block& b, const RuleBlock& block);
  void build_chains(Block& b);
  template <class Norm2>
  void chain_degrees(const Block& b, Norm2 norm);
  void conclude_dense(const Block& b);
  void group_leaves();
  void evaluate_leaves(const double* inputs);
  double leaf_membership(const Leaf& leaf, const double* inputs) const;
  double rule_degree(const Block& b, std::size_t r) const;
  void run_block(const Block& b);
  void run_grid(const Block& b);
  void trigger(const Block& b, std::size_t r, double degree);
  double term_value(const FlatTerm& t, double x) const;
  double weighted_value(const Output& out, std::size_t t, double w) const;
  double defuzzify_weighted(std::size_t o) const;
  double defuzzify_integral(Output& out);
  double plateau_integral(const Output& out) const;
  double centroid_integral(Output& out, std::uint32_t from, std::uint32_t to);
  double aggregate_at(const Output& out, double x) const;
  void aggregate_into_scratch(Output& out, std::uint32_t from, std::uint32_t to);

  const Engine& engine_;
  std::vector<double> params_;
  std::vector<Hedge> hedges_;
  std::vector<Leaf> leaves_;
  std::vector<ShapeGroup> shape_groups_;
  std::vector<std::uint32_t> other_leaves_, hedged_leaves_;
  std::vector<Block> blocks_;
  std::vector<Output> outputs_;
  std::vector<FlatTerm> output_terms_;  // every output's terms, at Output::term_base
  std::vector<std::size_t> leaf_term_;  // the term index of each leaf, to share equal leaves
  // Per evaluation.
  std::vector<double> leaf_value_;
  std::vector<double> term_degree_;   // per output term: aggregated activation
  std::vector<double> linear_value_;  // per output term: Linear terms' value
  std::vector<OutputState> output_state_;
  mutable std::vector<double> stack_;                       // rule programs
  std::vector<std::uint32_t> active_, nonzero_, odometer_;  // scratch, sized at build
  std::size_t active_count_ = 0;                            // active_[0..count): fired terms
  std::vector<double> prefix_;
  std::vector<double> rule_degree_;  // every compiled rule's degree in the last evaluation
  // Batch scratch, row-minor: [input][row], [leaf][row], [rule][row], [output term][row], ...
  bool batchable_ = false;
  std::vector<double> batch_x_, batch_leaf_, batch_degree_, batch_term_, batch_sum_, batch_weights_;
  std::vector<unsigned char> batch_fired_;
  void prepare_batch();
  void batch_leaves(std::size_t rows);
  void batch_block(const Block& b, std::size_t rows);
  // An output's defuzzified values for the chunk's rows into `value` (row-minor).
  void batch_defuzzify(std::size_t o, std::size_t rows, double* value);
  void batch_plateaus(const Output& out, std::size_t rows, double* value);
  template <class Implication, class V>
  void batch_centroid(const Output& out, std::size_t rows, double* value);
  std::vector<double> batch_value_, batch_scan_;
};

}  // namespace pfnav::fuzzy::detail
