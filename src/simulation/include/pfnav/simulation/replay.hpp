#pragma once
// Replaying a run log (`pfnav run --log`): the logged frames and motion outcomes are fed back
// through a fresh supervisor, which must command the same motions and fire the same
// transitions, cycle by cycle.

#include <string>

namespace pfnav::supervisor {

struct ReplayResult {
  int cycles = 0;  // replayed
  bool matches = true;
  std::string mismatch;  // "cycle 12: ..." when not
  std::string mission, outcome;
};

// InputError (file, line) for a log that cannot be read.
ReplayResult replay_log(const std::string& path);

}  // namespace pfnav::supervisor
