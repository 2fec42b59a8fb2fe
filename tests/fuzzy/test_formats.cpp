// FIS (MATLAB) and FCL against fuzzylite 6, which wrote the examples' .fis and .fcl files from
// their .fll twins: our writers reproduce those files byte for byte; our readers build what
// fuzzylite's importers build (compared as FLL text with the fuzzylite CLI); and each twin, with
// what its format cannot carry restored from the FLL, evaluates exactly as the FLL does.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/fuzzy/formats.hpp"
#include "support/fuzzylite_examples.hpp"
#include "support/param_names.hpp"

namespace pfnav::fuzzy {
namespace {

std::string stem_of(const std::string& example) {
  return (pfnav::testing::fuzzylite_examples() / example).replace_extension("").string();
}

// FIS cannot express a rule over output variables: these examples' .fis files lose rules.
bool chains_outputs(const std::string& example) {
  return example.find("Laundry") != std::string::npos ||
         example.find("SimpleDimmerChained") != std::string::npos ||
         example.find("SimpleDimmerInverse") != std::string::npos;
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
  pclose(p);
  return out;
}

class FormatTwins : public ::testing::TestWithParam<std::string> {};

TEST_P(FormatTwins, WritersReproduceFuzzylitesExports) {
  const auto stem = stem_of(GetParam());
  const auto engine = read_fll_file(stem + ".fll");
  EXPECT_EQ(write_fis(engine), read_text_file(stem + ".fis"));
  EXPECT_EQ(write_fcl(engine), read_text_file(stem + ".fcl"));
}

TEST_P(FormatTwins, ReadersBuildWhatFuzzylitesImportersBuild) {
  ASSERT_EQ(std::system("command -v fuzzylite >/dev/null"), 0) << "needs the fuzzylite CLI";
  const auto stem = stem_of(GetParam());
  for (const std::string ext : {".fis", ".fcl"}) {
    const std::string path = stem + ext;
    if (ext == ".fis" && chains_outputs(GetParam())) {
      try {
        read_model_file(path);
        ADD_FAILURE() << path << ": a rule without input propositions must be reported";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no input proposition"), std::string::npos)
            << e.what();
      }
      continue;
    }
    const auto expected = run("fuzzylite -i '" + path + "' -of fll 2>/dev/null") + "\n";
    EXPECT_EQ(write_fll(read_model_file(path)), expected) << path;
  }
}

// Copies into a twin what its format cannot hold, from the FLL it was written from.
Engine restore_lost(Engine twin, const Engine& fll) {
  twin.description = fll.description;
  for (std::size_t i = 0; i < twin.inputs.size(); ++i) {
    twin.inputs[i].lock_range = fll.inputs[i].lock_range;
    twin.inputs[i].description = fll.inputs[i].description;
  }
  for (std::size_t o = 0; o < twin.outputs.size(); ++o) {
    auto& t = twin.outputs[o];
    const auto& f = fll.outputs[o];
    t.defuzzifier = f.defuzzifier;
    t.aggregation = f.aggregation;
    t.lock_range = f.lock_range;
    t.lock_previous = f.lock_previous;
    t.default_value = f.default_value;
    t.description = f.description;
  }
  // FIS merges the blocks; split them again by the FLL's rule counts.
  if (twin.rule_blocks.size() == 1 && fll.rule_blocks.size() > 1) {
    auto rules = twin.rule_blocks[0].rules;
    twin.rule_blocks = fll.rule_blocks;
    std::size_t next = 0;
    for (auto& b : twin.rule_blocks) {
      for (auto& r : b.rules) r = rules.at(next++);
    }
  }
  for (std::size_t b = 0; b < twin.rule_blocks.size(); ++b) {
    auto& t = twin.rule_blocks[b];
    const auto& f = fll.rule_blocks[b];
    t.conjunction = f.conjunction;
    t.disjunction = f.disjunction;
    t.implication = f.implication;
    t.activation = f.activation;
    t.name = f.name;
    t.description = f.description;
  }
  return twin;
}

TEST_P(FormatTwins, TwinsEvaluateLikeTheFll) {
  const auto stem = stem_of(GetParam());
  const auto fll = read_fll_file(stem + ".fll");
  const auto table = read_fld(read_text_file(stem + ".fld"), stem + ".fld");
  for (const std::string ext : {".fis", ".fcl"}) {
    if (ext == ".fis" && chains_outputs(GetParam())) continue;
    const auto twin = restore_lost(read_model_file(stem + ext), fll);
    Evaluator a(fll, stem + ".fll"), b(twin, stem + ext);
    std::size_t mismatches = 0;
    for (const auto& row : table.rows) {
      for (std::size_t i = 0; i < fll.inputs.size(); ++i) {
        a.set_input(i, row[i]);
        b.set_input(i, row[i]);
      }
      a.process();
      b.process();
      for (std::size_t o = 0; o < fll.outputs.size(); ++o) {
        const double x = a.output(o), y = b.output(o);
        if (!((std::isnan(x) && std::isnan(y)) || x == y || std::fabs(x - y) <= 1e-9)) ++mismatches;
      }
    }
    EXPECT_EQ(mismatches, 0u) << stem + ext;
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, FormatTwins,
                         ::testing::ValuesIn(pfnav::testing::fuzzylite_example_models(true)),
                         pfnav::testing::sanitized_param_name);

TEST(Formats, TheWallFollowerConvertsLikeFuzzyliteConvertsIt) {
  ASSERT_EQ(std::system("command -v fuzzylite >/dev/null"), 0) << "needs the fuzzylite CLI";
  const std::string fll = std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll";
  const auto engine = read_fll_file(fll);
  EXPECT_EQ(write_fis(engine), run("fuzzylite -i '" + fll + "' -of fis 2>/dev/null"));
  EXPECT_EQ(write_fcl(engine), run("fuzzylite -i '" + fll + "' -of fcl 2>/dev/null"));
}

TEST(Formats, TheFormatComesFromTheExtension) {
  EXPECT_EQ(model_format_of("a/b.FIS"), ModelFormat::kFis);
  EXPECT_EQ(model_format_of("b.fcl"), ModelFormat::kFcl);
  EXPECT_EQ(model_format_of("b.fll"), ModelFormat::kFll);
  EXPECT_THROW(model_format_of("b.txt"), InputError);
}

std::string error_of(const std::string& text, ModelFormat format) {
  try {
    read_model(text, format, "m");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Formats, BadFisNamesTheLine) {
  const std::string head =
      "[System]\nName='x'\n[Input1]\nName='a'\nRange=[0 1]\nMF1='lo':'trimf',[0 0 1]\n"
      "[Output1]\nName='y'\nRange=[0 1]\nMF1='lo':'trimf',[0 0 1]\n[Rules]\n";
  EXPECT_NE(error_of("Name='x'\n", ModelFormat::kFis).find("m:1:1: error: [fis]"),
            std::string::npos);
  EXPECT_NE(error_of(head + "1 , 3 (1) : 1\n", ModelFormat::kFis).find("m:12:1"), std::string::npos)
      << error_of(head + "1 , 3 (1) : 1\n", ModelFormat::kFis);
  EXPECT_NE(error_of(head + "1 1 , 1 (1) : 1\n", ModelFormat::kFis).find("codes"),
            std::string::npos);
  EXPECT_NE(error_of(head + "1 , 1 (1) : 3\n", ModelFormat::kFis).find("connector"),
            std::string::npos);
  EXPECT_NE(error_of(head + "1 , 1 (x) : 1\n", ModelFormat::kFis).find("number"),
            std::string::npos);
  EXPECT_NE(
      error_of("[System]\n[Input1]\nMF1='a':'nosuchmf',[1]\n", ModelFormat::kFis).find("nosuchmf"),
      std::string::npos);
  EXPECT_NE(error_of("[System]\n[Input1]\nRange=[0]\n", ModelFormat::kFis).find("Range"),
            std::string::npos);
}

TEST(Formats, BadFclNamesTheLine) {
  const std::string ok =
      "FUNCTION_BLOCK x\nVAR_INPUT\n a: REAL;\nEND_VAR\nVAR_OUTPUT\n y: REAL;\nEND_VAR\n"
      "FUZZIFY a\n RANGE := (0 .. 1);\n TERM lo := Triangle 0 0 1;\nEND_FUZZIFY\n"
      "DEFUZZIFY y\n RANGE := (0 .. 1);\n TERM lo := 0.5;\n METHOD : COGS;\nEND_DEFUZZIFY\n";
  EXPECT_EQ(error_of(ok + "RULEBLOCK\n RULE 1 : if a is lo then y is lo\nEND_RULEBLOCK\n",
                     ModelFormat::kFcl),
            "");
  EXPECT_NE(error_of(ok + "RULEBLOCK\n RULE 1 : if a is hi then y is lo\nEND_RULEBLOCK\n",
                     ModelFormat::kFcl)
                .find("m:18:9: error: [fcl] rule: 'a' has no term 'hi'"),
            std::string::npos)
      << error_of(ok + "RULEBLOCK\n RULE 1 : if a is hi then y is lo\nEND_RULEBLOCK\n",
                  ModelFormat::kFcl);
  EXPECT_NE(error_of(ok + "RULEBLOCK\n RULE 1 : if a is lo then y is lo\n", ModelFormat::kFcl)
                .find("not closed"),
            std::string::npos);
  EXPECT_NE(error_of("FUZZIFY b\nEND_FUZZIFY\n", ModelFormat::kFcl).find("'b' is not declared"),
            std::string::npos);
  EXPECT_NE(error_of("WHATEVER\n", ModelFormat::kFcl).find("unknown block"), std::string::npos);
}

}  // namespace
}  // namespace pfnav::fuzzy
