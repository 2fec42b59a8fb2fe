// The control surface (pfnav fis plot --surface, the dashboard's FIS panel): each sample is
// what evaluating the FIS at that point gives, on the wall follower and on random FIS.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/fuzzy/surface.hpp"
#include "support/random_fis.hpp"

namespace pfnav::fuzzy {
namespace {

// The value of output `o` with every input at `at` but x and y at the given values.
double evaluate_at(const Engine& e, const Surface& s, double x, double y) {
  Evaluator ev(e);
  for (std::size_t i = 0; i < e.inputs.size(); ++i)
    ev.set_input(i, i == s.x ? x : (i == s.y ? y : s.at[i]));
  ev.process();
  return ev.output(s.output);
}

void expect_same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) {
    EXPECT_TRUE(std::isnan(a) && std::isnan(b)) << a << " vs " << b;
  } else {
    EXPECT_NEAR(a, b, 1e-9 * (1 + std::fabs(b)));
  }
}

const Engine& wall_follower() {
  static const Engine e =
      read_fll_file(std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll");
  return e;
}

TEST(Surface, EachSampleIsTheFisEvaluatedThere) {
  const auto& e = wall_follower();
  SurfaceSpec spec;
  spec.output = "walk";
  spec.at = {{"right", 40}};
  spec.columns = 9;
  spec.rows = 7;
  const auto s = sample_surface(e, spec, "wall-follower.fll");
  EXPECT_EQ(s.x, 0u);  // front
  EXPECT_EQ(s.y, 1u);  // left
  EXPECT_EQ(s.output, 1u);
  ASSERT_EQ(s.values.size(), 63u);
  EXPECT_DOUBLE_EQ(s.x_of(0), 20);
  EXPECT_DOUBLE_EQ(s.x_of(8), 130);
  EXPECT_DOUBLE_EQ(s.y_of(6), 130);
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.columns; ++c)
      expect_same(s.value(c, r), evaluate_at(e, s, s.x_of(c), s.y_of(r)));
}

TEST(Surface, TheActionIsCategoricalAndEachValueNamesATerm) {
  const auto& e = wall_follower();
  const auto s = sample_surface(e, {"front", "right", "action", {{"left", 130}}, 12, 12}, "f");
  EXPECT_TRUE(categorical(e.outputs[0]));
  EXPECT_FALSE(categorical(e.outputs[1]));  // walk: singletons, a weighted average
  // Free ahead: forward; a wall close ahead with the left free and the right close: left.
  EXPECT_EQ(
      e.outputs[0].terms[static_cast<std::size_t>(term_at(e.outputs[0], s.value(11, 11)))].name,
      "Forward");
  EXPECT_EQ(e.outputs[0].terms[static_cast<std::size_t>(term_at(e.outputs[0], s.value(0, 0)))].name,
            "TurnLeft");
  const auto svg = surface_svg(e, s);
  EXPECT_NE(svg.find("action over front × right"), std::string::npos);
  EXPECT_NE(svg.find("held: left = 130"), std::string::npos);
  EXPECT_NE(svg.find(">TurnAround</text>"), std::string::npos);  // the legend names each term
  EXPECT_NE(svg.find(">front IR distance, cm</text>"), std::string::npos);
}

TEST(Surface, RandomFisAgreePointByPoint) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto r = testing::random_fis(seed, seed % 2 == 0, 1);
    const auto e = read_fll(r.fll, "random.fll");
    if (e.inputs.size() < 2) continue;
    SCOPED_TRACE(seed);
    const auto s = sample_surface(e, {"", "", "", {}, 5, 4}, "random.fll");
    for (int row = 0; row < s.rows; ++row)
      for (int c = 0; c < s.columns; ++c)
        expect_same(s.value(c, row), evaluate_at(e, s, s.x_of(c), s.y_of(row)));
    EXPECT_EQ(surface_svg(e, s).rfind("<svg", 0), 0u);
  }
}

TEST(Surface, BadChoicesNameWhatIsWrong) {
  const auto& e = wall_follower();
  const auto message = [&](const SurfaceSpec& spec) {
    try {
      sample_surface(e, spec, "wf.fll");
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"bogus", "", "", {}, 4, 4})
                .find("no input 'bogus' (the FIS has: front, left, right)"),
            std::string::npos);
  EXPECT_NE(message({"front", "front", "", {}, 4, 4}).find("two different inputs"),
            std::string::npos);
  EXPECT_NE(message({"", "", "speed", {}, 4, 4}).find("no output 'speed'"), std::string::npos);
  EXPECT_NE(message({"", "", "", {{"front", 50}}, 4, 4}).find("is an axis"), std::string::npos);
  EXPECT_NE(message({"", "", "", {{"right", 50}, {"right", 60}}, 4, 4}).find("held twice"),
            std::string::npos);
}

}  // namespace
}  // namespace pfnav::fuzzy
