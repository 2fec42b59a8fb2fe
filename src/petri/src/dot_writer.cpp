#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "pfnav/petri/pnml.hpp"

namespace pfnav::petri {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

// Graphviz's default node sizes, points: a place's circle, a transition's box.
constexpr double kPlaceSize = 36, kBoxWidth = 54, kBoxHeight = 36;

struct Footprint {
  double x, y, width, height;
};

// The PNML positions, when every node has one and no two nodes drawn there would overlap;
// nothing otherwise (then Graphviz lays the net out itself).
std::optional<std::vector<Footprint>> usable_positions(const Net& net) {
  std::vector<Footprint> nodes;
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    const auto& at = net.place(p).position;
    if (!at) return std::nullopt;
    nodes.push_back({at->x, at->y, kPlaceSize, kPlaceSize});
  }
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    const auto& at = net.transition(t).position;
    if (!at) return std::nullopt;
    nodes.push_back({at->x, at->y, kBoxWidth, kBoxHeight});
  }
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = i + 1; j < nodes.size(); ++j)
      if (std::abs(nodes[i].x - nodes[j].x) < (nodes[i].width + nodes[j].width) / 2 &&
          std::abs(nodes[i].y - nodes[j].y) < (nodes[i].height + nodes[j].height) / 2)
        return std::nullopt;
  return nodes;
}

// A name broken into lines of about `width` characters, for a label beside a node.
std::string wrapped(const std::string& name, std::size_t width = 22) {
  std::string out, line;
  std::istringstream words(name);
  for (std::string w; words >> w;) {
    if (!line.empty() && line.size() + 1 + w.size() > width) {
      out += (out.empty() ? "" : "\n") + line;
      line.clear();
    }
    line += (line.empty() ? "" : " ") + w;
  }
  if (!line.empty()) out += (out.empty() ? "" : "\n") + line;
  return out;
}

// PNML's y axis points down, Graphviz's up; positions are in points.
std::string pos_attr(const NodeInfo& info) {
  std::ostringstream s;
  s << ", pos=\"" << info.position->x << ',' << -info.position->y << "!\"";
  return s.str();
}
}  // namespace

std::string write_dot(const Net& net) {
  // Positions that would pile nodes on each other (a net whose PNML has none, or a generated
  // one) are left out: `dot` then ranks the net left to right, and each node's name is written
  // beside it, since no tooltip shows in a printed picture.
  const bool pinned = usable_positions(net).has_value();
  const auto beside = [&](const std::string& name) {
    return pinned || name.empty() ? std::string() : ", xlabel=" + quoted(wrapped(name));
  };
  std::ostringstream out;
  out << "digraph " << quoted(net.id().empty() ? "net" : net.id()) << " {\n"
      << "  rankdir=LR;\n  node [fontname=\"Helvetica\", fontsize=10];\n";
  if (!pinned) out << "  forcelabels=true;\n  nodesep=0.35;\n  ranksep=0.45;\n";
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    const auto& info = net.place(p);
    const auto tokens = net.initial_marking()[p];
    std::string label = info.id;
    if (tokens == 1) label += "\n●";
    if (tokens > 1) label += "\n" + std::to_string(tokens);
    out << "  " << quoted(info.id) << " [shape=circle, label=" << quoted(label)
        << ", tooltip=" << quoted(info.name) << beside(info.name) << (pinned ? pos_attr(info) : "")
        << "];\n";
  }
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    const auto& info = net.transition(t);
    out << "  " << quoted(info.id) << " [shape=box, style=filled, fillcolor=\"#333333\", "
        << "fontcolor=white, label=" << quoted(info.id) << ", tooltip=" << quoted(info.name)
        << beside(info.name) << (pinned ? pos_attr(info) : "") << "];\n";
  }
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    const auto& tid = net.transition(t).id;
    for (const auto& a : net.pre(t)) {
      out << "  " << quoted(net.place(a.place).id) << " -> " << quoted(tid);
      if (a.weight != 1) out << " [label=\"" << a.weight << "\"]";
      out << ";\n";
    }
    for (const auto& a : net.post(t)) {
      out << "  " << quoted(tid) << " -> " << quoted(net.place(a.place).id);
      if (a.weight != 1) out << " [label=\"" << a.weight << "\"]";
      out << ";\n";
    }
  }
  out << "}\n";
  return out.str();
}

}  // namespace pfnav::petri
