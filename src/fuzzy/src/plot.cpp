#include "pfnav/fuzzy/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "pfnav/fuzzy/operators.hpp"
#include "svg_text.hpp"

namespace pfnav::fuzzy {

namespace {

using svg::esc;
using svg::label;
using svg::num;
using svg::round_ticks;

constexpr double kWidth = 720, kPanel = 185, kLeft = 60, kPlotW = 600, kPlotH = 110;
constexpr double kHeader = 44;  // the engine's name and description
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                    "#9467bd", "#8c564b", "#e377c2", "#17becf"};

// One panel: axes with round ticks and their labels, and each term's curve (or spike for a
// singleton).
void panel(std::ostringstream& o, double top, const std::string& title, const std::string& axis,
           double lo, double hi, const std::vector<Term>& terms) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo) {
    lo = 0;
    hi = 1;
  }
  const auto px = [&](double x) { return kLeft + (x - lo) / (hi - lo) * kPlotW; };
  const auto py = [&](double y) { return top + 30 + (1.0 - y) * kPlotH; };
  o << "<text x=\"" << kLeft << "\" y=\"" << num(top + 18) << "\" class=\"title\">" << esc(title)
    << "</text>\n";
  o << "<line x1=\"" << kLeft << "\" y1=\"" << num(py(0)) << "\" x2=\"" << kLeft + kPlotW
    << "\" y2=\"" << num(py(0)) << "\" class=\"axis\"/>\n<line x1=\"" << kLeft << "\" y1=\""
    << num(py(0)) << "\" x2=\"" << kLeft << "\" y2=\"" << num(py(1)) << "\" class=\"axis\"/>\n";
  for (const double x : round_ticks(lo, hi)) {
    o << "<line x1=\"" << num(px(x)) << "\" y1=\"" << num(py(0)) << "\" x2=\"" << num(px(x))
      << "\" y2=\"" << num(py(0) + 4) << "\" class=\"axis\"/>\n<text x=\"" << num(px(x))
      << "\" y=\"" << num(py(0) + 15) << "\" class=\"tick\">" << label(x) << "</text>\n";
  }
  o << "<text x=\"" << num(kLeft + kPlotW / 2) << "\" y=\"" << num(py(0) + 30)
    << "\" class=\"axislabel\">" << esc(axis) << "</text>\n"
    << "<text x=\"" << kLeft - 34 << "\" y=\"" << num(py(0.5))
    << "\" class=\"axislabel\" transform=\"rotate(-90 " << kLeft - 34 << " " << num(py(0.5))
    << ")\">μ</text>\n";
  o << "<text x=\"" << kLeft - 8 << "\" y=\"" << num(py(1) + 4)
    << "\" class=\"tick\" text-anchor=\"end\">1</text>\n"
    << "<text x=\"" << kLeft - 8 << "\" y=\"" << num(py(0) + 4)
    << "\" class=\"tick\" text-anchor=\"end\">0</text>\n";
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const auto& t = terms[i];
    const char* colour = kColours[i % 8];
    if (t.kind == TermKind::kConstant) {
      const double x = t.parameters[0];
      o << "<line x1=\"" << num(px(x)) << "\" y1=\"" << num(py(0)) << "\" x2=\"" << num(px(x))
        << "\" y2=\"" << num(py(1)) << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/>\n"
        << "<text x=\"" << num(px(x)) << "\" y=\"" << num(py(1) - 4) << "\" fill=\"" << colour
        << "\" class=\"term\">" << esc(t.name) << " " << label(x) << "</text>\n";
      continue;
    }
    if (t.kind == TermKind::kLinear || t.kind == TermKind::kFunction) {
      o << "<text x=\"" << kLeft + kPlotW - 4 << "\" y=\""
        << num(py(1) + 14.0 * static_cast<double>(i)) << "\" text-anchor=\"end\" fill=\"" << colour
        << "\" class=\"term\">" << esc(t.name) << ": " << term_kind_name(t.kind)
        << " (depends on the inputs)</text>\n";
      continue;
    }
    o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
    double peak_x = lo, peak_y = -1;
    for (int k = 0; k <= 300; ++k) {
      const double x = lo + (hi - lo) * k / 300.0;
      const double y = std::isfinite(membership(t, x)) ? membership(t, x) : 0.0;
      if (y > peak_y + 1e-9) {
        peak_y = y;
        peak_x = x;
      }
      o << num(px(x)) << ',' << num(py(std::clamp(y, 0.0, 1.0))) << ' ';
    }
    o << "\"/>\n<text x=\"" << num(px(peak_x)) << "\" y=\"" << num(py(std::min(peak_y, 1.0)) - 4)
      << "\" fill=\"" << colour << "\" class=\"term\">" << esc(t.name) << "</text>\n";
  }
}

