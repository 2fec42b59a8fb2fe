#pragma once
// Random arenas for testing navigation on worlds nobody tuned for: a world file (YAML, the
// format of docs/worlds.md) that the world reader accepts — start free, target reachable by the
// body, doorways and passages at least twice the body's width, the target hidden from the start
// (no line of sight from the camera). Deterministic by (kind, seed, size) on one standard
// library's integer generator (no implementation-defined distributions).

#include <cstdint>
#include <optional>
#include <string>

namespace pfnav::world {

enum class WorldKind {
  kRooms,      // a grid of rooms joined by doorways (a spanning tree of them, a few extra)
  kPartition,  // one wall across the arena with one gap; start and target on either side
  kHall,       // an open hall with free-standing boxes and wedges, passages ≥ two body widths
  kMaze,       // a perfect maze of cells a little wider than a doorway, a few walls removed
  kClutter,    // many small boxes and wedges, some against the walls
};

// "rooms", "partition", ...; nullopt for an unknown name.
std::optional<WorldKind> world_kind(const std::string& name);
const char* world_kind_name(WorldKind k);
// Every kind's name, for --help and errors.
const char* world_kind_names();

struct GeneratorOptions {
  WorldKind kind = WorldKind::kRooms;
  std::uint64_t seed = 1;
  double width = 0, height = 0;  // metres; 0 (both): the paper's 2 m × 1.9 m arena
  double body_radius = 0.10;     // doorways are at least four of it wide
};

// The world's YAML. Throws InputError (field "size") when the arena is too small or too large for
// the kind, or when no valid world was found within the attempts (an arena too cramped).
std::string generate_world(const GeneratorOptions& o);

}  // namespace pfnav::world
