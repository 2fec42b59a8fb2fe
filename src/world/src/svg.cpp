#include "pfnav/world/svg.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace pfnav::world {

namespace {
constexpr double kScale = 300.0;  // px per metre
constexpr double kMargin = 40.0;
// The start is drawn in black, a ring with a heading tick: no place's path colour is mistaken
// for it.
constexpr const char* kStartColor = "#000000";
// Marks this near each other (2 cm) of one kind are drawn once, with their count.
constexpr double kStackM = 0.02;

// One picture of a world, drawn layer by layer into one stream.
class WorldPicture {
 public:
  explicit WorldPicture(const World& w) : w_(w) {
    o_.precision(1);
    o_ << std::fixed;
  }

  double width() const { return w_.width() * kScale + 2 * kMargin + 160; }  // room for a legend
  double height() const { return w_.height() * kScale + 2 * kMargin + 20; }
  double x_of(double x) const { return kMargin + x * kScale; }
  double y_of(double y) const { return kMargin + 20 + (w_.height() - y) * kScale; }
  std::string px(Vec2 p) const {
    std::ostringstream o;
    o.precision(1);
    o << std::fixed << x_of(p.x) << "," << y_of(p.y);
    return o.str();
  }

  void header(const std::string& title) {
    o_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width() << "\" height=\""
       << height() << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    o_ << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o_ << "<text x=\"" << kMargin << "\" y=\"20\" font-size=\"14\">"
       << (title.empty() ? w_.name() : title) << " — " << w_.width() << " m × " << w_.height()
       << " m</text>\n";
  }

  // Grid every 10 cm, labels every 50 cm.
  void grid() {
    for (int i = 0; i * 0.1 <= w_.width() + 1e-9; ++i) {
      const double x = i * 0.1;
      o_ << "<line x1=\"" << x_of(x) << "\" y1=\"" << kMargin + 20 << "\" x2=\"" << x_of(x)
         << "\" y2=\"" << kMargin + 20 + w_.height() * kScale << "\" stroke=\"#eee\"/>\n";
      if (i % 5 == 0)
        o_ << "<text x=\"" << x_of(x) - 8 << "\" y=\"" << height() - 4 << "\">" << x << "</text>\n";
    }
    for (int j = 0; j * 0.1 <= w_.height() + 1e-9; ++j) {
      const double y = j * 0.1;
      const double yy = y_of(y);
      o_ << "<line x1=\"" << kMargin << "\" y1=\"" << yy << "\" x2=\"" << x_of(w_.width())
         << "\" y2=\"" << yy << "\" stroke=\"#eee\"/>\n";
      if (j % 5 == 0) o_ << "<text x=\"4\" y=\"" << yy + 4 << "\">" << y << "</text>\n";
    }
  }

  void cells(const std::vector<SvgCell>& cells) {
    for (const auto& c : cells) {
      const double cx = x_of(c.at.x), cy = y_of(c.at.y);
      const double half = c.size_m * kScale / 2;
      o_ << "<rect x=\"" << cx - half << "\" y=\"" << cy - half << "\" width=\"" << 2 * half
         << "\" height=\"" << 2 * half << "\" fill=\"" << c.color << "\" transform=\"rotate("
         << -c.angle * 180 / 3.14159265358979 << " " << cx << " " << cy << ")\"/>\n";
    }
  }

  void walls_and_obstacles() {
    o_ << "<rect x=\"" << kMargin << "\" y=\"" << kMargin + 20 << "\" width=\""
       << w_.width() * kScale << "\" height=\"" << w_.height() * kScale
       << "\" fill=\"none\" stroke=\"#333\" stroke-width=\"4\"/>\n";
    for (const auto& ob : w_.obstacles()) {
      o_ << "<polygon points=\"";
      for (const auto& p : ob.polygon) o_ << px(p) << " ";
      o_ << "\" fill=\"#9e9e9e\" stroke=\"#555\"/>\n";
    }
  }

  void paths(const std::vector<SvgPath>& paths) {
    for (const auto& path : paths) {
      if (path.points.size() < 2) continue;
      o_ << "<polyline points=\"";
      for (const auto& p : path.points) o_ << px(p) << " ";
      o_ << "\" fill=\"none\" stroke=\"" << path.color << "\" stroke-width=\"2\"/>\n";
    }
  }

  void target_and_start() {
    const auto& t = w_.target();
    o_ << "<circle cx=\"" << x_of(t.center.x) << "\" cy=\"" << y_of(t.center.y) << "\" r=\""
       << std::max(3.0, t.radius * kScale) << "\" fill=\"" << t.color << "\" stroke=\"#000\"/>\n";
    const auto& s = w_.start();
    const Vec2 tip{s.x + 0.08 * std::cos(s.heading), s.y + 0.08 * std::sin(s.heading)};
    o_ << "<circle cx=\"" << x_of(s.x) << "\" cy=\"" << y_of(s.y)
       << "\" r=\"6\" fill=\"none\" stroke=\"" << kStartColor << "\" stroke-width=\"2\"/>\n";
    o_ << "<polyline points=\"" << px({s.x, s.y}) << " " << px(tip) << "\" stroke=\"" << kStartColor
       << "\" stroke-width=\"3\"/>\n";
  }

