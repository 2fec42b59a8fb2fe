#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/fuzzy/formats.hpp"
#include "pfnav/fuzzy/plot.hpp"
#include "pfnav/fuzzy/surface.hpp"
#include "written_file.hpp"

namespace pfnav::cli {

namespace {

// `--semantics`: fuzzylite 6 (per rule) or the paper's MAX per output set.
fuzzy::WeightedSemantics semantics_of(const std::string& name) {
  return name == "paper" ? fuzzy::WeightedSemantics::kPerTerm : fuzzy::WeightedSemantics::kPerRule;
}

void add_semantics_option(CLI::App* cmd, std::string& semantics) {
  cmd->add_option("--semantics", semantics,
                  "weighted defuzzifiers: 'fuzzylite6' sums every fired rule (compatible), 'paper' "
                  "takes the MAX per output set first")
      ->check(CLI::IsMember({"fuzzylite6", "paper"}))
      ->capture_default_str();
}

struct FisEvalOptions {
  std::string semantics = "fuzzylite6";
  std::string model;
  std::string fld;
  std::vector<std::string> inputs;  // NAME=VALUE
};

int run_fis_eval(const FisEvalOptions& o) {
  fuzzy::Evaluator ev(fuzzy::read_model_file(o.model), o.model, semantics_of(o.semantics));
  const auto& engine = ev.engine();
  // Header: inputs then outputs, like `fuzzylite -of fld -dheader true -dinputs true`.
  std::string header;
  for (const auto& v : engine.inputs) header += (header.empty() ? "" : " ") + v.name;
  for (const auto& v : engine.outputs) header += " " + v.name;
  std::cout << header << "\n";
  const auto emit = [&](const std::vector<double>& values) {
    std::string line;
    for (std::size_t i = 0; i < values.size(); ++i) {
      ev.set_input(i, values[i]);
      line += (i ? " " : "") + fuzzy::format_fld_value(values[i]);
    }
    ev.process();
    for (std::size_t k = 0; k < engine.outputs.size(); ++k)
      line += " " + fuzzy::format_fld_value(ev.output(k));
    std::cout << line << "\n";
  };
  if (!o.fld.empty()) {
    const auto table = fuzzy::read_fld(read_text_file(o.fld), o.fld);
    std::vector<long> column(engine.inputs.size(), -1);
    for (std::size_t c = 0; c < table.header.size(); ++c) {
      if (auto i = ev.find_input(table.header[c])) column[*i] = static_cast<long>(c);
    }
    for (std::size_t i = 0; i < column.size(); ++i) {
      if (column[i] < 0) {
        throw InputError(Diagnostic{
            o.fld, {1, 1}, "fld", "no column for input '" + engine.inputs[i].name + "'", {}});
      }
    }
    std::vector<double> values(engine.inputs.size());
    for (const auto& row : table.rows) {
      for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = row[static_cast<std::size_t>(column[i])];
      emit(values);
    }
    return kExitOk;
  }
  std::vector<double> values(engine.inputs.size(), fuzzy::kNaN);
  for (const auto& assignment : o.inputs) {
    const auto eq = assignment.find('=');
    const auto name = assignment.substr(0, eq);
    const auto i = ev.find_input(name);
    if (eq == std::string::npos || !i) {
      throw UsageError("--input",
                       "expected INPUT=VALUE with a known input, got '" + assignment + "'");
    }
    try {
      values[*i] = std::stod(assignment.substr(eq + 1));
    } catch (const std::exception&) {
      throw UsageError("--input", "not a number in '" + assignment + "'");
    }
  }
  emit(values);
  return kExitOk;
}

struct FisBenchOptions {
  std::string semantics = "fuzzylite6";
  std::string model, fld;
  int runs = 100;
  bool json = false;
  bool reference = false;
  bool rowwise = false;
  std::string kernels = "auto";
};

// --kernels: a path this build and CPU run, else a located error.
fuzzy::KernelPath kernel_path_of(const std::string& name) {
  fuzzy::KernelPath path{};
  if (!fuzzy::kernel_path_from_name(name, path) || !fuzzy::kernel_path_available(path)) {
    std::string available;
    for (auto p :
         {fuzzy::KernelPath::kBaseline, fuzzy::KernelPath::kAvx2, fuzzy::KernelPath::kAvx512}) {
      if (fuzzy::kernel_path_available(p)) available += std::string(" ") + kernel_path_name(p);
    }
    throw UsageError("--kernels", "'" + name + "' is not a kernel path this CPU runs",
                     "available: auto" + available);
  }
  return path;
}

// Like `fuzzylite benchmark`: each run evaluates every FLD row, in order (by default through
// the batch API, which evaluates independent rows a chunk at a time; --rowwise: one process()
// per row); the timed loop holds nothing else. Outputs are checked against the FLD's output
// columns when it has them (tolerance 1e-6).
int run_fis_bench(const FisBenchOptions& o) {
  fuzzy::Evaluator ev(fuzzy::read_model_file(o.model), o.model, semantics_of(o.semantics),
                      o.reference ? fuzzy::Execution::kReference : fuzzy::Execution::kCompiled,
                      kernel_path_of(o.kernels));
  const auto table = fuzzy::read_fld(read_text_file(o.fld), o.fld);
  std::vector<std::pair<std::size_t, std::size_t>> inputs, outputs;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (auto i = ev.find_input(table.header[c]))
      inputs.push_back({c, *i});
    else if (auto k = ev.find_output(table.header[c]))
      outputs.push_back({c, *k});
  }
  // The input columns as rows of the engine's inputs (unlisted inputs stay NaN).
  const std::size_t n_in = ev.engine().inputs.size(), n_out = ev.engine().outputs.size();
  std::vector<double> in(table.rows.size() * n_in, fuzzy::kNaN), out(table.rows.size() * n_out);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (auto [c, i] : inputs) in[r * n_in + i] = table.rows[r][c];
  }
  // One run: every row, one process() each (--rowwise), or the batch API over the table.
  const auto run_once = [&] {
    if (!o.rowwise) {
      ev.process_batch(in.data(), table.rows.size(), out.data());
      return;
    }
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      for (std::size_t i = 0; i < n_in; ++i) ev.set_input(i, in[r * n_in + i]);
      ev.process();
      for (std::size_t k = 0; k < n_out; ++k) out[r * n_out + k] = ev.output(k);
    }
  };
  run_once();
  std::size_t errors = 0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (auto [c, k] : outputs) {
      const double want = table.rows[r][c], got = out[r * n_out + k];
      if (!((std::isnan(want) && std::isnan(got)) || std::fabs(want - got) <= 1e-6)) ++errors;
    }
  }
  std::vector<double> run_ns;
  double sink = 0;
  for (int r = 0; r < o.runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    run_once();
    run_ns.push_back(
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count());
    sink += out.empty() ? 0.0 : out.back();
  }
  std::sort(run_ns.begin(), run_ns.end());
  const double rows = static_cast<double>(std::max<std::size_t>(1, table.rows.size()));
  double mean = 0;
  for (double t : run_ns) mean += t;
  mean /= static_cast<double>(std::max<std::size_t>(1, run_ns.size()));
  const double median = run_ns.empty() ? 0 : run_ns[run_ns.size() / 2];
  if (o.json) {
    std::printf(
        "{ \"model\": \"%s\", \"evaluations\": %zu, \"runs\": %d, \"ns_per_evaluation\": %.3f, "
        "\"median_ns_per_evaluation\": %.3f, \"errors\": %zu, \"compiled\": %s, "
        "\"mode\": \"%s\", \"kernels\": \"%s\" }\n",
        o.model.c_str(), table.rows.size(), o.runs, mean / rows, median / rows, errors,
        ev.compiled() ? "true" : "false", o.rowwise ? "rowwise" : "batch",
        ev.compiled() ? kernel_path_name(ev.kernel_path()) : "none");
  } else {
    std::printf(
        "%s: %zu evaluations x %d runs: %.1f ns per evaluation (median run %.1f), %zu errors\n"
        "%s\n",
        o.model.c_str(), table.rows.size(), o.runs, mean / rows, median / rows, errors,
        ev.compiled() ? (std::string("compiled evaluator, ") + kernel_path_name(ev.kernel_path()) +
                         " kernels")
                            .c_str()
                      : ("reference evaluator: " + ev.fast_path_note()).c_str());
  }
  if (std::isnan(sink)) std::fflush(stdout);  // keeps the evaluations observable
  return errors == 0 ? kExitOk : kExitInternal;
}

}  // namespace

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b);
}

