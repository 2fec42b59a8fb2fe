#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "pfnav/fault_handling/fault_spec.hpp"
#include "pfnav/yaml/document.hpp"

namespace pfnav::fault_handling {

namespace {

constexpr const char* kCategory = "faults spec";

SourcePosition mark(const YAML::Node& n) {
  const auto m = n.Mark();
  return {m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
}

class SpecReader {
 public:
  explicit SpecReader(std::string file) : file_(std::move(file)) {}

  FaultSpec read(const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "a fault spec is a mapping (net, activities, faults)");
    FaultSpec spec;
    spec.file = file_;
    only_keys(root, {"net", "activities", "faults"});
    if (const auto net = root["net"]) read_net(net, spec);
    const auto activities = root["activities"];
    if (!activities || !activities.IsMap() || activities.size() == 0)
      fail(activities ? activities : root,
           "'activities' maps each place a fault may interrupt to the words names use for it "
           "(P2: searching)");
    for (const auto& kv : activities)
      spec.activities.push_back(
          {name_text(kv.first, "a place id"), name_text(kv.second, "the words"), mark(kv.first)});
    const auto faults = root["faults"];
    if (!faults || !faults.IsSequence() || faults.size() == 0)
      fail(faults ? faults : root, "'faults' is a list of faults (kind recover, hold or stop)");
    for (const auto& f : faults) spec.faults.push_back(read_fault(f));
    return spec;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    throw InputError(Diagnostic{file_, mark(at), kCategory, message, {}});
  }

  void only_keys(const YAML::Node& map, const std::set<std::string>& allowed) const {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, "keys are words");
      const auto key = kv.first.Scalar();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + key + "' (here: " + list + ")");
      }
    }
  }

  // A name or words: one line of printable text.
  std::string name_text(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, what + " is a non-empty string");
    for (const unsigned char c : n.Scalar())
      if (c < 0x20 || c == 0x7f) fail(n, what + " is one line of printable text");
    return n.Scalar();
  }

  // A name template: text with {activity}, {id} or {name}, which add_faults fills in.
  std::string name_template(const YAML::Node& n, const std::string& what) const {
    auto text = name_text(n, what);
    for (std::size_t at = text.find_first_of("{}"); at != std::string::npos;
         at = text.find_first_of("{}", at + 1)) {
      const auto close = text.find('}', at);
      if (text[at] == '}' || close == std::string::npos)
        fail(n, what + ": an unmatched brace in '" + text + "'");
      const auto field = text.substr(at + 1, close - at - 1);
      if (field != "activity" && field != "id" && field != "name")
        fail(n, what + ": '{" + field + "}' is none of {activity}, {id}, {name}");
      at = close;
    }
    return text;
  }

  void read_net(const YAML::Node& net, FaultSpec& spec) const {
    if (!net.IsMap()) fail(net, "'net' is a mapping (id, name, comment)");
    only_keys(net, {"id", "name", "comment"});
    if (const auto id = net["id"]) spec.net_id = name_text(id, "'net.id'");
    if (const auto name = net["name"]) spec.net_name = name_text(name, "'net.name'");
    if (const auto comment = net["comment"]) {
      if (!comment.IsScalar()) fail(comment, "'net.comment' is text");
      spec.comment = comment.Scalar();
      for (const unsigned char c : spec.comment)
        if ((c < 0x20 && c != '\n') || c == 0x7f)
          fail(comment, "'net.comment' is printable text (lines, no control characters)");
      if (spec.comment.find("--") != std::string::npos)
        fail(comment, "'net.comment' may not contain '--' (it becomes an XML comment)");
    }
  }

  petri::Point point(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, what + " is [x, y]");
    const auto coordinate = [&](const YAML::Node& c) {
      double v = 0;
      if (!c.IsScalar() || !YAML::convert<double>::decode(c, v) || !std::isfinite(v) ||
          std::abs(v) > 1e6)
        fail(c, what + ": a coordinate is a number from -1000000 to 1000000");
      return v;
    };
    return {coordinate(n[0]), coordinate(n[1])};
  }

  std::vector<PlaceRef> place_list(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() == 0) fail(n, what + " is a list of place ids");
    std::vector<PlaceRef> out;
    std::set<std::string> seen;
    for (const auto& item : n) {
      const auto id = name_text(item, "a place id");
      if (!seen.insert(id).second) fail(item, what + " names '" + id + "' twice");
      out.push_back({id, mark(item)});
    }
    return out;
  }

  FaultPlace fault_place(const YAML::Node& n) const {
    if (!n.IsMap()) fail(n, "'place' is a mapping (id, name, activity, at)");
    only_keys(n, {"id", "name", "activity", "at"});
    FaultPlace p;
    p.where = mark(n);
    if (const auto id = n["id"]) p.id = name_text(id, "'place.id'");
    if (!n["name"]) fail(n, "the place needs a 'name'");
    p.name = name_text(n["name"], "'place.name'");
    if (const auto words = n["activity"]) p.words = name_text(words, "'place.activity'");
    if (const auto at = n["at"]) p.at = point(at, "'place.at'");
    return p;
  }

  Fault read_fault(const YAML::Node& n) const {
    if (!n.IsMap()) fail(n, "a fault is a mapping (name, kind, from, place, enter, ...)");
    Fault f;
    f.where = mark(n);
    const auto kind = n["kind"];
    if (!kind || !kind.IsScalar()) fail(n, "a fault needs a 'kind': recover, hold or stop");
    if (kind.Scalar() == "recover") {
      f.kind = Fault::Kind::kRecover;
      only_keys(n, {"name", "kind", "from", "except", "place", "enter", "leave", "resume"});
    } else if (kind.Scalar() == "hold") {
      f.kind = Fault::Kind::kHold;
      only_keys(n, {"name", "kind", "from", "except", "place", "enter", "leave", "offset"});
    } else if (kind.Scalar() == "stop") {
      f.kind = Fault::Kind::kStop;
      only_keys(n, {"name", "kind", "from", "except", "place", "enter"});
    } else {
      fail(kind, "unknown kind '" + kind.Scalar() + "' (recover, hold or stop)");
    }
    for (const char* key : {"name", "from", "place", "enter"})
      if (!n[key]) fail(n, "a " + kind.Scalar() + " fault needs '" + key + "'");
    f.name = name_text(n["name"], "'name'");
    const auto from = n["from"];
    if (from.IsScalar() && from.Scalar() == "all")
      f.from_all = true;
    else
      f.from = place_list(from, "'from' (or 'all')");
    if (const auto except = n["except"]) f.except = place_list(except, "'except'");
    if (f.kind == Fault::Kind::kHold)
      f.hold_name = name_template(n["place"], "'place' (the hold place's name)");
    else
      f.place = fault_place(n["place"]);
    f.enter = name_template(n["enter"], "'enter'");
    if (f.kind != Fault::Kind::kStop) {
      if (!n["leave"]) fail(n, "a " + kind.Scalar() + " fault needs 'leave'");
      f.leave = name_template(n["leave"], "'leave'");
    }
    if (f.kind == Fault::Kind::kRecover) {
      if (!n["resume"]) fail(n, "a recover fault needs 'resume' (the place it leads back to)");
      f.resume = {name_text(n["resume"], "'resume'"), mark(n["resume"])};
    }
    if (const auto offset = n["offset"]) f.offset = point(offset, "'offset'");
    return f;
  }

  std::string file_;
};

}  // namespace

FaultSpec parse_fault_spec(const std::string& text, const std::string& file) {
  return SpecReader(file).read(yaml::load(text, file, kCategory));
}

FaultSpec read_fault_spec_file(const std::string& path) {
  return SpecReader(path).read(yaml::load_file(path, kCategory));
}

}  // namespace pfnav::fault_handling
