// The world generator on many seeds of every kind and two sizes: each world is accepted by the
// reader, a body twice as wide still reaches the target (doorways ≥ two body widths), the target
// is hidden from the start, the same seed gives the same file and seeds give different worlds.

#include <gtest/gtest.h>

#include <set>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/world/generator.hpp"
#include "pfnav/world/world.hpp"

namespace pfnav::world {
namespace {

constexpr int kSeeds = 30;

struct Case {
  WorldKind kind;
  double width, height;
};

class Generated : public ::testing::TestWithParam<Case> {};

TEST_P(Generated, ValidReachableByATwiceAsWideBodyAndHidden) {
  const auto& c = GetParam();
  std::set<std::string> distinct;
  for (int seed = 0; seed < kSeeds; ++seed) {
    GeneratorOptions o{c.kind, static_cast<std::uint64_t>(seed), c.width, c.height, 0.10};
    const std::string yaml = generate_world(o);
    EXPECT_EQ(yaml, generate_world(o)) << "seed " << seed;
    distinct.insert(yaml.substr(yaml.find('\n')));
    const World w = read_world(yaml, "generated", 0.10);
    // Doorways and passages at least twice the body's width: a body of almost twice the radius
    // (the start keeps 0.18 m clear) reaches the target too.
    EXPECT_NO_THROW(read_world(yaml, "generated", 0.175)) << yaml;
    const Vec2 s{w.start().x, w.start().y};
    EXPECT_TRUE(w.blocked(s, w.target().center)) << "seed " << seed << ": the start sees it";
    if (c.width > 0) {
      EXPECT_DOUBLE_EQ(w.width(), c.width);
      EXPECT_DOUBLE_EQ(w.height(), c.height);
    }
  }
  EXPECT_GE(distinct.size(), kSeeds - 1u);
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, Generated,
    ::testing::Values(Case{WorldKind::kRooms, 0, 0}, Case{WorldKind::kRooms, 4, 3},
                      Case{WorldKind::kPartition, 0, 0}, Case{WorldKind::kPartition, 4, 3},
                      Case{WorldKind::kHall, 0, 0}, Case{WorldKind::kHall, 4, 3},
                      Case{WorldKind::kMaze, 0, 0}, Case{WorldKind::kMaze, 4, 3},
                      Case{WorldKind::kClutter, 0, 0}, Case{WorldKind::kClutter, 4, 3}),
    [](const auto& param_info) {
      return std::string(world_kind_name(param_info.param.kind)) +
             (param_info.param.width > 0 ? "Large" : "Paper");
    });

TEST(Generator, KindsByName) {
  for (const char* k : {"rooms", "partition", "hall", "maze", "clutter"}) {
    ASSERT_TRUE(world_kind(k)) << k;
    EXPECT_STREQ(world_kind_name(*world_kind(k)), k);
  }
  EXPECT_FALSE(world_kind("castle"));
}

TEST(Generator, SizesOutOfRangeAreRefused) {
  for (const auto& [w, h] : {std::pair{0.5, 2.0}, {2.0, 50.0}, {-1.0, 2.0}}) {
    try {
      generate_world({WorldKind::kHall, 1, w, h, 0.10});
      ADD_FAILURE() << w << " x " << h;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("an arena side is from"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace pfnav::world
