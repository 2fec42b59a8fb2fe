#pragma once
// The fuzzylite 6 examples shipped by Debian's fuzzylite package (the FIS test oracle).

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav::testing {

inline const std::filesystem::path& fuzzylite_examples() {
  static const std::filesystem::path root = "/usr/share/doc/fuzzylite/examples";
  return root;
}

// Example FLL files relative to the examples folder, without the fuzzylite 5 copies in
// original/; with `need_fld`, only those with an .fld reference table beside them.
inline std::vector<std::string> fuzzylite_example_models(bool need_fld) {
  std::vector<std::string> out;
  const auto& root = fuzzylite_examples();
  if (!std::filesystem::exists(root)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".fll" || e.path().string().find("/original/") != std::string::npos)
      continue;
    auto fld = e.path();
    fld.replace_extension(".fld");
    if (need_fld && !std::filesystem::exists(fld)) continue;
    out.push_back(std::filesystem::relative(e.path(), root).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The examples above (relative) and pfnav's own models/*.fll (absolute paths); with
// `need_fld`, only those with a reference table.
inline std::vector<std::string> fis_models(bool need_fld) {
  auto all = fuzzylite_example_models(need_fld);
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(PFNAV_SOURCE_DIR) + "/models")) {
    auto fld = e.path();
    fld.replace_extension(".fld");
    if (e.path().extension() == ".fll" && (!need_fld || std::filesystem::exists(fld))) {
      all.push_back(e.path().string());
    }
  }
  return all;
}

}  // namespace pfnav::testing