  // A mark's symbol centred at (cx, cy): "x" a cross, "o" a ring, "end" a square, else a dot.
  void symbol(const std::string& kind, const std::string& color, double cx, double cy) {
    if (kind == "x") {
      o_ << "<path d=\"M" << cx - 6 << "," << cy - 6 << " L" << cx + 6 << "," << cy + 6 << " M"
         << cx - 6 << "," << cy + 6 << " L" << cx + 6 << "," << cy - 6 << "\" stroke=\"" << color
         << "\" stroke-width=\"2\"/>\n";
    } else if (kind == "end") {
      o_ << "<rect x=\"" << cx - 5 << "\" y=\"" << cy - 5 << "\" width=\"10\" height=\"10\" fill=\""
         << color << "\"/>\n";
    } else {
      o_ << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << (kind == "o" ? 7 : 3)
         << "\" fill=\"" << (kind == "o" ? "none" : color) << "\" stroke=\"" << color
         << "\" stroke-width=\"2\"/>\n";
    }
  }

  // Marks of one kind within kStackM of each other are one symbol with their count beside it
  // (sixteen collisions in one corner are not one cross).
  void marks(const std::vector<SvgMark>& marks) {
    std::vector<bool> drawn(marks.size(), false);
    for (std::size_t i = 0; i < marks.size(); ++i) {
      if (drawn[i]) continue;
      const auto& m = marks[i];
      int count = 0;
      for (std::size_t j = i; j < marks.size(); ++j) {
        const auto& n = marks[j];
        if (drawn[j] || n.symbol != m.symbol || n.color != m.color || n.label != m.label ||
            norm(n.at - m.at) > kStackM)
          continue;
        drawn[j] = true;
        ++count;
      }
      const double cx = x_of(m.at.x), cy = y_of(m.at.y);
      symbol(m.symbol, m.color, cx, cy);
      if (count > 1)
        o_ << "<text x=\"" << cx + 8 << "\" y=\"" << cy - 6 << "\" font-size=\"11\" fill=\""
           << m.color << "\">" << count << "</text>\n";
    }
  }

  // Legend: start, target, then each labelled path colour (a line) and mark (its symbol).
  void legend(const std::vector<SvgPath>& paths, const std::vector<SvgMark>& marks) {
    double ly = kMargin + 30;
    const double lx = kMargin + w_.width() * kScale + 20;
    const auto label = [&](const std::string& text) {
      o_ << "<text x=\"" << lx + 18 << "\" y=\"" << ly + 1 << "\">" << text << "</text>\n";
      ly += 18;
    };
    o_ << "<circle cx=\"" << lx + 6 << "\" cy=\"" << ly - 3 << "\" r=\"5\" fill=\"none\" stroke=\""
       << kStartColor << "\" stroke-width=\"2\"/>\n";
    label("start");
    o_ << "<circle cx=\"" << lx + 6 << "\" cy=\"" << ly - 3 << "\" r=\"5\" fill=\""
       << w_.target().color << "\" stroke=\"#000\"/>\n";
    label("target");
    std::set<std::string> seen;
    for (const auto& p : paths) {
      if (p.label.empty() || !seen.insert(p.label).second) continue;
      o_ << "<line x1=\"" << lx << "\" y1=\"" << ly - 3 << "\" x2=\"" << lx + 12 << "\" y2=\""
         << ly - 3 << "\" stroke=\"" << p.color << "\" stroke-width=\"3\"/>\n";
      label(p.label);
    }
    for (const auto& m : marks) {
      if (m.label.empty() || !seen.insert(m.label).second) continue;
      symbol(m.symbol, m.color, lx + 6, ly - 3);
      label(m.label);
    }
  }

  std::string finish() {
    o_ << "</svg>\n";
    return o_.str();
  }

 private:
  const World& w_;
  std::ostringstream o_;
};

}  // namespace

std::string world_svg(const World& w, const std::vector<SvgPath>& paths,
                      const std::vector<SvgMark>& marks, const std::string& title,
                      const std::vector<SvgCell>& cells) {
  WorldPicture picture(w);
  picture.header(title);
  picture.grid();
  picture.cells(cells);
  picture.walls_and_obstacles();
  picture.paths(paths);
  picture.target_and_start();
  picture.marks(marks);
  picture.legend(paths, marks);
  return picture.finish();
}

}  // namespace pfnav::world
