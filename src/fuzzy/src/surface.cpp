#include "pfnav/fuzzy/surface.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/operators.hpp"
#include "svg_text.hpp"

namespace pfnav::fuzzy {

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& message) {
  throw InputError(Diagnostic{file, {}, "usage", message, {}});
}

template <class Vars>
std::size_t index_of(const Vars& vars, const std::string& name, std::size_t fallback,
                     const std::string& file, const char* what) {
  if (name.empty()) {
    if (fallback >= vars.size()) bad(file, std::string("the FIS has too few ") + what + "s");
    return fallback;
  }
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (vars[i].name == name) return i;
  std::string known;
  for (const auto& v : vars) known += (known.empty() ? "" : ", ") + v.name;
  bad(file, std::string("no ") + what + " '" + name + "' (the FIS has: " + known + ")");
}

bool finite_range(const Variable& v) {
  return std::isfinite(v.minimum) && std::isfinite(v.maximum) && v.maximum > v.minimum;
}

}  // namespace

double Surface::x_of(int column) const {
  return columns > 1 ? x_min + (x_max - x_min) * column / (columns - 1) : x_min;
}
double Surface::y_of(int row) const {
  return rows > 1 ? y_min + (y_max - y_min) * row / (rows - 1) : y_min;
}

Surface sample_surface(const Engine& engine, const SurfaceSpec& spec, const std::string& file) {
  Surface s;
  s.x = index_of(engine.inputs, spec.x, 0, file, "input");
  s.y = index_of(engine.inputs, spec.y, s.x == 1 ? 0 : 1, file, "input");
  s.output = index_of(engine.outputs, spec.output, 0, file, "output");
  if (s.x == s.y) bad(file, "the surface needs two different inputs");
  s.at.resize(engine.inputs.size());
  for (std::size_t i = 0; i < engine.inputs.size(); ++i) {
    const auto& v = engine.inputs[i];
    if (!finite_range(v)) bad(file, "input '" + v.name + "' has no finite range to sample");
    s.at[i] = (v.minimum + v.maximum) / 2;
  }
  std::vector<bool> held(engine.inputs.size(), false);
  for (const auto& [name, value] : spec.at) {
    const std::size_t i = index_of(engine.inputs, name, 0, file, "input");
    if (i == s.x || i == s.y) bad(file, "input '" + name + "' is an axis of the surface");
    if (held[i]) bad(file, "input '" + name + "' is held twice");
    held[i] = true;
    s.at[i] = value;
  }
  s.columns = std::max(2, spec.columns);
  s.rows = std::max(2, spec.rows);
  s.x_min = engine.inputs[s.x].minimum;
  s.x_max = engine.inputs[s.x].maximum;
  s.y_min = engine.inputs[s.y].minimum;
  s.y_max = engine.inputs[s.y].maximum;
  const std::size_t n = engine.inputs.size(), cells = static_cast<std::size_t>(s.columns * s.rows);
  std::vector<double> inputs(cells * n), outputs(cells * engine.outputs.size());
  for (int r = 0; r < s.rows; ++r) {
    for (int c = 0; c < s.columns; ++c) {
      double* row = &inputs[static_cast<std::size_t>(r * s.columns + c) * n];
      std::copy(s.at.begin(), s.at.end(), row);
      row[s.x] = s.x_of(c);
      row[s.y] = s.y_of(r);
    }
  }
  Evaluator fis(engine, file);
  fis.process_batch(inputs.data(), cells, outputs.data());
  s.values.resize(cells);
  for (std::size_t k = 0; k < cells; ++k)
    s.values[k] = outputs[k * engine.outputs.size() + s.output];
  return s;
}

bool categorical(const OutputVariable& output) {
  return !output.terms.empty() &&
         std::all_of(output.terms.begin(), output.terms.end(),
                     [](auto& t) { return t.kind == TermKind::kRectangle; });
}

