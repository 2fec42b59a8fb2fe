// Shipped data is found beside the program (its build tree's share/pfnav here), or where
// PFNAV_DATA_DIR says, never through a path compiled in from the source tree.

#include "pfnav/common/data_path.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav {
namespace {

namespace fs = std::filesystem;

const NamedFileKind kMission{"models", "mission-", "mission", "mission", "robust, ..."};

// A data folder of the test's own, PFNAV_DATA_DIR pointing at it while the object lives.
class OwnDataDir {
 public:
  OwnDataDir() {
    path_ = fs::temp_directory_path() / ("pfnav_data_" + std::to_string(::getpid()));
    fs::create_directories(path_ / "models");
    std::ofstream(path_ / "models" / "mission-own.yaml") << "name: own\n";
    std::ofstream(path_ / "models" / "mission-robust.yaml") << "name: shadowing\n";
    ::setenv("PFNAV_DATA_DIR", path_.c_str(), 1);
  }
  ~OwnDataDir() {
    ::unsetenv("PFNAV_DATA_DIR");
    fs::remove_all(path_);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(DataPath, TheProgramsOwnTreeHoldsTheShippedModels) {
  ::unsetenv("PFNAV_DATA_DIR");
  const auto roots = data_roots();
  ASSERT_GE(roots.size(), 2u);
  // The build tree's share/pfnav (linked to the sources), found from the test program's folder.
  EXPECT_EQ(roots[0].filename(), "pfnav");
  EXPECT_EQ(roots[0].parent_path().filename(), "share");
  EXPECT_TRUE(fs::is_regular_file(roots[0] / "models" / "mission-robust.yaml"));
  const auto robust = find_data_file("models/mission-robust.yaml");
  EXPECT_EQ(robust, roots[0] / "models" / "mission-robust.yaml");
  EXPECT_TRUE(find_data_file("models/no-such-model.yaml").empty());
}

TEST(DataPath, NamesResolveToShippedFilesAndPathsStayAsGiven) {
  ::unsetenv("PFNAV_DATA_DIR");
  EXPECT_EQ(fs::path(resolve_named_file("robust", kMission)).filename(), "mission-robust.yaml");
  const auto given = find_data_file("models/mission-paper.yaml").string();
  EXPECT_EQ(resolve_named_file(given, kMission), given);
}

TEST(DataPath, TheEnvironmentComesFirst) {
  const OwnDataDir own;
  EXPECT_EQ(data_roots().front(), own.path());
  EXPECT_EQ(resolve_named_file("own", kMission), (own.path() / "models/mission-own.yaml").string());
  // A file of the same name in PFNAV_DATA_DIR shadows the shipped one.
  EXPECT_EQ(resolve_named_file("robust", kMission),
            (own.path() / "models/mission-robust.yaml").string());
  // What it lacks still comes from the program's tree.
  EXPECT_EQ(fs::path(resolve_named_file("paper", kMission)).filename(), "mission-paper.yaml");
}

TEST(DataPath, AnUnknownNameSaysWhereItLookedAndNoNameClimbsOut) {
  ::unsetenv("PFNAV_DATA_DIR");
  for (const std::string name : {"nosuch", "../models/mission-robust", "sub/robust", ""}) {
    try {
      resolve_named_file(name, kMission);
      ADD_FAILURE() << "'" << name << "' resolved";
    } catch (const InputError& e) {
      const auto text = e.diagnostics().front().to_string();
      EXPECT_NE(text.find("[mission] no such file, and no shipped mission of that name (robust"),
                std::string::npos)
          << text;
      EXPECT_NE(text.find("PFNAV_DATA_DIR"), std::string::npos) << text;
      EXPECT_NE(text.find(data_roots().front().string()), std::string::npos) << text;
    }
  }
}

}  // namespace
}  // namespace pfnav