// What a conversion changes, as a diff of the canonical FLL texts (longest common
// subsequence; "" when nothing): the lines lost ("-") and those it gets instead ("+"), at most
// eight.
std::string conversion_losses(const fuzzy::Engine& before, const fuzzy::Engine& after) {
  const auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(trimmed(l));
    return out;
  };
  const auto a = lines(fuzzy::write_fll(before)), b = lines(fuzzy::write_fll(after));
  if (a == b) return {};
  if (a.size() * b.size() > 25'000'000) return "\n  (too large a model to say which lines)";
  std::vector<std::vector<int>> common(a.size() + 1, std::vector<int>(b.size() + 1, 0));
  for (std::size_t i = a.size(); i-- > 0;)
    for (std::size_t k = b.size(); k-- > 0;)
      common[i][k] =
          a[i] == b[k] ? common[i + 1][k + 1] + 1 : std::max(common[i + 1][k], common[i][k + 1]);
  std::vector<std::string> changes;  // what changes the computation first, descriptions last
  int descriptions = 0;
  const auto note = [&](char sign, const std::string& line) {
    if (line.rfind("description:", 0) == 0)
      ++descriptions;
    else
      changes.push_back(std::string("\n  ") + sign + " " + line);
  };
  std::size_t i = 0, k = 0;
  while (i < a.size() || k < b.size()) {
    if (i < a.size() && k < b.size() && a[i] == b[k]) {
      ++i;
      ++k;
    } else if (k == b.size() || (i < a.size() && common[i + 1][k] >= common[i][k + 1])) {
      note('-', a[i++]);
    } else {
      note('+', b[k++]);
    }
  }
  std::string out;
  for (std::size_t c = 0; c < changes.size() && c < 8; ++c) out += changes[c];
  if (changes.size() > 8)
    out += "\n  ... and " + std::to_string(changes.size() - 8) + " more lines";
  if (descriptions > 0) out += "\n  and " + std::to_string(descriptions) + " description lines";
  return out;
}

