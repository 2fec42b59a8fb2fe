#include "pfnav/supervisor/mission.hpp"
#include "pfnav/common/data_path.hpp"
#include "pfnav/yaml/document.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace pfnav::supervisor {

namespace {

SourcePosition mark(const YAML::Node& n) {
  const auto m = n.Mark();
  return {m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
}

// How deep `base:` may nest: a chain longer than this is a mistake, not a design.
constexpr std::size_t kMaxBaseDepth = 8;

class MissionReader {
 public:
  explicit MissionReader(std::string file, std::vector<std::string> chain = {})
      : file_(std::move(file)), chain_(std::move(chain)) {}

  MissionFile read(const std::string& text) {
    const YAML::Node root = yaml::load(text, file_, "mission");
    if (!root.IsMap())
      fail(root, "a mission file is a mapping (name, net, fis, places, transitions)");
    const YAML::Node base = root["base"];
    MissionFile m = base ? read_base(base) : MissionFile{};
    m.file = file_;
    m.name.clear();
    if (base) {
      // A binding the net lacks is reported at the base: line unless this file has the block.
      m.places_at = m.transitions_at = mark(base);
    }
    for (const auto& kv : root) {
      const auto key = kv.first.as<std::string>();
      const auto& v = kv.second;
      if (key == "base")
        continue;
      else if (key == "name")
        m.name = v.as<std::string>();
      else if (key == "description")
        m.description = v.as<std::string>();
      else if (key == "net")
        m.net_path = resolve(v.as<std::string>()), m.net_at = mark(v), m.net_from = file_;
      else if (key == "fis")
        m.fis_path = resolve(v.as<std::string>()), m.fis_at = mark(v), m.fis_from = file_;
      else if (key == "time_limit_s") {
        m.time_limit_s = number(v, key);
        if (!(m.time_limit_s > 0 && m.time_limit_s <= 1e6))
          fail(v, "'time_limit_s' is a time from 0 to 1000000 s (exclusive of 0)");
      } else if (key == "cycle_limit") {
        const double cycles = number(v, key);
        if (!(cycles >= 1 && cycles <= 1e8) || cycles != std::floor(cycles))
          fail(v, "'cycle_limit' is a whole number of cycles from 1 to 100000000");
        m.cycle_limit = static_cast<int>(cycles);
      } else if (navigation_key(key, v, m)) {
        continue;
      } else if (key == "places") {
        m.places_at = mark(kv.first);
        places(v, m);
      } else if (key == "transitions") {
        m.transitions_at = mark(kv.first);
        transitions(v, m);
      } else if (key == "verify") {
        properties(v, m);
      } else
        fail(kv.first, "unknown key '" + key +
                           "' (expected base, name, description, net, fis, places, transitions, "
                           "time_limit_s, cycle_limit, obstacle_memory_motions, "
                           "obstacle_memory_margin_cm, obstacle_memory_edges, walk_in_steps, "
                           "loop_break, navigator, map, fis_semantics, last_turn_rule, "
                           "turn_piece_deg, verify)");
    }
    for (const char* key : {"net", "places", "transitions"}) {
      if (!root[key] && !base) fail(root, std::string("missing '") + key + "' (or a 'base:')");
    }
    if (m.navigate_by_map && !m.map.enabled)
      fail(root["navigator"], "'navigator: map' needs a 'map:' block (the map it navigates by)");
    if (m.name.empty()) m.name = std::filesystem::path(file_).stem().string();
    return m;
  }

 private:
  // The keys of how the mission navigates and remembers; false for any other key.
  bool navigation_key(const std::string& key, const YAML::Node& v, MissionFile& m) const {
    if (key == "obstacle_memory_motions") {
      const double motions = number(v, key);
      if (!(motions >= 0 && motions <= 1000) || motions != std::floor(motions))
        fail(v, "'obstacle_memory_motions' is a whole number of motions from 0 to 1000");
      m.obstacle_memory_motions = static_cast<int>(motions);
    } else if (key == "obstacle_memory_margin_cm") {
      m.obstacle_memory_margin_cm = number(v, key);
      if (!(m.obstacle_memory_margin_cm >= 0 && m.obstacle_memory_margin_cm <= 50))
        fail(v, "'obstacle_memory_margin_cm' is a distance from 0 to 50 cm");
    } else if (key == "obstacle_memory_edges") {
      m.obstacle_memory_edges = boolean(v, key);
    } else if (key == "walk_in_steps") {
      m.walk_in_steps = boolean(v, key);
    } else if (key == "loop_break") {
      const auto how = v.IsScalar() ? v.as<std::string>() : std::string();
      if (how != "turn_around" && how != "least_visited")
        fail(v, "'loop_break' is turn_around or least_visited");
      m.loops_to_least_visited = how == "least_visited";
    } else if (key == "fis_semantics") {
      const auto how = v.IsScalar() ? v.as<std::string>() : std::string();
      if (how != "fuzzylite6" && how != "paper")
        fail(v, "'fis_semantics' is fuzzylite6 (per rule) or paper (MAX per output set)");
      m.fis_paper_semantics = how == "paper";
    } else if (key == "last_turn_rule") {
      m.last_turn_rule = boolean(v, key);
    } else if (key == "turn_piece_deg") {
      m.turn_piece_deg = number(v, key);
      if (!(m.turn_piece_deg >= 1 && m.turn_piece_deg <= 180))
        fail(v, "'turn_piece_deg' is an angle from 1 to 180°");
    } else if (key == "navigator") {
      const auto how = v.IsScalar() ? v.as<std::string>() : std::string();
      if (how != "wall_follower" && how != "map") fail(v, "'navigator' is wall_follower or map");
      m.navigate_by_map = how == "map";
    } else if (key == "map") {
      map_block(v, m.map);
    } else {
      return false;
    }
    return true;
  }

  // The mission `base:` names (a path from this file's folder, or a shipped mission's name),
  // read as a whole first; this file's keys then replace what it says.
  MissionFile read_base(const YAML::Node& v) const {
    if (!v.IsScalar() || v.as<std::string>().empty())
      fail(v, "'base' names a mission file (a path from this file's folder) or a shipped mission");
    const auto name = v.as<std::string>();
    const auto local = resolve(name);
    std::error_code ec;
    std::string path;
    try {
      // A shipped mission's file name (mission-robust.yaml) is found as its name (robust) is.
      const std::string shipped = name.rfind("mission-", 0) == 0 && name.size() > 13 &&
                                          name.compare(name.size() - 5, 5, ".yaml") == 0
                                      ? name.substr(8, name.size() - 13)
                                      : name;
      path = std::filesystem::is_regular_file(local, ec) ? local : resolve_mission(shipped);
    } catch (const InputError&) {
      fail(v, "'base: " + name +
                  "': no such mission file (from this file's folder), and no "
                  "shipped mission of that name");
    }
    auto chain = chain_;
    chain.push_back(canonical(file_));
    const auto key = canonical(path);
    if (std::find(chain.begin(), chain.end(), key) != chain.end())
      fail(v, "'base: " + name +
                  "' leads back to a mission that names it (a base cannot "
                  "include itself)");
    if (chain.size() >= kMaxBaseDepth)
      fail(v, "'base:' chains more than " + std::to_string(kMaxBaseDepth) + " mission files");
    try {
      MissionFile m = MissionReader(path, std::move(chain)).read(read_text_file(path));
      m.bases.insert(m.bases.begin(), path);
      return m;
    } catch (const InputError& e) {
      // The base's own diagnostic, and where it was named from (the user may not know the file).
      auto diagnostics = e.diagnostics();
      const auto at = mark(v);
      if (!diagnostics.empty() && diagnostics.front().hint.empty())
        diagnostics.front().hint = "read as the base of " + file_ + ":" + std::to_string(at.line) +
                                   ":" + std::to_string(at.column);
      throw InputError(std::move(diagnostics));
    }
  }
  static std::string canonical(const std::string& path) {
    std::error_code ec;
    const auto c = std::filesystem::weakly_canonical(path, ec);
    return ec ? path : c.string();
  }
  // An entry of this file replaces the base's of the same id, in the base's order.
  template <class T, class Id>
  static void put(std::vector<T>& list, T entry, Id id) {
    const auto it =
        std::find_if(list.begin(), list.end(), [&](const T& e) { return id(e) == id(entry); });
    if (it != list.end())
      *it = std::move(entry);
    else
      list.push_back(std::move(entry));
  }

  // map: { cell_cm, extent_m, particles, maps } (each optional; {} or true: the defaults).
  void map_block(const YAML::Node& v, MissionFile::Map& map) const {
    map.enabled = true;
    if (v.IsScalar() && boolean(v, "map")) return;
    if (v.IsScalar()) {
      map.enabled = false;
      return;
    }
    if (!v.IsMap())
      fail(v, "'map' is a mapping (cell_cm, extent_m, particles, maps) or true/false");
    for (const auto& kv : v) {
      const auto key = kv.first.as<std::string>();
      if (key == "maps") {
        const auto kind = kv.second.IsScalar() ? kv.second.as<std::string>() : "";
        if (kind != "shared" && kind != "per_particle")
          fail(kv.second, "'map.maps' is shared (one map) or per_particle (one for each particle)");
        map.particle_maps = kind == "per_particle";
        continue;
      }
      const double x = number(kv.second, "map." + key);
      if (key == "cell_cm") {
        if (!(x >= 1 && x <= 20)) fail(kv.second, "'map.cell_cm' is a size from 1 to 20 cm");
        map.cell_cm = x;
      } else if (key == "extent_m") {
        if (!(x >= 2 && x <= 40)) fail(kv.second, "'map.extent_m' is a size from 2 to 40 m");
        map.extent_m = x;
      } else if (key == "particles") {
        if (!(x >= 1 && x <= 5000) || x != std::floor(x))
          fail(kv.second, "'map.particles' is a whole number from 1 to 5000");
        map.particles = static_cast<int>(x);
      } else {
        fail(kv.first,
             "unknown key 'map." + key + "' (expected cell_cm, extent_m, particles, maps)");
      }
    }
    // A million cells (about 40 MB of map and planner arrays a mission) at most: a mission
    // file cannot make every run of a batch take gigabytes.
    if (map.extent_m / (map.cell_cm / 100) > 1000)
      fail(v,
           "the map would have more than 1000 cells a side (a larger cell_cm or a smaller "
           "extent_m)");
    // The particles' own maps are a byte a cell each, twice (resampling): 256 MB at most.
    const double side = std::ceil(map.extent_m / (map.cell_cm / 100));
    if (map.particle_maps && side * side * map.particles > 128e6)
      fail(v,
           "the particles' maps would take more than 256 MB (fewer particles, a larger cell_cm, "
           "a smaller extent_m or maps: shared)");
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    throw InputError(Diagnostic{file_, mark(at), "mission", message, {}});
  }
  std::string resolve(const std::string& p) const {
    return std::filesystem::path(p).is_absolute()
               ? p
               : (std::filesystem::path(file_).parent_path() / p).string();
  }
  bool boolean(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + what + "' is true or false");
    }
  }
  double number(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, "'" + what + "' is a number");
    const auto text = n.as<std::string>();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
      fail(n, "'" + what + "' must be a number, not '" + text + "'");
    return v;
  }

  // P2: search   or   P2: { activity: search, sweep_deg: [0, 40, -40] }
  void places(const YAML::Node& n, MissionFile& m) const {
    if (!n.IsMap()) fail(n, "'places' maps place ids to activities");
    for (const auto& kv : n) {
      ActivityBinding b;
      b.place = kv.first.as<std::string>();
      b.position = mark(kv.first);
      b.file = file_;
      if (kv.second.IsScalar()) {
        b.activity = kv.second.as<std::string>();
      } else if (kv.second.IsMap()) {
        for (const auto& p : kv.second) {
          const auto key = p.first.as<std::string>();
          if (key == "activity") {
            b.activity = p.second.as<std::string>();
          } else if (key == "color") {
            b.color = p.second.IsScalar() ? p.second.as<std::string>() : "";
            const bool hex = b.color.size() == 7 && b.color[0] == '#' &&
                             std::all_of(b.color.begin() + 1, b.color.end(), [](char c) {
                               return std::isxdigit(static_cast<unsigned char>(c)) != 0;
                             });
            if (!hex)
              fail(p.second, "place " + b.place + ": 'color' is \"#rrggbb\", e.g. \"#1f77b4\"");
          } else if (p.second.IsSequence()) {
            for (const auto& x : p.second) b.parameters[key].push_back(number(x, key));
          } else {
            b.parameters[key].push_back(number(p.second, key));
          }
        }
        if (b.activity.empty()) fail(kv.second, "place " + b.place + ": missing 'activity'");
      } else {
        fail(kv.second, "place " + b.place + ": an activity name or { activity: ..., ... }");
      }
      put(m.activities, std::move(b), [](const ActivityBinding& e) { return e.place; });
    }
  }

  // verify: { name: query, ... } — each query must hold (docs/queries.md).
  void properties(const YAML::Node& n, MissionFile& m) const {
    if (!n.IsMap()) fail(n, "'verify' maps property names to queries (docs/queries.md)");
    for (const auto& kv : n) {
      if (!kv.second.IsScalar() || kv.second.as<std::string>().empty())
        fail(kv.second, "property '" + kv.first.as<std::string>() +
                            "': a query in the text syntax, e.g. AG !(P6 && P11)");
      auto at = mark(kv.second);
      if (kv.second.Tag() == "!") ++at.column;  // quoted: the query starts after the quote
      put(m.properties,
          MissionProperty{kv.first.as<std::string>(), kv.second.as<std::string>(), at, file_},
          [](const MissionProperty& e) { return e.name; });
    }
  }

  // T2: "target_visible"   or   T2: { guard: "target_visible", priority: 1 }
  void transitions(const YAML::Node& n, MissionFile& m) const {
    if (!n.IsMap()) fail(n, "'transitions' maps transition ids to guards");
    for (const auto& kv : n) {
      TransitionBinding b;
      b.transition = kv.first.as<std::string>();
      b.position = mark(kv.second);
      b.file = file_;
      if (kv.second.IsScalar()) {
        b.guard = kv.second.as<std::string>();
      } else if (kv.second.IsMap()) {
        for (const auto& p : kv.second) {
          const auto key = p.first.as<std::string>();
          if (key == "guard")
            b.guard = p.second.as<std::string>();
          else if (key == "priority") {
            const double priority = number(p.second, "priority");
            if (!(priority >= -1e6 && priority <= 1e6) || priority != std::floor(priority))
              fail(p.second, "transition " + b.transition +
                                 ": 'priority' is a whole number from -1000000 to 1000000");
            b.priority = static_cast<int>(priority);
          } else
            fail(p.first, "transition " + b.transition + ": unknown key '" + key +
                              "' (expected guard, priority)");
        }
      } else {
        fail(kv.second,
             "transition " + b.transition + ": a guard or { guard: ..., priority: ... }");
      }
      if (b.guard.empty()) fail(kv.second, "transition " + b.transition + ": missing 'guard'");
      put(m.transitions, std::move(b), [](const TransitionBinding& e) { return e.transition; });
    }
  }

  std::string file_;
  std::vector<std::string> chain_;  // the files that named this one as their base, outermost first
};

}  // namespace

MissionFile read_mission(const std::string& yaml_text, const std::string& file) {
  try {
    return MissionReader(file).read(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(Diagnostic{file, {e.mark.line + 1, e.mark.column + 1}, "mission", e.msg, {}});
  }
}

MissionFile read_mission_file(const std::string& path) {
  return read_mission(read_text_file(path), path);
}

std::string resolve_mission(const std::string& name_or_path) {
  return resolve_named_file(name_or_path, {"models", "mission-", "mission", "mission",
                                           "paper, paper-plus, robust, careful, map"});
}

}  // namespace pfnav::supervisor
