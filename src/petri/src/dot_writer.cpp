#include <sstream>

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

bool all_positioned(const Net& net) {
  for (std::size_t p = 0; p < net.place_count(); ++p)
    if (!net.place(p).position) return false;
  for (std::size_t t = 0; t < net.transition_count(); ++t)
    if (!net.transition(t).position) return false;
  return true;
}

// PNML's y axis points down, Graphviz's up; positions are in points.
std::string pos_attr(const NodeInfo& info) {
  std::ostringstream s;
  s << ", pos=\"" << info.position->x << ',' << -info.position->y << "!\"";
  return s.str();
}
}  // namespace

std::string write_dot(const Net& net) {
  const bool pinned = all_positioned(net);
  std::ostringstream out;
  out << "digraph " << quoted(net.id().empty() ? "net" : net.id()) << " {\n"
      << "  rankdir=LR;\n  node [fontname=\"Helvetica\", fontsize=10];\n";
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    const auto& info = net.place(p);
    const auto tokens = net.initial_marking()[p];
    std::string label = info.id;
    if (tokens == 1) label += "\n●";
    if (tokens > 1) label += "\n" + std::to_string(tokens);
    out << "  " << quoted(info.id) << " [shape=circle, label=" << quoted(label)
        << ", tooltip=" << quoted(info.name) << (pinned ? pos_attr(info) : "") << "];\n";
  }
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    const auto& info = net.transition(t);
    out << "  " << quoted(info.id) << " [shape=box, style=filled, fillcolor=\"#333333\", "
        << "fontcolor=white, label=" << quoted(info.id) << ", tooltip=" << quoted(info.name)
        << (pinned ? pos_attr(info) : "") << "];\n";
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