namespace {

void add_fis_eval(CLI::App* fis, int& exit_code) {
  auto o = std::make_shared<FisEvalOptions>();
  auto* eval = fis->add_subcommand(
      "eval", "Evaluate a FIS and print an FLD table (inputs then outputs, 9 decimals).");
  eval->add_option("model", o->model, "the FIS: an FLL, FIS (MATLAB) or FCL file")
      ->required()
      ->check(CLI::ExistingFile);
  eval->add_option("--fld", o->fld,
                   "rows of input values; columns named after inputs are read, others ignored")
      ->check(CLI::ExistingFile);
  eval->add_option("--input", o->inputs, "NAME=VALUE, for one evaluation (repeatable)");
  add_semantics_option(eval, o->semantics);
  eval->callback([o, &exit_code] { exit_code = run_fis_eval(*o); });
}

void add_fis_bench(CLI::App* fis, int& exit_code) {
  auto b = std::make_shared<FisBenchOptions>();
  auto* bench = fis->add_subcommand(
      "bench", "Time evaluations like `fuzzylite benchmark`: each run evaluates every FLD row.");
  bench->add_option("model", b->model, "the FIS: an FLL, FIS (MATLAB) or FCL file")
      ->required()
      ->check(CLI::ExistingFile);
  bench
      ->add_option("inputs", b->fld, "FLD file of input rows (output columns, if any, are checked)")
      ->required()
      ->check(CLI::ExistingFile);
  bench->add_option("runs", b->runs, "number of runs")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  bench->add_flag("--json", b->json, "print the result as JSON");
  bench->add_flag("--reference", b->reference,
                  "time the reference evaluator instead of the compiled one");
  bench->add_flag("--rowwise", b->rowwise,
                  "one set_input/process per row, as fuzzylite does, instead of the batch API");
  bench
      ->add_option("--kernels", b->kernels,
                   "instruction set of the compiled loops: auto (the best this CPU runs), x86-64 "
                   "(SSE2 baseline), x86-64-v3 (AVX2) or x86-64-v4 (AVX-512); results are the "
                   "same bits on every path")
      ->capture_default_str();
  add_semantics_option(bench, b->semantics);
  bench->callback([b, &exit_code] { exit_code = run_fis_bench(*b); });
}

void add_fis_convert(CLI::App* fis, int& exit_code) {
  auto convert_in = std::make_shared<std::string>();
  auto convert_out = std::make_shared<std::string>();
  auto convert_to = std::make_shared<std::string>();
  auto convert_lossy = std::make_shared<bool>(false);
  auto* convert = fis->add_subcommand(
      "convert",
      "Convert a FIS between FLL, FIS (MATLAB) and FCL, as fuzzylite 6 does (formats by "
      "extension).");
  convert->add_option("model", *convert_in, "the FIS to read (.fll, .fis or .fcl)")
      ->required()
      ->check(CLI::ExistingFile);
  convert->add_option("-o,--output", *convert_out, "the file to write; - for standard output")
      ->required();
  convert
      ->add_option("--to", *convert_to,
                   "the format to write (default: from the output file's extension)")
      ->check(CLI::IsMember({"fll", "fis", "fcl"}));
  convert->add_flag("--lossy", *convert_lossy,
                    "write it even when the target format cannot hold the whole model (the "
                    "refusal says what would be lost)");
  convert->callback([convert_in, convert_out, convert_to, convert_lossy, &exit_code] {
    const auto engine = fuzzy::read_model_file(*convert_in);
    const auto format = !convert_to->empty() ? fuzzy::model_format_of("." + *convert_to)
                                             : fuzzy::model_format_of(*convert_out);
    const auto text = fuzzy::write_model(engine, format);
    // What the written file holds, read back: a model that differs is a lossy conversion.
    const auto lost = conversion_losses(engine, fuzzy::read_model(text, format, *convert_out));
    if (!lost.empty() && !*convert_lossy)
      throw InputError(Diagnostic{*convert_out,
                                  {},
                                  "fis",
                                  "this format cannot hold the whole model; read back, its FLL "
                                  "would differ (- lost, + instead):" +
                                      lost,
                                  "--lossy writes it anyway"});
    if (*convert_out == "-") {
      std::cout << text;
    } else {
      write_text_file(*convert_out, text);
      say_written(*convert_out);
    }
    exit_code = kExitOk;
  });
}

// "NAME=VALUE" for --at: an input held at a value on the surface.
std::pair<std::string, double> held_input(const std::string& text) {
  const auto eq = text.find('=');
  std::size_t used = 0;
  double value = 0;
  try {
    if (eq != std::string::npos && eq > 0) value = std::stod(text.substr(eq + 1), &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (eq == std::string::npos || eq == 0 || used == 0 || eq + 1 + used != text.size() ||
      !std::isfinite(value))
    throw InputError(Diagnostic{"--at", {}, "usage", "'" + text + "' is not NAME=NUMBER", {}});
  return {text.substr(0, eq), value};
}

void add_fis_plot(CLI::App* fis, int& exit_code) {
  struct Options {
    std::string model, file;
    bool surface = false;
    fuzzy::SurfaceSpec spec;
    std::vector<std::string> at;
  };
  auto o = std::make_shared<Options>();
  auto* plot = fis->add_subcommand(
      "plot",
      "Draw the membership functions of every variable and the rule table as SVG, or with "
      "--surface the control surface: one output over two inputs (a heat map).");
  plot->add_option("model", o->model, "the FIS: an FLL, FIS (MATLAB) or FCL file")
      ->required()
      ->check(CLI::ExistingFile);
  plot->add_option("--svg", o->file, "the SVG file to write")->required();
  plot->add_flag("--surface", o->surface, "draw the control surface instead");
  plot->add_option("--x", o->spec.x, "the surface's horizontal input (default: the first)");
  plot->add_option("--y", o->spec.y, "the surface's vertical input (default: the second)");
  plot->add_option("--output", o->spec.output, "the output drawn (default: the first)");
  plot->add_option("--at", o->at,
                   "NAME=VALUE: hold another input at a value (default: its range's middle); "
                   "repeatable");
  plot->add_option("--resolution", o->spec.columns, "samples along each axis")
      ->check(CLI::Range(2, 400))
      ->default_val(56);
  plot->callback([o, &exit_code] {
    const auto engine = fuzzy::read_model_file(o->model);
    std::string svg;
    if (o->surface) {
      for (const auto& a : o->at) o->spec.at.push_back(held_input(a));
      o->spec.rows = o->spec.columns;
      svg = fuzzy::surface_svg(engine, fuzzy::sample_surface(engine, o->spec, o->model));
    } else {
      if (!o->at.empty() || !o->spec.x.empty() || !o->spec.y.empty() || !o->spec.output.empty())
        throw InputError(Diagnostic{"fis plot",
                                    {},
                                    "usage",
                                    "--x, --y, --output and --at draw a surface: add --surface",
                                    {}});
      svg = fuzzy::plot_svg(engine);
    }
    write_text_file(o->file, svg);
    std::printf("wrote %s\n", o->file.c_str());
    exit_code = kExitOk;
  });
}

}  // namespace

void add_fis_command(CLI::App& app, int& exit_code) {
  auto* fis = app.add_subcommand("fis", "Fuzzy inference systems (FLL, fuzzylite 6 semantics).");
  fis->require_subcommand(1);
  add_fis_eval(fis, exit_code);
  add_fis_bench(fis, exit_code);
  add_fis_convert(fis, exit_code);
  add_fis_plot(fis, exit_code);
}

}  // namespace pfnav::cli
