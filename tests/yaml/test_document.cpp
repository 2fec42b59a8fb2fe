// pfnav::yaml::load: what a user's YAML file may not be (issue 15, #9 and #10), each refused at
// its line and column, and the big but honest files it still reads.

#include <gtest/gtest.h>

#include <string>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/yaml/document.hpp"

namespace pfnav::yaml {
namespace {

std::string error_of(const std::string& text, Limits limits = {}) {
  try {
    load(text, "f.yaml", "world", limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlDocument, AnAliasBombIsRefusedAtItsFirstAlias) {
  // The billion laughs: nine levels of nine aliases (387 420 489 leaves in 1 KB).
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (char level = 'b'; level <= 'i'; ++level) {
    const char previous = static_cast<char>(level - 1);
    bomb += std::string(1, level) + ": &" + level + " [";
    for (int k = 0; k < 9; ++k) bomb += std::string(k ? ", " : "") + "*" + previous;
    bomb += "]\n";
  }
  EXPECT_EQ(error_of(bomb),
            "f.yaml:2:8: error: [world] aliases (*name) are not accepted: write "
            "the value out");
  // An anchor alone is harmless.
  EXPECT_EQ(error_of("a: &x 1\nb: 2\n"), "no error");
}

TEST(YamlDocument, AKeyTwiceIsRefusedAtTheSecondAtAnyDepth) {
  EXPECT_EQ(error_of("name: a\nwidth: 2\nname: b\n"),
            "f.yaml:3:1: error: [world] key 'name' appears twice (first on line 1)");
  EXPECT_EQ(error_of("o:\n  - {x: 1, y: 2, x: 3}\n"),
            "f.yaml:2:18: error: [world] key 'x' appears twice (first on line 2)");
  // The same key in two mappings, and values equal to keys, are fine.
  EXPECT_EQ(error_of("a: {x: 1}\nb: {x: 1}\nc: a\n"), "no error");
}

TEST(YamlDocument, LargeMappingsStillRead) {
  std::string big;
  for (int i = 0; i < 40000; ++i) big += "k" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  const auto node = load(big, "big.yaml", "world");
  EXPECT_EQ(node.size(), 40000u);
  big += "k17: again\n";
  EXPECT_NE(error_of(big).find("f.yaml:40001:1: error: [world] key 'k17' appears twice"),
            std::string::npos);
}

TEST(YamlDocument, SizeNodesAndNestingHaveLimits) {
  Limits small;
  small.max_bytes = 100;
  EXPECT_NE(error_of(std::string(200, '#'), small).find("larger than"), std::string::npos);
  Limits few;
  few.max_nodes = 10;
  EXPECT_NE(error_of("[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]", few).find("more than 10 nodes"),
            std::string::npos);
  // Deeper than yaml-cpp's guard: an error with a place, not a stack overflow.
  const auto deep = std::string(5000, '[') + std::string(5000, ']');
  EXPECT_NE(error_of(deep).find("f.yaml:1:"), std::string::npos) << error_of(deep);
}

TEST(YamlDocument, TextMustBeUtf8AndSyntaxErrorsArePlaced) {
  EXPECT_EQ(error_of("name: ok\nwhat: caf\xC3\n"),
            "f.yaml:2:10: error: [world] not UTF-8 text (byte 19)");
  EXPECT_EQ(error_of("name: \xED\xA0\x80\n"), "f.yaml:1:7: error: [world] not UTF-8 text (byte 7)");
  EXPECT_EQ(error_of("name: caf\xC3\xA9\n"), "no error");
  EXPECT_NE(error_of("a: [1, 2\n").find("f.yaml:"), std::string::npos);
}

TEST(YamlDocument, FilesThatAreNotRegularAreNotRead) {
  for (const char* path : {"/dev/zero", "/dev/stdin", "/"}) {
    try {
      load_file(path, "world");
      ADD_FAILURE() << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_file("/no/such/file.yaml", "world"), InputError);
}

}  // namespace
}  // namespace pfnav::yaml
