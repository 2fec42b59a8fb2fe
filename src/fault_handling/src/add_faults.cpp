#include "pfnav/fault_handling/add_faults.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace pfnav::fault_handling {

namespace {

using petri::NodeInfo;
using petri::Point;

constexpr const char* kCategory = "faults spec";
constexpr double kRowGap = 140;     // a computed fault place: this far below the lowest node
constexpr double kPairSpread = 25;  // a hold place's way in and way out, either side of the line
constexpr double kNearSource = 1.0 / 3;  // a way into a shared fault place: near its source

struct NewArc {
  std::string from, to;
};

// The largest n of the ids `prefix<n>` (0 when none).
unsigned long largest_number(const std::set<std::string>& ids, char prefix) {
  unsigned long largest = 0;
  for (const auto& id : ids) {
    if (id.size() < 2 || id.size() > 9 || id[0] != prefix) continue;
    if (id.find_first_not_of("0123456789", 1) != std::string::npos) continue;
    largest = std::max(largest, std::stoul(id.substr(1)));
  }
  return largest;
}

// The point `along` the way from a to b, moved `across` it.
std::optional<Point> between(const std::optional<Point>& a, const std::optional<Point>& b,
                             double along = 0.5, double across = 0, Point direction = {0, 0}) {
  if (!a || !b) return std::nullopt;
  // `across` moves the point perpendicular to `direction` (rotated a quarter turn).
  const double length = std::hypot(direction.x, direction.y);
  const Point unit = length > 0 ? Point{direction.x / length, direction.y / length} : Point{0, -1};
  // Whole numbers: a layout, not a measurement.
  return Point{std::round(a->x + (b->x - a->x) * along - unit.y * across),
               std::round(a->y + (b->y - a->y) * along + unit.x * across)};
}

class Transformer {
 public:
  Transformer(const petri::Net& nominal, const FaultSpec& spec) : nominal_(nominal), spec_(spec) {}

  FaultNet run() {
    index_nominal();
    read_activities();
    reserve_given_ids();
    next_place_ = largest_number(taken_, 'P') + 1;
    next_transition_ = largest_number(taken_, 'T') + 1;
    for (const auto& f : spec_.faults) add(f);
    return build();
  }

 private:
  struct Place {
    NodeInfo info;
    std::string words;
  };

  [[noreturn]] void fail(SourcePosition at, const std::string& message) const {
    throw InputError(Diagnostic{spec_.file, at, kCategory, message, {}});
  }

  void index_nominal() {
    double lowest = -std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < nominal_.place_count(); ++p) {
      const auto& info = nominal_.place(p);
      places_[info.id] = {info, {}};
      taken_.insert(info.id);
      if (info.position) lowest = std::max(lowest, info.position->y);
    }
    for (std::size_t t = 0; t < nominal_.transition_count(); ++t) {
      const auto& info = nominal_.transition(t);
      taken_.insert(info.id);
      if (info.position) lowest = std::max(lowest, info.position->y);
    }
    lowest_ = std::isfinite(lowest) ? lowest : 0;
  }

  void read_activities() {
    for (const auto& a : spec_.activities) {
      const auto it = places_.find(a.place);
      if (it == places_.end()) fail(a.where, "the net has no place '" + a.place + "'");
      it->second.words = a.words;
      all_.push_back(a.place);
    }
  }

  void reserve_given_ids() {
    for (const auto& f : spec_.faults) {
      if (f.kind == Fault::Kind::kHold || f.place.id.empty()) continue;
      if (!taken_.insert(f.place.id).second)
        fail(f.place.where, "the id '" + f.place.id + "' is taken (by the net or another fault)");
    }
  }