// The rule table of a block whose rules are "if a is A and b is B [and c is C] then ...".
bool rule_table(std::ostringstream& o, double& top, const Engine& e, const RuleBlock& block) {
  if (e.inputs.size() < 2 || e.inputs.size() > 3) return false;
  std::map<std::vector<std::size_t>, std::string> cells;
  for (const auto& r : block.rules) {
    std::vector<std::size_t> key(e.inputs.size(), SIZE_MAX);
    for (const auto& n : r.antecedent) {
      if (n.kind == Expression::Kind::kOr) return false;
      if (n.kind != Expression::Kind::kProposition) continue;
      const auto& p = n.proposition;
      if (p.output || p.any || !p.hedges.empty() || key[p.variable] != SIZE_MAX) return false;
      key[p.variable] = p.term;
    }
    for (auto k : key) {
      if (k == SIZE_MAX) return false;
    }
    std::string text;
    for (const auto& c : r.consequent) {
      if (!text.empty()) text += ", ";
      text += e.outputs[c.variable].terms[c.term].name;
    }
    cells[key] = text;
  }
  const bool three = e.inputs.size() == 3;
  const auto& rows = e.inputs[three ? 1 : 0];
  const auto& cols = e.inputs[three ? 2 : 1];
  const std::size_t tables = three ? e.inputs[0].terms.size() : 1;
  const double cw = 150, ch = 22;
  for (std::size_t t = 0; t < tables; ++t) {
    const std::string heading =
        "rules" + (three ? " — " + e.inputs[0].name + " is " + e.inputs[0].terms[t].name : "") +
        " (rows: " + rows.name + ", columns: " + cols.name + ")";
    o << "<text x=\"" << kLeft << "\" y=\"" << num(top + 18) << "\" class=\"title\">"
      << esc(heading) << "</text>\n";
    double y = top + 30;
    for (std::size_t c = 0; c < cols.terms.size(); ++c) {
      o << "<text x=\"" << num(kLeft + 90 + cw * static_cast<double>(c)) << "\" y=\"" << num(y + 15)
        << "\" class=\"head\">" << esc(cols.terms[c].name) << "</text>\n";
    }
    for (std::size_t r = 0; r < rows.terms.size(); ++r) {
      y += ch;
      o << "<text x=\"" << kLeft << "\" y=\"" << num(y + 15) << "\" class=\"head\">"
        << esc(rows.terms[r].name) << "</text>\n";
      for (std::size_t c = 0; c < cols.terms.size(); ++c) {
        std::vector<std::size_t> key =
            three ? std::vector<std::size_t>{t, r, c} : std::vector<std::size_t>{r, c};
        const auto it = cells.find(key);
        const double x = kLeft + 90 + cw * static_cast<double>(c);
        o << "<rect x=\"" << num(x - 4) << "\" y=\"" << num(y) << "\" width=\"" << cw - 4
          << "\" height=\"" << ch - 2 << "\" class=\"cell\"/>\n<text x=\"" << num(x) << "\" y=\""
          << num(y + 15) << "\" class=\"rule\">" << esc(it == cells.end() ? "—" : it->second)
          << "</text>\n";
      }
    }
    top = y + ch + 20;
  }
  return true;
}

}  // namespace

std::string plot_svg(const Engine& e) {
  std::ostringstream body;
  body << "<text x=\"" << kLeft << "\" y=\"22\" class=\"heading\">" << esc(e.name) << "</text>\n";
  if (!e.description.empty())
    body << "<text x=\"" << kLeft << "\" y=\"38\" class=\"tick\" text-anchor=\"start\">"
         << esc(e.description) << "</text>\n";
  double top = kHeader;
  // The x axis says what the variable is: its description (which names the unit), else its name.
  const auto axis = [](const Variable& v) {
    return v.description.empty() ? v.name : v.description;
  };
  for (const auto& v : e.inputs) {
    panel(body, top, "input " + v.name, axis(v), v.minimum, v.maximum, v.terms);
    top += kPanel;
  }
  for (const auto& v : e.outputs) {
    panel(body, top, "output " + v.name, axis(v), v.minimum, v.maximum, v.terms);
    top += kPanel;
  }
  for (const auto& b : e.rule_blocks) rule_table(body, top, e, b);
  return svg::document(
      kWidth, top + 10,
      ".title{font-size:14px;font-weight:bold}.tick{font-size:10px;text-anchor:middle;fill:#555}"
      ".axis{stroke:#333;stroke-width:1}.term{font-size:11px;text-anchor:middle}"
      ".heading{font-size:16px;font-weight:bold}.axislabel{font-size:11px;text-anchor:middle;"
      "fill:#333}.head{font-size:11px;font-weight:bold}.rule{font-size:10px}"
      ".cell{fill:#f4f4f4;stroke:#ccc}",
      body.str());
}

}  // namespace pfnav::fuzzy
