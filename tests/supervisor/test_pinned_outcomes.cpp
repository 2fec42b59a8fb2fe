// A fixed set of runs, every run's JSON hashed: an unintended change in behaviour (a refactor
// that moves one random draw, a model file edited by mistake) fails here loudly instead of
// shifting a benchmark's numbers quietly. A change meant to alter behaviour updates
// tests/data/pinned-outcomes.txt with the hashes this test prints, and says why in its commit.

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>

#include "pfnav/simulation/simulation.hpp"

namespace pfnav::supervisor {
namespace {

struct Pinned {
  std::string mission, world;
  int runs;
};

// FNV-1a, 64 bits: small, and the same on every machine.
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 14695981039346656037ull) {
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::map<std::string, std::string> pinned_hashes() {
  std::ifstream in(std::string(PFNAV_SOURCE_DIR) + "/tests/data/pinned-outcomes.txt");
  std::map<std::string, std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key, hash;
    words >> key >> hash;
    out[key] = hash;
  }
  return out;
}

TEST(PinnedOutcomes, FixedBatchesGiveTheCommittedRuns) {
  const auto expected = pinned_hashes();
  ASSERT_FALSE(expected.empty()) << "tests/data/pinned-outcomes.txt is missing";
  const std::vector<Pinned> batches = {{"paper", "config1", 10},
                                       {"robust", "config2", 20},
                                       {"map", "config1", 8},
                                       {"map", "cluttered", 4}};
  std::string report;
  for (const auto& b : batches) {
    RunOptions o;
    o.mission = b.mission;
    o.world = b.world;
    o.inputs = load_inputs(o);
    std::uint64_t h = fnv1a("");
    for (int seed = 1; seed <= b.runs; ++seed) {
      o.seed = static_cast<std::uint64_t>(seed);
      h = fnv1a(run_json(run_mission(o)) + "\n", h);
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    const auto key = b.mission + "/" + b.world + "/" + std::to_string(b.runs);
    report += key + " " + hex + "\n";
    const auto it = expected.find(key);
    EXPECT_TRUE(it != expected.end() && it->second == hex)
        << key << ": the runs changed (hash " << hex << ", pinned "
        << (it == expected.end() ? "none" : it->second) << ")";
  }
  if (::testing::Test::HasFailure())
    std::printf("If the change is meant, tests/data/pinned-outcomes.txt becomes:\n%s",
                report.c_str());
}

}  // namespace
}  // namespace pfnav::supervisor
