#pragma once
// The names a mission's guards may use: the percept (what the robot sensed, as perception read
// it) and the outcome of the current activity. One fixed table, so that guards compile to
// pointers into it and a misspelt name is an error when the mission loads.

#include <array>
#include <cstddef>
#include <string>

namespace pfnav::supervisor {

// Every variable: its enumerator, its name in guards, what it holds. The percept first (what the
// robot sensed, as perception read it), then the activities' outcomes (0 until the activity
// says otherwise; cleared on entering a place). The one list the enum, the names and the docs
// are generated from.
#define PFNAV_SUPERVISOR_VARIABLES(X)                                                     \
  X(kTime, "time", "s of simulated (or robot) time")                                      \
  X(kFront, "front", "the front IR range, cm (20-130)")                                   \
  X(kLeft, "left", "the left IR range, cm (20-130)")                                      \
  X(kRight, "right", "the right IR range, cm (20-130)")                                   \
  X(kTargetVisible, "target_visible", "1 while the camera sees the target")               \
  X(kTargetBearing, "target_bearing",                                                     \
    "the target's bearing relative to the body, deg, left positive")                      \
  X(kTargetDistance, "target_distance", "the target's distance by eq. 1, cm")             \
  X(kTargetPixels, "target_pixels", "the target's pixel count in the last frame")         \
  X(kFallen, "fallen", "1 while the robot reports lying on the floor")                    \
  X(kLinkOk, "link_ok", "1 while frames arrive")                                          \
  X(kBatteryLow, "battery_low", "1 once the battery is low")                              \
  X(kInstructed, "instructed", "wait: the operator's instruction arrived")                \
  X(kSweepDone, "sweep_done", "search: the sweep ended without seeing the target")        \
  X(kTurnDone, "turn_done", "turn_to_goal: the turn is made")                             \
  X(kCentered, "centered", "focus: the target is centred")                                \
  X(kTaskSelected, "task_selected", "compute_distance: the distance is known")            \
  X(kStepDone, "step_done", "walk_to_goal: one walk made")                                \
  X(kReached, "reached", "walk_to_goal: within knocking distance")                        \
  X(kKnockedDown, "knocked_down", "knock_down: the target fell")                          \
  X(kFisAction, "fis_action", "explore: a move is decided")                               \
  X(kDirectionDone, "direction_done", "change_direction: the move is made")               \
  X(kSearchRequested, "search_requested", "explore: time to search for the target again") \
  X(kGotUp, "got_up", "get_up: the robot stands again")                                   \
  X(kBlocked, "blocked", "walk_to_goal: something stands before the target, or the walk bumped")

enum class Var : std::size_t {
#define PFNAV_VARIABLE_ENUM(enumerator, name, doc) enumerator,
  PFNAV_SUPERVISOR_VARIABLES(PFNAV_VARIABLE_ENUM)
#undef PFNAV_VARIABLE_ENUM
      kCount
};

inline constexpr std::array<const char*, static_cast<std::size_t>(Var::kCount)> kVarNames = {
#define PFNAV_VARIABLE_NAME(enumerator, name, doc) name,
    PFNAV_SUPERVISOR_VARIABLES(PFNAV_VARIABLE_NAME)
#undef PFNAV_VARIABLE_NAME
};

inline constexpr std::array<const char*, static_cast<std::size_t>(Var::kCount)> kVarDocs = {
#define PFNAV_VARIABLE_DOC(enumerator, name, doc) doc,
    PFNAV_SUPERVISOR_VARIABLES(PFNAV_VARIABLE_DOC)
#undef PFNAV_VARIABLE_DOC
};

// The first activity outcome; outcomes are cleared when a place is entered.
inline constexpr std::size_t kFirstOutcome = static_cast<std::size_t>(Var::kInstructed);

// A guard variable a program added (ActivityRegistry::add_variable): its slot after pfnav's.
struct UserVariable {
  std::size_t slot = 0;
};

struct Variables {
  // Room for the variables a program adds; fixed, so that guards can point into it.
  static constexpr std::size_t kUserSlots = 16;
  static constexpr std::size_t kShipped = static_cast<std::size_t>(Var::kCount);
  std::array<double, kShipped + kUserSlots> value{};
  double& operator[](Var v) { return value[static_cast<std::size_t>(v)]; }
  double operator[](Var v) const { return value[static_cast<std::size_t>(v)]; }
  double& operator[](UserVariable v) { return value[kShipped + v.slot]; }
  double operator[](UserVariable v) const { return value[kShipped + v.slot]; }
  void clear_outcomes() {
    for (std::size_t i = kFirstOutcome; i < value.size(); ++i) value[i] = 0.0;
  }
};

// Comma-separated list of every name, for error messages.
std::string known_variables();

}  // namespace pfnav::supervisor
