#pragma once
// What the SVG pictures of the fuzzy module share: escaped text, numbers, round axis ticks.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace pfnav::fuzzy::svg {

inline std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

inline std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

inline std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// Round tick values over [lo, hi]: steps of 1, 2 or 5 times a power of ten, about six of them.
inline std::vector<double> round_ticks(double lo, double hi) {
  const double raw = (hi - lo) / 6;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (const double k : {1.0, 2.0, 5.0, 10.0}) {
    step = k * power;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return ticks;
}

// A standalone SVG document on a white ground: `style` is the CSS, `body` the drawing.
inline std::string document(double width, double height, const std::string& style,
                            const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
         num(height) + "\" viewBox=\"0 0 " + num(width) + ' ' + num(height) +
         "\" font-family=\"Helvetica, Arial, sans-serif\">\n<style>" + style +
         "</style>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" + body + "</svg>\n";
}

}  // namespace pfnav::fuzzy::svg
