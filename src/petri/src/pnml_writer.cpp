#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_set>

#include "pfnav/petri/pnml.hpp"

namespace pfnav::petri {

namespace {

// XML text and attribute values: the five characters XML reserves and the control characters
// (as references, so that a reader's line-end normalisation cannot change them) escaped.
std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += "&#" + std::to_string(static_cast<unsigned char>(c)) + ";";
        else
          out += c;
    }
  }
  return out;
}

// The shortest text that reads back as the same double ("40", "12.5").
std::string number(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return {buffer, end};
}

std::string label(std::string_view element, std::string_view text) {
  return "<" + std::string(element) + "><text>" + escaped(text) + "</text></" +
         std::string(element) + ">";
}

class PnmlText {
 public:
  void line(int depth, const std::string& text) {
    out_.append(static_cast<std::size_t>(depth) * 2, ' ');
    out_ += text;
    out_ += '\n';
  }

  void node(const char* kind, const NodeInfo& info, Tokens marking) {
    line(3, std::string("<") + kind + " id=\"" + escaped(info.id) + "\">");
    line(4, label("name", info.name));
    if (info.position)
      line(4, "<graphics><position x=\"" + number(info.position->x) + "\" y=\"" +
                  number(info.position->y) + "\"/></graphics>");
    if (marking != 0) line(4, label("initialMarking", std::to_string(marking)));
    line(3, std::string("</") + kind + ">");
  }

  // Arc ids are `source-target`, made unique against every id already written.
  void arc(const std::string& source, const std::string& target, Tokens weight) {
    std::string id = source + "-" + target;
    for (int n = 2; !used_.insert(id).second; ++n)
      id = source + "-" + target + "-" + std::to_string(n);
    const std::string head = "<arc id=\"" + escaped(id) + "\" source=\"" + escaped(source) +
                             "\" target=\"" + escaped(target) + "\"";
    if (weight == 1) {
      line(3, head + "/>");
      return;
    }
    line(3, head + ">");
    line(4, label("inscription", std::to_string(weight)));
    line(3, "</arc>");
  }

  void reserve_id(const std::string& id) { used_.insert(id); }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
  std::unordered_set<std::string> used_;
};

std::string comment_block(const std::string& comment) {
  if (comment.find("--") != std::string::npos)
    throw std::invalid_argument("an XML comment may not contain '--'");
  std::string out = "<!-- ";
  for (const char c : comment) out += c == '\n' ? std::string("\n     ") : std::string(1, c);
  while (!out.empty() && (out.back() == ' ' || out.back() == '\n')) out.pop_back();
  return out + " -->\n";
}

}  // namespace

std::string write_pnml(const Net& net, const PnmlWriteOptions& options) {
  PnmlText xml;
  std::string head = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  if (!options.comment.empty()) head += comment_block(options.comment);
  xml.line(0, "<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">");
  const std::string id = net.id().empty() ? "net" : net.id();
  xml.line(1, "<net id=\"" + escaped(id) +
                  "\" type=\"http://www.pnml.org/version-2009/grammar/ptnet\">");
  // The reader defaults a missing name to the id: write only a name that says more.
  if (!net.name().empty() && net.name() != id) xml.line(2, label("name", net.name()));
  xml.line(2, "<page id=\"" + escaped(options.page_id) + "\">");
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    xml.node("place", net.place(p), net.initial_marking()[p]);
    xml.reserve_id(net.place(p).id);
  }
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    xml.node("transition", net.transition(t), 0);
    xml.reserve_id(net.transition(t).id);
  }
  xml.reserve_id(id);
  xml.reserve_id(options.page_id);
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    for (const auto& a : net.pre(t)) xml.arc(net.place(a.place).id, net.transition(t).id, a.weight);
    for (const auto& a : net.post(t))
      xml.arc(net.transition(t).id, net.place(a.place).id, a.weight);
  }
  xml.line(2, "</page>");
  xml.line(1, "</net>");
  xml.line(0, "</pnml>");
  return head + xml.take();
}

}  // namespace pfnav::petri
