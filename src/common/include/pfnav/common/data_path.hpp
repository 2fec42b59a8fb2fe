#pragma once
// Where pfnav's shipped data lives (models/, worlds/), found the same way by every module: an
// installed `pfnav` finds `PREFIX/share/pfnav` beside its `bin/`, a build finds the
// `share/pfnav` its build tree links to the sources, and PFNAV_DATA_DIR overrides both. No path
// to the source tree is compiled into a library.

#include <filesystem>

#include <string>
#include <string_view>
#include <vector>
#include "pfnav/common/diagnostic.hpp"

namespace pfnav {

// The folders that may hold shipped data, in the order they are searched:
// 1. $PFNAV_DATA_DIR, when set and not empty;
// 2. `share/pfnav` in the nearest folder, from the running program's own folder up, that has
//    one holding `models/` (an installed tree, or a build tree);
// 3. the data folder of the prefix pfnav was configured to install to.
std::vector<std::filesystem::path> data_roots();

// The shipped file `relative` (e.g. "models/wall-follower.fll") in the first root that has it;
// empty when none does.
std::filesystem::path find_data_file(std::string_view relative);

// What a user names on a command line or in a file: an existing file as given, otherwise the
// shipped `folder/prefix + name + ".yaml"` (e.g. "models", "mission-", "robust"). InputError
// "[category] no such file, and no shipped <what> of that name (known)", with the roots it
// searched as the hint.
struct NamedFileKind {
  std::string_view folder, prefix;  // where shipped ones are: "models", "mission-"
  Category category;                // "faults"
  std::string_view what;            // "fault profile"
  std::string_view known;           // the shipped names, for the message
};
std::string resolve_named_file(const std::string& name_or_path, const NamedFileKind& kind);

// The roots searched, for a message: "a, b, c".
std::string data_roots_text();

}  // namespace pfnav
