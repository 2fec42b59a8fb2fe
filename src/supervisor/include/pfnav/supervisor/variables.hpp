#pragma once
// The names a mission's guards may use: the percept (what the robot sensed, as perception read
// it) and the outcome of the current activity. One fixed table, so that guards compile to
// pointers into it and a misspelt name is an error when the mission loads.

#include <array>
#include <cstddef>
#include <string>

namespace pfnav::supervisor {

enum class Var : std::size_t {
  // percept
  kTime,   // s of simulated (or robot) time
  kFront,  // IR ranges, cm (20-130)
  kLeft,
  kRight,
  kTargetVisible,   // 0/1
  kTargetBearing,   // deg, relative to the body, left positive
  kTargetDistance,  // cm, eq. 1
  kTargetPixels,
  kFallen,      // 0/1: the robot reports lying on the floor
  kLinkOk,      // 0/1: frames arrive
  kBatteryLow,  // 0/1
  // activity outcomes (0 until the activity says otherwise; reset on entering a place)
  kInstructed,
  kSweepDone,
  kTurnDone,
  kCentered,
  kTaskSelected,
  kStepDone,
  kReached,
  kKnockedDown,
  kFisAction,
  kDirectionDone,
  kSearchRequested,
  kGotUp,
  kBlocked,
  kCount
};

inline constexpr std::array<const char*, static_cast<std::size_t>(Var::kCount)> kVarNames = {
    "time",
    "front",
    "left",
    "right",
    "target_visible",
    "target_bearing",
    "target_distance",
    "target_pixels",
    "fallen",
    "link_ok",
    "battery_low",
    "instructed",
    "sweep_done",
    "turn_done",
    "centered",
    "task_selected",
    "step_done",
    "reached",
    "knocked_down",
    "fis_action",
    "direction_done",
    "search_requested",
    "got_up",
    "blocked"};

// The first activity outcome; outcomes are cleared when a place is entered.
inline constexpr std::size_t kFirstOutcome = static_cast<std::size_t>(Var::kInstructed);

struct Variables {
  std::array<double, static_cast<std::size_t>(Var::kCount)> value{};
  double& operator[](Var v) { return value[static_cast<std::size_t>(v)]; }
  double operator[](Var v) const { return value[static_cast<std::size_t>(v)]; }
  void clear_outcomes() {
    for (std::size_t i = kFirstOutcome; i < value.size(); ++i) value[i] = 0.0;
  }
};

// Comma-separated list of every name, for error messages.
std::string known_variables();

}  // namespace pfnav::supervisor
