#pragma once
// A FIS's control surface: one output over a grid of two inputs, the other inputs held at given
// values (by default the middle of their ranges), as MATLAB's gensurf and fuzzylite's
// exporters draw it; and its SVG picture (a heat map with axes and a legend: the output's terms
// as colours when they are intervals, as a categorical output's are, else a colour bar).

#include <string>
#include <utility>
#include <vector>

#include "pfnav/fuzzy/engine.hpp"

namespace pfnav::fuzzy {

struct SurfaceSpec {
  std::string x, y, output;  // "": the first input, the second, the first output
  std::vector<std::pair<std::string, double>> at;  // the other inputs' values
  int columns = 56, rows = 56;
};

struct Surface {
  std::size_t x = 0, y = 1, output = 0;  // the engine's input and output indices
  std::vector<double> at;                // every input's value where it is held (x, y: unused)
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  int columns = 0, rows = 0;
  std::vector<double> values;  // rows × columns, from (x_min, y_min); NaN where undefined
  double value(int column, int row) const {
    return values[static_cast<std::size_t>(row * columns + column)];
  }
  double x_of(int column) const;
  double y_of(int row) const;
};

// InputError (naming `file`) for an unknown variable, x equal to y, an input held twice or an
// input without a finite range.
Surface sample_surface(const Engine& engine, const SurfaceSpec& spec, const std::string& file);

// Whether the output's terms are intervals (Rectangle), so that each value names one of them.
bool categorical(const OutputVariable& output);
// The term a value falls in (the highest membership), or -1.
int term_at(const OutputVariable& output, double value);

std::string surface_svg(const Engine& engine, const Surface& surface);

}  // namespace pfnav::fuzzy