  std::string fill(const std::string& pattern, const std::string& source, SourcePosition at) const {
    const auto& place = places_.at(source);
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
      if (pattern[i] != '{') {
        out += pattern[i];
        continue;
      }
      const auto close = pattern.find('}', i);
      const auto field = pattern.substr(i + 1, close - i - 1);
      if (field == "activity") {
        if (place.words.empty())
          fail(at, "'" + source + "' has no words for {activity} in '" + pattern +
                       "' (list it under 'activities')");
        out += place.words;
      } else {
        out += field == "id" ? source : place.info.name;
      }
      i = close;
    }
    return out;
  }

  std::vector<PlaceRef> sources(const Fault& f) const {
    std::vector<PlaceRef> out;
    if (f.from_all) {
      for (const auto& id : all_) out.push_back({id, f.where});
    } else {
      for (const auto& ref : f.from) {
        if (!places_.count(ref.id))
          fail(ref.where, "'" + ref.id + "' is no place of the net or of an earlier fault");
        out.push_back(ref);
      }
    }
    for (const auto& ex : f.except) {
      const auto it =
          std::find_if(out.begin(), out.end(), [&](const PlaceRef& r) { return r.id == ex.id; });
      if (it == out.end()) fail(ex.where, "'" + ex.id + "' is not among the fault's sources");
      out.erase(it);
    }
    if (out.empty()) fail(f.where, "the fault '" + f.name + "' has no source left");
    for (const auto& s : out)
      if (stop_ids_.count(s.id)) fail(s.where, "'" + s.id + "' is a stop place: nothing leaves it");
    return out;
  }

  std::string new_id(char prefix) {
    auto& next = prefix == 'P' ? next_place_ : next_transition_;
    std::string id;
    do id = prefix + std::to_string(next++);
    while (!taken_.insert(id).second);
    return id;
  }

  std::optional<Point> position_of(const std::string& place) const {
    return places_.at(place).info.position;
  }

  void add_transition(std::string name, std::optional<Point> at, const std::string& from,
                      const std::string& to) {
    const auto id = new_id('T');
    added_.back().transitions.push_back(id);
    transitions_.push_back({id, std::move(name), at});
    arcs_.push_back({from, id});
    arcs_.push_back({id, to});
  }

  // The one place of a recover or stop fault.
  std::string add_single_place(const Fault& f, const std::vector<PlaceRef>& from) {
    Place p{{f.place.id, f.place.name, f.place.at}, f.place.words};
    if (p.info.id.empty()) p.info.id = new_id('P');
    if (!p.info.position) {
      double x = 0;
      std::size_t placed = 0;
      for (const auto& s : from)
        if (const auto at = position_of(s.id)) x += at->x, ++placed;
      if (placed == from.size())
        p.info.position =
            Point{std::round(x / static_cast<double>(placed)), lowest_ + kRowGap * ++rows_};
    }
    (f.place.id.empty() ? numbered_ : given_).push_back(p.info);
    added_.back().places.push_back(p.info.id);
    places_[p.info.id] = p;
    return p.info.id;
  }

  void add(const Fault& f) {
    const auto from = sources(f);
    added_.push_back({f.name, f.kind, from.size(), {}, {}});
    if (f.kind == Fault::Kind::kHold) {
      for (const auto& s : from) add_hold(f, s);
      return;
    }
    const auto place = add_single_place(f, from);
    for (const auto& s : from)
      add_transition(fill(f.enter, s.id, s.where),
                     between(position_of(s.id), position_of(place), kNearSource), s.id, place);
    if (f.kind == Fault::Kind::kStop) {
      stop_ids_.insert(place);
      return;
    }
    if (!places_.count(f.resume.id))
      fail(f.resume.where, "'" + f.resume.id + "' is no place of the net or of an earlier fault");
    add_transition(fill(f.leave, place, f.place.where),
                   between(position_of(place), position_of(f.resume.id)), place, f.resume.id);
    returning_ids_.push_back(place);
    if (!f.place.words.empty()) all_.push_back(place);
  }

  void add_hold(const Fault& f, const PlaceRef& source) {
    const auto at = position_of(source.id);
    Place hold{{new_id('P'), fill(f.hold_name, source.id, source.where), std::nullopt}, {}};
    if (at) hold.info.position = Point{at->x + f.offset.x, at->y + f.offset.y};
    numbered_.push_back(hold.info);
    added_.back().places.push_back(hold.info.id);
    places_[hold.info.id] = hold;
    returning_ids_.push_back(hold.info.id);
    add_transition(fill(f.enter, source.id, source.where),
                   between(at, hold.info.position, 0.5, -kPairSpread, f.offset), source.id,
                   hold.info.id);
    add_transition(fill(f.leave, source.id, source.where),
                   between(at, hold.info.position, 0.5, kPairSpread, f.offset), hold.info.id,
                   source.id);
  }

  FaultNet build() const {
    petri::NetBuilder b;
    b.set_id(spec_.net_id.empty() ? nominal_.id() + "-faults" : spec_.net_id);
    b.set_name(spec_.net_name.empty() ? nominal_.name() + " with fault handling" : spec_.net_name);
    std::map<std::string, std::uint32_t> place_index, transition_index;
    for (std::size_t p = 0; p < nominal_.place_count(); ++p)
      place_index[nominal_.place(p).id] =
          b.add_place(nominal_.place(p), nominal_.initial_marking()[p]);
    for (const auto* list : {&given_, &numbered_})
      for (const auto& info : *list) place_index[info.id] = b.add_place(info, 0);
    for (std::size_t t = 0; t < nominal_.transition_count(); ++t)
      transition_index[nominal_.transition(t).id] = b.add_transition(nominal_.transition(t));
    for (const auto& info : transitions_) transition_index[info.id] = b.add_transition(info);
    for (std::size_t t = 0; t < nominal_.transition_count(); ++t) {
      for (const auto& a : nominal_.pre(t))
        b.add_input_arc(a.place, static_cast<std::uint32_t>(t), a.weight);
      for (const auto& a : nominal_.post(t))
        b.add_output_arc(static_cast<std::uint32_t>(t), a.place, a.weight);
    }
    for (const auto& arc : arcs_) {
      if (place_index.count(arc.from))
        b.add_input_arc(place_index.at(arc.from), transition_index.at(arc.to), 1);
      else
        b.add_output_arc(transition_index.at(arc.from), place_index.at(arc.to), 1);
    }
    FaultNet out{std::move(b).build(),
                 nominal_.place_count(),
                 nominal_.transition_count(),
                 {},
                 {},
                 {},
                 added_};
    for (const auto& id : returning_ids_) out.returning_places.push_back(place_index.at(id));
    for (const auto& id : stop_ids_) out.stop_places.push_back(place_index.at(id));
    std::sort(out.stop_places.begin(), out.stop_places.end());
    out.end_places = out.stop_places;
    std::vector<bool> left(nominal_.place_count(), false);
    for (std::size_t t = 0; t < nominal_.transition_count(); ++t)
      for (const auto& a : nominal_.pre(t)) left[a.place] = true;
    for (std::uint32_t p = 0; p < nominal_.place_count(); ++p)
      if (!left[p]) out.end_places.push_back(p);
    std::sort(out.end_places.begin(), out.end_places.end());
    return out;
  }

  const petri::Net& nominal_;
  const FaultSpec& spec_;
  std::map<std::string, Place> places_;  // every place, nominal and added, by id
  std::set<std::string> taken_;          // every id in use (places and transitions share them)
  std::vector<std::string> all_;         // what `from: all` means so far
  std::set<std::string> stop_ids_;
  std::vector<std::string> returning_ids_;
  std::vector<NodeInfo> given_, numbered_, transitions_;
  std::vector<NewArc> arcs_;
  std::vector<AddedFault> added_;
  unsigned long next_place_ = 1, next_transition_ = 1;
  double lowest_ = 0;
  int rows_ = 0;
};

}  // namespace

FaultNet add_faults(const petri::Net& nominal, const FaultSpec& spec) {
  return Transformer(nominal, spec).run();
}

}  // namespace pfnav::fault_handling
