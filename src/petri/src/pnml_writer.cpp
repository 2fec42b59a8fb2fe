#include <pugixml.hpp>

#include <sstream>

#include "pfnav/petri/pnml.hpp"

namespace pfnav::petri {

namespace {
void add_text_label(pugi::xml_node parent, const char* label, const std::string& text) {
  parent.append_child(label).append_child("text").text().set(text.c_str());
}

void add_node(pugi::xml_node page, const char* kind, const NodeInfo& info) {
  auto node = page.append_child(kind);
  node.append_attribute("id").set_value(info.id.c_str());
  add_text_label(node, "name", info.name);
  if (info.position) {
    auto pos = node.append_child("graphics").append_child("position");
    pos.append_attribute("x").set_value(info.position->x);
    pos.append_attribute("y").set_value(info.position->y);
  }
}

void add_arc(pugi::xml_node page, const std::string& source, const std::string& target,
             Tokens weight) {
  auto arc = page.append_child("arc");
  arc.append_attribute("id").set_value((source + "_to_" + target).c_str());
  arc.append_attribute("source").set_value(source.c_str());
  arc.append_attribute("target").set_value(target.c_str());
  if (weight != 1) add_text_label(arc, "inscription", std::to_string(weight));
}
}  // namespace

std::string write_pnml(const Net& net) {
  pugi::xml_document doc;
  auto root = doc.append_child("pnml");
  root.append_attribute("xmlns").set_value("http://www.pnml.org/version-2009/grammar/pnml");
  auto xnet = root.append_child("net");
  const std::string id = net.id().empty() ? "net" : net.id();
  xnet.append_attribute("id").set_value(id.c_str());
  xnet.append_attribute("type").set_value("http://www.pnml.org/version-2009/grammar/ptnet");
  // The reader defaults a missing name to the id: write only a name that says more.
  if (!net.name().empty() && net.name() != id) add_text_label(xnet, "name", net.name());
  auto page = xnet.append_child("page");
  page.append_attribute("id").set_value("page0");
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    add_node(page, "place", net.place(p));
    if (net.initial_marking()[p] != 0) {
      add_text_label(page.last_child(), "initialMarking", std::to_string(net.initial_marking()[p]));
    }
  }
  for (std::size_t t = 0; t < net.transition_count(); ++t)
    add_node(page, "transition", net.transition(t));
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    for (const auto& a : net.pre(t))
      add_arc(page, net.place(a.place).id, net.transition(t).id, a.weight);
    for (const auto& a : net.post(t))
      add_arc(page, net.transition(t).id, net.place(a.place).id, a.weight);
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

}  // namespace pfnav::petri