int term_at(const OutputVariable& output, double value) {
  int best = -1;
  double degree = 0;
  for (std::size_t t = 0; t < output.terms.size(); ++t) {
    const double m = membership(output.terms[t], value);
    if (m > degree) {
      degree = m;
      best = static_cast<int>(t);
    }
  }
  return best;
}

namespace {

using svg::esc;
using svg::label;
using svg::num;

constexpr const char* kTermColours[] = {"#e15759", "#4e79a7", "#f28e2b", "#59a14f",
                                        "#b07aa1", "#76b7b2", "#edc948", "#9c755f"};
constexpr double kLeft = 70, kTop = 54, kSide = 420, kLegendX = kLeft + kSide + 24;

// A sequential colour (light yellow to dark blue) for t in [0, 1].
std::string ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const auto mix = [&](double a, double b) {
    return static_cast<int>(std::lround(a + (b - a) * t));
  };
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", mix(255, 8), mix(247, 48), mix(188, 107));
  return b;
}

struct Colouring {
  bool by_term;
  double lo, hi;
  std::string operator()(const OutputVariable& out, double v) const {
    if (!std::isfinite(v)) return "#dddddd";
    if (by_term) {
      const int t = term_at(out, v);
      return t < 0 ? "#dddddd" : kTermColours[static_cast<std::size_t>(t) % 8];
    }
    return ramp(hi > lo ? (v - lo) / (hi - lo) : 0.5);
  }
};

void axes(std::ostringstream& o, const Engine& e, const Surface& s) {
  const auto axis_name = [](const Variable& v) {
    return v.description.empty() ? v.name : v.description;
  };
  for (const double x : svg::round_ticks(s.x_min, s.x_max)) {
    const double px = kLeft + (x - s.x_min) / (s.x_max - s.x_min) * kSide;
    o << "<line x1=\"" << num(px) << "\" y1=\"" << num(kTop + kSide) << "\" x2=\"" << num(px)
      << "\" y2=\"" << num(kTop + kSide + 5) << "\" class=\"axis\"/><text x=\"" << num(px)
      << "\" y=\"" << num(kTop + kSide + 18) << "\" class=\"tick\">" << label(x) << "</text>\n";
  }
  for (const double y : svg::round_ticks(s.y_min, s.y_max)) {
    const double py = kTop + kSide - (y - s.y_min) / (s.y_max - s.y_min) * kSide;
    o << "<line x1=\"" << num(kLeft - 5) << "\" y1=\"" << num(py) << "\" x2=\"" << num(kLeft)
      << "\" y2=\"" << num(py) << "\" class=\"axis\"/><text x=\"" << num(kLeft - 8) << "\" y=\""
      << num(py + 4) << "\" class=\"ytick\">" << label(y) << "</text>\n";
  }
  o << "<text x=\"" << num(kLeft + kSide / 2) << "\" y=\"" << num(kTop + kSide + 36)
    << "\" class=\"axislabel\">" << esc(axis_name(e.inputs[s.x])) << "</text>\n<text x=\""
    << num(kLeft - 44) << "\" y=\"" << num(kTop + kSide / 2)
    << "\" class=\"axislabel\" transform=\"rotate(-90 " << num(kLeft - 44) << ' '
    << num(kTop + kSide / 2) << ")\">" << esc(axis_name(e.inputs[s.y])) << "</text>\n";
}

