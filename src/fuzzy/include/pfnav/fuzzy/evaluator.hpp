#pragma once
// Evaluates an Engine with fuzzylite 6 semantics. Built once from the model (validated: unknown
// norms or defuzzifiers, a rule with "and" but no conjunction, ... are InputErrors naming the
// rule or variable); process() then allocates nothing.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pfnav/fuzzy/engine.hpp"
#include "pfnav/fuzzy/operators.hpp"

namespace pfnav::fuzzy {

// How weighted defuzzifiers combine rules.
enum class WeightedSemantics {
  // fuzzylite 6: y = Σ_rules w_r z_r / Σ_rules w_r, every fired rule counts (compatibility).
  kPerRule,
  // The paper's Mamdani reading (MIN/MAX): the degrees of each output term are first
  // aggregated with the output's aggregation norm (MAX when it has none), then
  // y = Σ_terms w_t z_t / Σ_terms w_t.
  kPerTerm,
};

namespace detail {
class CompiledEngine;
}

// kCompiled runs the model compiled into flat tables when it is within the fast path's scope
// (fast_path_note() says why not otherwise); kReference always interprets it directly, one
// membership at a time, as fuzzylite does. Both give the same results.
enum class Execution { kCompiled, kReference };

// The instruction sets the compiled evaluator's loops are built for, all in one binary and
// chosen when an Evaluator is made (runtime dispatch): the x86-64 baseline (SSE2), x86-64-v3
// (AVX2, FMA, BMI2) and x86-64-v4 (AVX-512). kAuto takes the best this CPU runs. Every path
// gives the same bits: no FMA contraction, and sums associated in a fixed order.
enum class KernelPath { kAuto, kBaseline, kAvx2, kAvx512 };
const char* kernel_path_name(KernelPath path);  // "x86-64", "x86-64-v3", "x86-64-v4"
bool kernel_path_from_name(const std::string& name, KernelPath& path);  // also "auto"
// Built into this binary and run by this CPU.
bool kernel_path_available(KernelPath path);
KernelPath best_kernel_path();

class Evaluator {
 public:
  // An unavailable `kernels` path is an std::invalid_argument naming it.
  explicit Evaluator(Engine engine, const std::string& file = "<engine>",
                     WeightedSemantics semantics = WeightedSemantics::kPerRule,
                     Execution execution = Execution::kCompiled,
                     KernelPath kernels = KernelPath::kAuto);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  const Engine& engine() const { return engine_; }
  std::optional<std::size_t> find_input(const std::string& name) const;
  std::optional<std::size_t> find_output(const std::string& name) const;

  void set_input(std::size_t i, double value);  // applies the variable's lock-range
  void process();
  double output(std::size_t o) const { return output_values_[o]; }
  // Many rows at once: `inputs` holds rows of one value per input variable (in model order),
  // `outputs` receives rows of one value per output variable. Rows are processed in order, so
  // lock-previous sees the row before; without lock-previous the compiled path evaluates a
  // chunk of rows per stage (same results). Grows internal buffers to `rows` once.
  void process_batch(const double* inputs, std::size_t rows, double* outputs);

  // Whether process() takes the compiled path, and if not, why.
  bool compiled() const { return fast_ != nullptr; }
  // The instruction set the compiled path runs on (kBaseline when not compiled).
  KernelPath kernel_path() const { return kernel_path_; }
  const std::string& fast_path_note() const { return fast_path_note_; }
  // After process(): the degree output o's term was activated with, aggregated over the rules
  // (its aggregation norm; a sum when none). A navigator reads these to see ties that a
  // defuzzified value hides.
  double term_activation(std::size_t o, std::size_t term) const;
  // After process(): the firing degree (weight × antecedent) of rule r of rule block b, before
  // the block's activation method chose which rules reach the outputs; 0 in a disabled block.
  double rule_activation(std::size_t b, std::size_t r) const;

