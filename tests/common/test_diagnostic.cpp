// The one error format: categories from one closed list, usage errors, the docs' table.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav {
namespace {

TEST(Diagnostic, FileLineColumnCategoryMessageAndHint) {
  const Diagnostic d{"m.yaml", {3, 7}, "mission", "unknown key 'x'", "known: a, b"};
  EXPECT_EQ(d.to_string(), "m.yaml:3:7: error: [mission] unknown key 'x'\n  hint: known: a, b");
  EXPECT_EQ((Diagnostic{"", {}, {}, "no file", {}}).to_string(), "<input>: error: no file");
}

TEST(Diagnostic, AUsageErrorNamesTheOptionNotAFile) {
  const UsageError e("--shard", "expected K/N with 1 <= K <= N, not '3/2'");
  EXPECT_STREQ(e.what(), "pfnav: error: [usage] --shard: expected K/N with 1 <= K <= N, not '3/2'");
  EXPECT_EQ(e.diagnostics().front().category, Category::Kind::kUsage);
  // It is bad input like any other (exit 2).
  EXPECT_NE(dynamic_cast<const InputError*>(&e), nullptr);
}

TEST(Diagnostic, CategoriesAreOneListOfDistinctWords) {
  std::set<std::string> words;
  for (const auto c : all_categories()) {
    EXPECT_TRUE(words.insert(std::string(c.word())).second) << c.word();
    EXPECT_FALSE(c.doc().empty());
  }
  EXPECT_TRUE(words.count("usage"));
  EXPECT_EQ(Category("link faults"), Category::Kind::kLinkFaults);
  EXPECT_EQ(Category("io").word(), "io");
}

TEST(Diagnostic, TheDocsListEveryCategory) {
  std::ifstream in(std::string(PFNAV_SOURCE_DIR) + "/docs/cli.md");
  std::stringstream text;
  text << in.rdbuf();
  for (const auto c : all_categories()) {
    if (c.empty()) continue;
    EXPECT_NE(text.str().find("| `" + std::string(c.word()) + "` | " + std::string(c.doc()) + " |"),
              std::string::npos)
        << "docs/cli.md (Errors) lacks the category '" << c.word() << "'";
  }
}

}  // namespace
}  // namespace pfnav
