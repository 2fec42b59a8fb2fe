#pragma once
// An immutable place/transition net: dense indices, flat Pre/Post arrays, names on the side.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace pfnav::petri {

using Tokens = std::uint32_t;
using Marking = std::vector<Tokens>;

struct Point {
  double x = 0;
  double y = 0;
};

struct NodeInfo {
  std::string id;
  std::string name;  // the PNML <name>, or the id when there is none
  std::optional<Point> position;
};

// One arc end: the place and the arc weight (> 0).
struct ArcEnd {
  std::uint32_t place;
  Tokens weight;
};

class NetBuilder;

class Net {
 public:
  const std::string& id() const { return id_; }
  const std::string& name() const { return name_; }
  std::size_t place_count() const { return places_.size(); }
  std::size_t transition_count() const { return transitions_.size(); }
  const NodeInfo& place(std::size_t p) const { return places_[p]; }
  const NodeInfo& transition(std::size_t t) const { return transitions_[t]; }
  const Marking& initial_marking() const { return initial_; }

  // Input places of transition t (Pre), output places (Post), sorted by place.
  std::span<const ArcEnd> pre(std::size_t t) const { return span_of(pre_, pre_start_, t); }
  std::span<const ArcEnd> post(std::size_t t) const { return span_of(post_, post_start_, t); }
  // Net effect of t on each place it touches (W column t, non-zero entries only).
  struct Effect {
    std::uint32_t place;
    std::int64_t delta;
  };
  std::span<const Effect> effect(std::size_t t) const { return span_of(effect_, effect_start_, t); }

  Tokens pre_weight(std::size_t p, std::size_t t) const;
  Tokens post_weight(std::size_t p, std::size_t t) const;
  // W(p, t) = Post(p, t) - Pre(p, t).
  std::int64_t incidence(std::size_t p, std::size_t t) const {
    return std::int64_t{post_weight(p, t)} - std::int64_t{pre_weight(p, t)};
  }

  std::optional<std::uint32_t> find_place(std::string_view id) const;
  std::optional<std::uint32_t> find_transition(std::string_view id) const;

 private:
  friend class NetBuilder;
  template <class T>
  static std::span<const T> span_of(const std::vector<T>& v, const std::vector<std::uint32_t>& s,
                                    std::size_t t) {
    return {v.data() + s[t], v.data() + s[t + 1]};
  }

  std::string id_;
  std::string name_;
  std::vector<NodeInfo> places_;
  std::vector<NodeInfo> transitions_;
  Marking initial_;
  std::vector<ArcEnd> pre_, post_;
  std::vector<Effect> effect_;
  std::vector<std::uint32_t> pre_start_, post_start_, effect_start_;
  std::unordered_map<std::string, std::uint32_t> place_index_, transition_index_;
};

// Collects places, transitions and arcs, then freezes them into a Net. Arcs between the same
// place and transition in the same direction add up. Ids must be unique (checked by callers that
// know source positions; build() rechecks and throws std::invalid_argument).
class NetBuilder {
 public:
  void set_id(std::string id) { net_.id_ = std::move(id); }
  void set_name(std::string name) { net_.name_ = std::move(name); }
  std::uint32_t add_place(NodeInfo info, Tokens initial_tokens);
  std::uint32_t add_transition(NodeInfo info);
  // Returns false when the accumulated weight would overflow.
  bool add_input_arc(std::uint32_t place, std::uint32_t transition, Tokens weight);
  bool add_output_arc(std::uint32_t transition, std::uint32_t place, Tokens weight);
  Net build() &&;

 private:
  static bool accumulate(std::vector<std::vector<ArcEnd>>& arcs, std::uint32_t t, std::uint32_t p,
                         Tokens w);
  Net net_;
  std::vector<std::vector<ArcEnd>> pre_, post_;
};

}  // namespace pfnav::petri
