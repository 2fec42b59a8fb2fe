#pragma once
// A mission file (YAML, models/mission-*.yaml): the Petri net it runs, the FIS its explorer
// uses, each place's activity (with parameters) and each transition's guard and priority. A
// user writes a mission for another robot by editing these files, not code.

#include <map>
#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav::supervisor {

struct ActivityBinding {
  std::string place;     // PNML id
  std::string activity;  // wait, search, turn_to_goal, ... (docs/supervisor.md)
  std::map<std::string, std::vector<double>> parameters;  // name → one or more numbers
  SourcePosition position;
  std::string file;  // the mission file it is written in (its own, or a base's)
  // `color: "#rrggbb"`: the trajectory's colour while the place is marked ("": the activity's).
  std::string color;
};

struct TransitionBinding {
  std::string transition;  // PNML id
  std::string guard;       // an expression over the mission variables
  int priority = 0;        // lower fires first when several guards hold
  SourcePosition position;
  std::string file;  // the mission file it is written in
};

// A property the mission's net must have (`verify:`): a query in pfnav's text syntax
// (docs/queries.md) that must hold.
struct MissionProperty {
  std::string name, query;
  SourcePosition position;  // of the query text
  std::string file;         // the mission file it is written in
};

struct MissionFile {
  std::string name, description, file;
  std::string net_path, fis_path;  // resolved against the mission file's folder
  // Where the file set them: errors about the files they name, or about bindings that are
  // missing, point there (net_from, fis_from: the file that says net:, fis: — a base's, maybe).
  SourcePosition net_at, fis_at, places_at, transitions_at;
  std::string net_from, fis_from;
  // `base: NAME_OR_PATH`: the missions this one extends, nearest first. Its keys replace the
  // base's; places, transitions and verify: entries replace the base's of the same id.
  std::vector<std::string> bases;
  std::vector<ActivityBinding> activities;
  std::vector<TransitionBinding> transitions;
  std::vector<MissionProperty> properties;  // `verify:`, in the file's order
  double time_limit_s = 900;
  // How many motions the IR hits are remembered to keep walks clear of corners the beams miss
  // (0: not at all, as in the paper).
  int obstacle_memory_motions = 0;
  // Whether an object's edge seen between two neighbouring readings of a beam (one much nearer
  // than the other) is remembered in the gap beside the nearer one, where its corner must be.
  bool obstacle_memory_edges = false;
  // How far walks keep sideways from remembered points (dead reckoning drifts), cm.
  double obstacle_memory_margin_cm = 3;
  // Walks go as short walks with the IR read after each (stopping when the way closes), as
  // turns go in pieces of 10°; off: a walk is one motion, as in the paper.
  bool walk_in_steps = false;
  // How an exploration loop is broken: turn around ("turn_around", the default), or head for
  // where the exploration has been least ("least_visited").
  bool loops_to_least_visited = false;
  int cycle_limit = 20000;
  // How the FIS's weighted outputs (the walk length) combine rules: fuzzylite 6's per-rule
  // weighted average (false), or the paper's Mamdani reading, MAX per output set first (true,
  // `fis_semantics: paper`).
  bool fis_paper_semantics = false;
  // §3.4's last-turn rule: with an obstacle ahead and both sides clear, turn the way the last
  // turn went (false: the FIS's own tie-break; for the ablation that tests the paper's claim).
  bool last_turn_rule = true;
  // A turn is carried out as pieces of at most this many degrees, the IR read after each (the
  // BIOLOID's turn is a looped motion page, 10-30° a loop: ../shared/notes/hardware.md).
  double turn_piece_deg = 10;
  // The robot's map (docs/navigation.md): with a `map:` block the supervisor keeps an occupancy
  // grid and estimates its pose on it (a particle filter), whatever navigates.
  // Who decides the exploring moves: the paper's FIS wall follower, or the map (frontier
  // goals and planned walks; needs `map:`).
  bool navigate_by_map = false;
  struct Map {
    bool enabled = false;
    double cell_cm = 4, extent_m = 8;
    int particles = 150;
    bool particle_maps = true;  // maps: per_particle (true) | shared
  } map;
};

MissionFile read_mission_file(const std::string& path);

// read(path) of a file a mission names by `key` (net, fis): an InputError about that file
// points at the key too, and says how the relative path was resolved.
template <class Read>
auto read_named_file(const MissionFile& m, const char* key, const std::string& path,
                     const SourcePosition& at, Read&& read) -> decltype(read(path)) {
  try {
    return read(path);
  } catch (const InputError& e) {
    const std::string& named_in = key == std::string("fis") ? m.fis_from : m.net_from;
    const std::string& mission_file = named_in.empty() ? m.file : named_in;
    auto diagnostics = e.diagnostics();
    if (!diagnostics.empty() && diagnostics.front().category == "io") {
      diagnostics = {
          Diagnostic{mission_file, at, "mission",
                     "'" + std::string(key) + ":' names " + path + ", which cannot be read",
                     "a relative path is from the mission file's folder"}};
    } else if (!diagnostics.empty()) {
      diagnostics.front().hint = "named by '" + std::string(key) + ":' at " + mission_file + ":" +
                                 std::to_string(at.line) + ":" + std::to_string(at.column) +
                                 " (a relative path is from the mission file's folder)";
    }
    throw InputError(std::move(diagnostics));
  }
}
MissionFile read_mission(const std::string& yaml_text, const std::string& file);
// "paper", "robust" (models/mission-NAME.yaml) or a path.
std::string resolve_mission(const std::string& name_or_path);

}  // namespace pfnav::supervisor
