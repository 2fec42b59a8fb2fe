#include <pugixml.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/common/text.hpp"
#include "pfnav/petri/pnml.hpp"

namespace pfnav::petri {

namespace {

constexpr int kMaxPageDepth = 256;

// Parse, then verify, then build: the reader collects nodes with their positions first, reports
// every problem it finds, and only then hands a consistent description to the NetBuilder.
class PnmlReader {
 public:
  PnmlReader(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  Net read() {
    // XML in UTF-8 must be UTF-8 (a UTF-16 file, with its byte order mark, pugixml converts).
    const bool utf16 = text_.size() >= 2 && ((static_cast<unsigned char>(text_[0]) == 0xFF &&
                                              static_cast<unsigned char>(text_[1]) == 0xFE) ||
                                             (static_cast<unsigned char>(text_[0]) == 0xFE &&
                                              static_cast<unsigned char>(text_[1]) == 0xFF));
    if (const auto bad = utf16 ? -1 : invalid_utf8_at(text_); bad >= 0)
      throw InputError(diag(bad, "xml", "not UTF-8 text (byte " + std::to_string(bad + 1) + ")"));
    pugi::xml_document doc;
    const auto parsed = doc.load_buffer(text_.data(), text_.size(),
                                        pugi::parse_default | pugi::parse_ws_pcdata_single);
    if (!parsed) {
      throw InputError(
          diag(parsed.offset, "xml", std::string("malformed XML: ") + parsed.description()));
    }
    const auto root = doc.child("pnml");
    if (!root) {
      throw InputError(diag(doc.first_child(), "pnml", "the root element must be <pnml>"));
    }
    const auto net = root.child("net");
    if (!net) throw InputError(diag(root, "pnml", "<pnml> has no <net>"));
    check_type(net);
    builder_.set_id(net.attribute("id").value());
    builder_.set_name(text_of(net.child("name")).value_or(net.attribute("id").value()));
    collect(net, 0);
    resolve_references();
    add_arcs();
    if (!problems_.empty()) throw InputError(std::move(problems_));
    return std::move(builder_).build();
  }

 private:
  struct NodeRef {
    bool is_place;
    std::uint32_t index;
  };
  struct PendingRef {
    std::string id, ref;
    pugi::xml_node node;
  };

  Diagnostic diag(std::ptrdiff_t offset, Category category, std::string message) const {
    return Diagnostic{file_, position_of_offset(text_, offset), category, std::move(message), {}};
  }
  // pugixml's offset is the element name's; point at its '<' instead.
  Diagnostic diag(pugi::xml_node node, Category category, std::string message) const {
    std::ptrdiff_t offset = node ? node.offset_debug() : -1;
    if (offset > 0 && text_[static_cast<std::size_t>(offset - 1)] == '<') --offset;
    return diag(offset, category, std::move(message));
  }
  void problem(pugi::xml_node node, std::string message) {
    problems_.push_back(diag(node, "pnml", std::move(message)));
  }

  void check_type(pugi::xml_node net) {
    const std::string type = net.attribute("type").value();
    if (!type.empty() && type.find("ptnet") == std::string::npos) {
      throw InputError(diag(
          net, "pnml", "unsupported net type '" + type + "' (only P/T nets, 'ptnet', are read)"));
    }
  }

  static std::optional<std::string> text_of(pugi::xml_node labelled) {
    if (!labelled) return std::nullopt;
    const auto text = labelled.child("text");
    if (!text) return std::nullopt;
    std::string s = text.text().get();
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return std::string();
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
  }

  // A non-negative integer that fits Tokens; `what` names it in the message.
  std::optional<Tokens> parse_count(pugi::xml_node label, const std::string& what,
                                    const std::string& owner) {
    const auto text = text_of(label);
    if (!text) {
      problem(label, what + " of '" + owner + "' has no <text>");
      return std::nullopt;
    }
    std::uint64_t value = 0;
    const char* b = text->data();
    const char* e = b + text->size();
    const auto [ptr, ec] = std::from_chars(b, e, value);
    if (!text->empty() && (*text)[0] == '-') {
      problem(label, what + " of '" + owner + "' is negative: '" + *text + "'");
      return std::nullopt;
    }
    if (text->empty() || ec != std::errc() || ptr != e) {
      problem(label, what + " of '" + owner + "' is not a non-negative integer: '" + *text + "'");
      return std::nullopt;
    }
    if (value > std::numeric_limits<Tokens>::max()) {
      problem(label, what + " of '" + owner + "' exceeds " +
                         std::to_string(std::numeric_limits<Tokens>::max()) + ": '" + *text + "'");
      return std::nullopt;
    }
    return static_cast<Tokens>(value);
  }

  std::optional<Point> position_of(pugi::xml_node node) {
    const auto pos = node.child("graphics").child("position");
    if (!pos) return std::nullopt;
    const double x = pos.attribute("x").as_double(), y = pos.attribute("y").as_double();
    // A drawing position that is no finite number (1e309, nan) would be written out as inf.
    if (!std::isfinite(x) || !std::isfinite(y)) {
      problem(pos, "a position's x and y are finite numbers");
      return std::nullopt;
    }
    return Point{x, y};
  }

  // Returns the id, or empty after reporting a problem.
  std::string claim_id(pugi::xml_node node) {
    std::string id = node.attribute("id").value();
    if (id.empty()) {
      problem(node, std::string("<") + node.name() + "> has no id");
      return {};
    }
    const auto [it, fresh] = first_seen_.emplace(id, node.offset_debug() - 1);
    if (!fresh) {
      const auto first = position_of_offset(text_, it->second);
      problem(node, "duplicate id '" + id + "' (first defined at line " +
                        std::to_string(first.line) + ")");
      return {};
    }
    return id;
  }

  void collect(pugi::xml_node container, int depth) {
    if (depth > kMaxPageDepth) {
      problem(container, "pages nested deeper than " + std::to_string(kMaxPageDepth));
      return;
    }
    for (auto child : container.children()) {
      const std::string_view name = child.name();
      if (name == "page") {
        claim_id(child);
        collect(child, depth + 1);
      } else if (name == "place") {
        add_place(child);
      } else if (name == "transition") {
        add_transition(child);
      } else if (name == "arc") {
        if (!claim_id(child).empty()) arcs_.push_back(child);
      } else if (name == "referencePlace" || name == "referenceTransition") {
        auto id = claim_id(child);
        if (!id.empty()) references_.push_back({id, child.attribute("ref").value(), child});
      }
      // <name>, <toolspecific>, <graphics> and unknown labels are ignored.
    }
  }

  void add_place(pugi::xml_node node) {
    auto id = claim_id(node);
    if (id.empty()) return;
    Tokens tokens = 0;
    if (const auto im = node.child("initialMarking")) {
      tokens = parse_count(im, "initial marking", id).value_or(0);
    }
    NodeInfo info{id, text_of(node.child("name")).value_or(id), position_of(node)};
    nodes_.emplace(id, NodeRef{true, builder_.add_place(std::move(info), tokens)});
  }

  void add_transition(pugi::xml_node node) {
    auto id = claim_id(node);
    if (id.empty()) return;
    NodeInfo info{id, text_of(node.child("name")).value_or(id), position_of(node)};
    nodes_.emplace(id, NodeRef{false, builder_.add_transition(std::move(info))});
  }

  // Reference nodes may point at other references; chains are followed, cycles rejected.
  void resolve_references() {
    std::unordered_map<std::string, const PendingRef*> by_id;
    for (const auto& r : references_) by_id.emplace(r.id, &r);
    for (const auto& r : references_) {
      std::string target = r.ref;
      std::size_t hops = 0;
      while (by_id.count(target) && hops <= references_.size()) {
        target = by_id[target]->ref;
        ++hops;
      }
      const auto it = nodes_.find(target);
      if (hops > references_.size()) {
        problem(r.node, "reference '" + r.id + "' is part of a reference cycle");
      } else if (it == nodes_.end()) {
        problem(r.node, "reference '" + r.id + "' points at unknown node '" + r.ref + "'");
      } else if (it->second.is_place != (std::string_view(r.node.name()) == "referencePlace")) {
        problem(r.node, "reference '" + r.id + "' points at '" + target + "' of the wrong kind");
      } else {
        nodes_.emplace(r.id, it->second);
      }
    }
  }

  void add_arcs() {
    for (auto arc : arcs_) {
      const std::string id = arc.attribute("id").value();
      const std::string label = id.empty() ? std::string("<arc>") : "arc '" + id + "'";
      const std::string source = arc.attribute("source").value();
      const std::string target = arc.attribute("target").value();
      const auto s = nodes_.find(source);
      const auto t = nodes_.find(target);
      bool ok = true;
      if (s == nodes_.end()) {
        problem(arc, label + " has unknown source '" + source + "'");
        ok = false;
      }
      if (t == nodes_.end()) {
        problem(arc, label + " has unknown target '" + target + "'");
        ok = false;
      }
      if (!ok) continue;
      if (s->second.is_place == t->second.is_place) {
        problem(arc, label + " joins two " + (s->second.is_place ? "places" : "transitions") +
                         " ('" + source + "' -> '" + target + "')");
        continue;
      }
      Tokens weight = 1;
      if (const auto ins = arc.child("inscription")) {
        const auto w = parse_count(ins, "inscription", id.empty() ? source + "->" + target : id);
        if (!w) continue;
        if (*w == 0) {
          problem(ins, label + " has weight 0 (weights must be positive)");
          continue;
        }
        weight = *w;
      }
      const bool fits = s->second.is_place
                            ? builder_.add_input_arc(s->second.index, t->second.index, weight)
                            : builder_.add_output_arc(s->second.index, t->second.index, weight);
      if (!fits) problem(arc, label + ": parallel arcs add up to more than the token range");
    }
  }

  std::string_view text_;
  std::string file_;
  NetBuilder builder_;
  std::vector<Diagnostic> problems_;
  std::unordered_map<std::string, std::ptrdiff_t> first_seen_;
  std::unordered_map<std::string, NodeRef> nodes_;
  std::vector<pugi::xml_node> arcs_;
  std::vector<PendingRef> references_;
};

}  // namespace

Net read_pnml(std::string_view text, const std::string& file) {
  return PnmlReader(text, file).read();
}

Net read_pnml_file(const std::string& path) {
  return read_pnml(read_text_file(path), path);
}

}  // namespace pfnav::petri