void legend(std::ostringstream& o, const OutputVariable& out, const Colouring& colour) {
  o << "<text x=\"" << num(kLegendX) << "\" y=\"" << num(kTop + 10) << "\" class=\"head\">"
    << esc(out.name) << "</text>\n";
  if (colour.by_term) {
    for (std::size_t t = 0; t < out.terms.size(); ++t) {
      const double y = kTop + 24 + 20.0 * static_cast<double>(t);
      o << "<rect x=\"" << num(kLegendX) << "\" y=\"" << num(y) << "\" width=\"14\" height=\"14\" "
        << "fill=\"" << kTermColours[t % 8] << "\"/><text x=\"" << num(kLegendX + 20) << "\" y=\""
        << num(y + 11) << "\" class=\"term\">" << esc(out.terms[t].name) << "</text>\n";
    }
    return;
  }
  constexpr double kBar = 240;
  for (int k = 0; k < 48; ++k) {
    const double y = kTop + 24 + kBar * (47 - k) / 48.0;
    o << "<rect x=\"" << num(kLegendX) << "\" y=\"" << num(y) << "\" width=\"16\" height=\""
      << num(kBar / 48 + 0.5) << "\" fill=\"" << ramp(k / 47.0) << "\"/>\n";
  }
  for (const double v : svg::round_ticks(colour.lo, colour.hi)) {
    const double y = kTop + 24 + kBar * (1 - (v - colour.lo) / (colour.hi - colour.lo));
    o << "<text x=\"" << num(kLegendX + 22) << "\" y=\"" << num(y + 4) << "\" class=\"term\">"
      << label(v) << "</text>\n";
  }
}

}  // namespace

std::string surface_svg(const Engine& e, const Surface& s) {
  const auto& out = e.outputs[s.output];
  Colouring colour{categorical(out), out.minimum, out.maximum};
  if (!colour.by_term) {  // the values' own span when the range is open or much wider
    const auto [lo, hi] = std::minmax_element(s.values.begin(), s.values.end());
    if (lo != s.values.end() && std::isfinite(*lo) && std::isfinite(*hi) && *hi > *lo) {
      colour.lo = *lo;
      colour.hi = *hi;
    } else if (!(std::isfinite(colour.lo) && std::isfinite(colour.hi) && colour.hi > colour.lo)) {
      colour.lo = 0;
      colour.hi = 1;
    }
  }
  std::ostringstream o;
  std::string held;
  for (std::size_t i = 0; i < e.inputs.size(); ++i)
    if (i != s.x && i != s.y)
      held += (held.empty() ? "" : ", ") + e.inputs[i].name + " = " + label(s.at[i]);
  o << "<text x=\"" << kLeft << "\" y=\"22\" class=\"heading\">" << esc(e.name) << ": "
    << esc(out.name) << " over " << esc(e.inputs[s.x].name) << " × " << esc(e.inputs[s.y].name)
    << "</text>\n";
  if (!held.empty())
    o << "<text x=\"" << kLeft << "\" y=\"40\" class=\"note\">held: " << esc(held) << "</text>\n";
  const double cw = kSide / s.columns, ch = kSide / s.rows;
  o << "<g shape-rendering=\"crispEdges\">\n";
  for (int r = 0; r < s.rows && s.columns > 0; ++r) {
    // A run of cells of one colour as one rectangle; the cell that ends a run begins the next.
    std::string fill = colour(out, s.value(0, r)), next;
    for (int c = 0; c < s.columns;) {
      int end = c + 1;
      while (end < s.columns && (next = colour(out, s.value(end, r))) == fill) ++end;
      o << "<rect x=\"" << num(kLeft + c * cw) << "\" y=\"" << num(kTop + kSide - (r + 1) * ch)
        << "\" width=\"" << num((end - c) * cw + 0.3) << "\" height=\"" << num(ch + 0.3)
        << "\" fill=\"" << fill << "\"/>\n";
      c = end;
      fill = next;
    }
  }
  o << "</g>\n<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kSide << "\" height=\""
    << kSide << "\" fill=\"none\" class=\"axis\"/>\n";
  axes(o, e, s);
  legend(o, out, colour);
  const double width = kLegendX + 140, height = kTop + kSide + 50;
  return svg::document(
      width, height,
      ".tick{font-size:10px;text-anchor:middle;fill:#555}.ytick{font-size:10px;text-anchor:end;"
      "fill:#555}.note{font-size:10px;fill:#555}.axis{stroke:#333;stroke-width:1}"
      ".term{font-size:11px}.heading{font-size:15px;font-weight:bold}.axislabel{font-size:11px;"
      "text-anchor:middle;fill:#333}.head{font-size:11px;font-weight:bold}",
      o.str());
}

}  // namespace pfnav::fuzzy
