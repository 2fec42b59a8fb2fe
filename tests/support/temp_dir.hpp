#pragma once
// A folder of the current test's own under the system's temporary folder (its name carries the
// process and the test, as ctest runs tests in parallel processes), removed with the object.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace pfnav::testing {

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("pfnav-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Where `name` would be, written or not.
  std::string path(const std::string& name) const { return (path_ / name).string(); }
  // `name` written with `text`; its path.
  std::string file(const std::string& name, const std::string& text) const {
    const auto p = path(name);
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace pfnav::testing