 private:
  struct Activated {
    std::uint32_t term;
    double degree;
    Norm implication;
  };
  struct CompiledProposition {
    std::size_t variable;
    bool output;
    std::size_t term;
    bool any;
    std::vector<Hedge> hedges;  // applied right to left
  };
  // fuzzylite's activation methods: which fired rules reach the outputs.
  enum class Activation { kGeneral, kFirst, kLast, kHighest, kLowest, kProportional, kThreshold };
  // Threshold's comparison, in the order of its FLL spellings == != < <= > >=.
  enum class Comparison { kEqual, kNotEqual, kLess, kLessEqual, kGreater, kGreaterEqual };
  struct CompiledBlock {
    Norm conjunction, disjunction, implication;
    Activation activation = Activation::kGeneral;
    int count = 1;           // First, Last, Highest, Lowest: how many rules
    double threshold = 0.0;  // First, Last: minimum degree; Threshold: the value compared with
    Comparison comparison = Comparison::kGreaterEqual;  // Threshold (parsed once, not per rule)
  };
  enum class Defuzz {
    kNone,
    kCentroid,
    kBisector,
    kMeanOfMaximum,
    kSmallestOfMaximum,
    kLargestOfMaximum,
    kWeightedAverage,
    kWeightedSum
  };
  enum class WeightedType { kTakagiSugeno, kTsukamoto, kAutomatic };
  struct FunctionSlot;

  double term_membership(const Term& t, double x) const;
  double output_membership(std::size_t o, double x) const;
  double proposition_degree(const CompiledProposition& p) const;
  double antecedent_degree(const Rule& rule, const std::vector<CompiledProposition>& props,
                           int node, const CompiledBlock& block) const;
  double defuzzify(std::size_t o) const;
  void finish_output(std::size_t o, bool fired, double defuzzified);
  double rule_degree(std::size_t b, std::size_t r);  // and logs it
  void trigger(std::size_t b, std::size_t r, double degree);
  void activate_block(std::size_t b);
  struct Problems;
  void compile(const std::string& file);
  void compile_output(const OutputVariable& o, Problems& problems);
  void bind_functions(std::vector<Term>& terms, Problems& problems);
  void compile_block(const RuleBlock& block, std::vector<std::size_t>& consequents_per_output,
                     Problems& problems);
  static bool parse_activation(const std::string& text, CompiledBlock& cb);
  static bool passes_threshold(const CompiledBlock& cb, double degree);

  Engine engine_;
  std::vector<double> input_values_, output_values_, previous_values_;
  WeightedSemantics semantics_;
  std::vector<Norm> aggregation_;
  std::vector<Defuzz> defuzzifier_;
  std::vector<WeightedType> weighted_type_;
  std::vector<CompiledBlock> blocks_;
  // Per rule block, per rule: antecedent propositions (parallel to Expression nodes) and
  // consequents.
  std::vector<std::vector<std::vector<CompiledProposition>>> antecedents_, consequents_;
  std::vector<std::vector<Activated>> activated_;         // per output, capacity reserved
  std::vector<double> degrees_;                           // per rule of the block being activated
  std::vector<std::vector<double>> rule_log_;             // per block, per rule: last degree
  std::vector<std::uint32_t> order_;                      // rule order for Highest / Lowest
  std::vector<std::unique_ptr<FunctionSlot>> functions_;  // muparser formulas
  mutable double function_x_ = 0;
  std::unique_ptr<detail::CompiledEngine> fast_;
  bool last_fast_ = false;  // whether the last evaluation took the compiled path
  KernelPath kernel_path_ = KernelPath::kBaseline;
  std::vector<double> batch_inputs_;        // process_batch: lock-ranged inputs
  std::vector<unsigned char> batch_fired_;  // process_batch: which outputs fired, per row
  std::string fast_path_note_;
};

// fuzzylite-style table: a header of variable names, then one row of values per line.
struct FldTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};
FldTable read_fld(const std::string& text, const std::string& file = "<fld>");
std::string format_fld_value(double v);  // 9 decimals, "nan", "inf", "-inf"

}  // namespace pfnav::fuzzy
