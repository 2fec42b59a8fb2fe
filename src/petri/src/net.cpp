#include "pfnav/petri/net.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pfnav::petri {

namespace {
Tokens weight_in(std::span<const ArcEnd> arcs, std::size_t p) {
  const auto it = std::lower_bound(arcs.begin(), arcs.end(), p,
                                   [](const ArcEnd& a, std::size_t q) { return a.place < q; });
  return (it != arcs.end() && it->place == p) ? it->weight : 0;
}

template <class T>
void flatten(std::vector<std::vector<T>>& rows, std::vector<T>& flat,
             std::vector<std::uint32_t>& start) {
  start.assign(1, 0);
  for (auto& row : rows) {
    flat.insert(flat.end(), row.begin(), row.end());
    start.push_back(static_cast<std::uint32_t>(flat.size()));
  }
}
}  // namespace

Tokens Net::pre_weight(std::size_t p, std::size_t t) const {
  return weight_in(pre(t), p);
}
Tokens Net::post_weight(std::size_t p, std::size_t t) const {
  return weight_in(post(t), p);
}

std::optional<std::uint32_t> Net::find_place(std::string_view id) const {
  const auto it = place_index_.find(std::string(id));
  if (it == place_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::uint32_t> Net::find_transition(std::string_view id) const {
  const auto it = transition_index_.find(std::string(id));
  if (it == transition_index_.end()) return std::nullopt;
  return it->second;
}

std::uint32_t NetBuilder::add_place(NodeInfo info, Tokens initial_tokens) {
  if (info.name.empty()) info.name = info.id;
  net_.places_.push_back(std::move(info));
  net_.initial_.push_back(initial_tokens);
  return static_cast<std::uint32_t>(net_.places_.size() - 1);
}

std::uint32_t NetBuilder::add_transition(NodeInfo info) {
  if (info.name.empty()) info.name = info.id;
  net_.transitions_.push_back(std::move(info));
  pre_.emplace_back();
  post_.emplace_back();
  return static_cast<std::uint32_t>(net_.transitions_.size() - 1);
}

bool NetBuilder::accumulate(std::vector<std::vector<ArcEnd>>& arcs, std::uint32_t t,
                            std::uint32_t p, Tokens w) {
  for (auto& a : arcs[t]) {
    if (a.place == p) {
      if (a.weight > std::numeric_limits<Tokens>::max() - w) return false;
      a.weight += w;
      return true;
    }
  }
  arcs[t].push_back({p, w});
  return true;
}

bool NetBuilder::add_input_arc(std::uint32_t place, std::uint32_t transition, Tokens weight) {
  return accumulate(pre_, transition, place, weight);
}

bool NetBuilder::add_output_arc(std::uint32_t transition, std::uint32_t place, Tokens weight) {
  return accumulate(post_, transition, place, weight);
}

Net NetBuilder::build() && {
  for (std::uint32_t p = 0; p < net_.places_.size(); ++p) {
    if (!net_.place_index_.emplace(net_.places_[p].id, p).second)
      throw std::invalid_argument("duplicate place id '" + net_.places_[p].id + "'");
  }
  for (std::uint32_t t = 0; t < net_.transitions_.size(); ++t) {
    if (!net_.transition_index_.emplace(net_.transitions_[t].id, t).second ||
        net_.place_index_.count(net_.transitions_[t].id))
      throw std::invalid_argument("duplicate node id '" + net_.transitions_[t].id + "'");
  }
  std::vector<std::vector<Net::Effect>> effects(pre_.size());
  const auto by_place = [](const ArcEnd& a, const ArcEnd& b) { return a.place < b.place; };
  for (std::size_t t = 0; t < pre_.size(); ++t) {
    std::sort(pre_[t].begin(), pre_[t].end(), by_place);
    std::sort(post_[t].begin(), post_[t].end(), by_place);
    for (const auto& a : pre_[t]) effects[t].push_back({a.place, -std::int64_t{a.weight}});
    for (const auto& a : post_[t]) {
      auto it = std::find_if(effects[t].begin(), effects[t].end(),
                             [&](const Net::Effect& e) { return e.place == a.place; });
      if (it == effects[t].end()) {
        effects[t].push_back({a.place, std::int64_t{a.weight}});
      } else {
        it->delta += a.weight;
      }
    }
    std::erase_if(effects[t], [](const Net::Effect& e) { return e.delta == 0; });
    std::sort(effects[t].begin(), effects[t].end(),
              [](const Net::Effect& a, const Net::Effect& b) { return a.place < b.place; });
  }
  flatten(pre_, net_.pre_, net_.pre_start_);
  flatten(post_, net_.post_, net_.post_start_);
  flatten(effects, net_.effect_, net_.effect_start_);
  return std::move(net_);
}

}  // namespace pfnav::petri
