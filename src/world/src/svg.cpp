#include "pfnav/world/svg.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace pfnav::world {

namespace {
constexpr double kScale = 300.0;  // px per metre
constexpr double kMargin = 40.0;
}  // namespace

std::string world_svg(const World& w, const std::vector<SvgPath>& paths,
                      const std::vector<SvgMark>& marks, const std::string& title,
                      const std::vector<SvgCell>& cells) {
  const double width = w.width() * kScale + 2 * kMargin + 160;  // room for a legend
  const double height = w.height() * kScale + 2 * kMargin + 20;
  const auto px = [&](Vec2 p) {
    std::ostringstream o;
    o.precision(1);
    o << std::fixed << kMargin + p.x * kScale << "," << kMargin + 20 + (w.height() - p.y) * kScale;
    return o.str();
  };
  std::ostringstream o;
  o.precision(1);
  o << std::fixed;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << kMargin << "\" y=\"20\" font-size=\"14\">"
    << (title.empty() ? w.name() : title) << " — " << w.width() << " m × " << w.height()
    << " m</text>\n";
  // Grid every 10 cm, labels every 50 cm.
  for (int i = 0; i * 0.1 <= w.width() + 1e-9; ++i) {
    const double x = i * 0.1;
    o << "<line x1=\"" << kMargin + x * kScale << "\" y1=\"" << kMargin + 20 << "\" x2=\""
      << kMargin + x * kScale << "\" y2=\"" << kMargin + 20 + w.height() * kScale
      << "\" stroke=\"#eee\"/>\n";
    if (i % 5 == 0)
      o << "<text x=\"" << kMargin + x * kScale - 8 << "\" y=\"" << height - 4 << "\">" << x
        << "</text>\n";
  }
  for (int j = 0; j * 0.1 <= w.height() + 1e-9; ++j) {
    const double y = j * 0.1;
    const double yy = kMargin + 20 + (w.height() - y) * kScale;
    o << "<line x1=\"" << kMargin << "\" y1=\"" << yy << "\" x2=\"" << kMargin + w.width() * kScale
      << "\" y2=\"" << yy << "\" stroke=\"#eee\"/>\n";
    if (j % 5 == 0) o << "<text x=\"4\" y=\"" << yy + 4 << "\">" << y << "</text>\n";
  }
  for (const auto& c : cells) {
    const double cx = kMargin + c.at.x * kScale, cy = kMargin + 20 + (w.height() - c.at.y) * kScale;
    const double half = c.size_m * kScale / 2;
    o << "<rect x=\"" << cx - half << "\" y=\"" << cy - half << "\" width=\"" << 2 * half
      << "\" height=\"" << 2 * half << "\" fill=\"" << c.color << "\" transform=\"rotate("
      << -c.angle * 180 / 3.14159265358979 << " " << cx << " " << cy << ")\"/>\n";
  }
  o << "<rect x=\"" << kMargin << "\" y=\"" << kMargin + 20 << "\" width=\"" << w.width() * kScale
    << "\" height=\"" << w.height() * kScale
    << "\" fill=\"none\" stroke=\"#333\" stroke-width=\"4\"/>\n";
  for (const auto& ob : w.obstacles()) {
    o << "<polygon points=\"";
    for (const auto& p : ob.polygon) o << px(p) << " ";
    o << "\" fill=\"#9e9e9e\" stroke=\"#555\"/>\n";
  }
  for (const auto& path : paths) {
    if (path.points.size() < 2) continue;
    o << "<polyline points=\"";
    for (const auto& p : path.points) o << px(p) << " ";
    o << "\" fill=\"none\" stroke=\"" << path.color << "\" stroke-width=\"2\"/>\n";
  }
  const auto& t = w.target();
  o << "<circle cx=\"" << kMargin + t.center.x * kScale << "\" cy=\""
    << kMargin + 20 + (w.height() - t.center.y) * kScale << "\" r=\""
    << std::max(3.0, t.radius * kScale) << "\" fill=\"" << t.color << "\" stroke=\"#000\"/>\n";
  const auto& s = w.start();
  const Vec2 tip{s.x + 0.08 * std::cos(s.heading), s.y + 0.08 * std::sin(s.heading)};
  o << "<circle cx=\"" << kMargin + s.x * kScale << "\" cy=\""
    << kMargin + 20 + (w.height() - s.y) * kScale
    << "\" r=\"6\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2\"/>\n";
  o << "<polyline points=\"" << px({s.x, s.y}) << " " << px(tip)
    << "\" stroke=\"#2ca02c\" stroke-width=\"3\"/>\n";
  for (const auto& m : marks) {
    const double cx = kMargin + m.at.x * kScale, cy = kMargin + 20 + (w.height() - m.at.y) * kScale;
    if (m.symbol == "x") {
      o << "<path d=\"M" << cx - 6 << "," << cy - 6 << " L" << cx + 6 << "," << cy + 6 << " M"
        << cx - 6 << "," << cy + 6 << " L" << cx + 6 << "," << cy - 6 << "\" stroke=\"" << m.color
        << "\" stroke-width=\"2\"/>\n";
    } else {
      o << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << (m.symbol == "o" ? 7 : 3)
        << "\" fill=\"" << (m.symbol == "o" ? "none" : m.color) << "\" stroke=\"" << m.color
        << "\" stroke-width=\"2\"/>\n";
    }
  }
  // Legend: start, target, then each labelled path colour and mark.
  double ly = kMargin + 30;
  const double lx = kMargin + w.width() * kScale + 20;
  const auto legend = [&](const std::string& color, const std::string& label) {
    o << "<rect x=\"" << lx << "\" y=\"" << ly - 9 << "\" width=\"12\" height=\"12\" fill=\""
      << color << "\"/><text x=\"" << lx + 18 << "\" y=\"" << ly + 1 << "\">" << label
      << "</text>\n";
    ly += 18;
  };
  legend("#2ca02c", "start");
  legend(t.color, "target");
  std::set<std::string> seen;
  for (const auto& p : paths) {
    if (!p.label.empty() && seen.insert(p.label).second) legend(p.color, p.label);
  }
  for (const auto& m : marks) {
    if (!m.label.empty() && seen.insert(m.label).second) legend(m.color, m.label);
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace pfnav::world
