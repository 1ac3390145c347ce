// sim/seed.hpp: the one place seeds, hashes and unit-interval draws are made.
#include "sim/seed.hpp"

#include <random>

#include <gtest/gtest.h>

namespace btforge::sim {
namespace {

TEST(Seed, StableHashIsFnv1a) {
  EXPECT_EQ(stable_hash(""), 0xcbf29ce484222325ULL);   // the offset basis: the documented hash
  EXPECT_EQ(stable_hash("a"), 0xaf63dc4c8601ec8cULL);  // FNV-1a 64 of "a"
  EXPECT_NE(stable_hash("s( a b )"), stable_hash("s( b a )"));
}

TEST(Seed, EpisodeSeedsDependOnRunStreamAndIndex) {
  const std::uint64_t h = stable_hash("s( a b )");
  EXPECT_EQ(episode_seed(1, h, 0), episode_seed(1, h, 0));
  EXPECT_NE(episode_seed(1, h, 0), episode_seed(1, h, 1));
  EXPECT_NE(episode_seed(1, h, 0), episode_seed(2, h, 0));
  EXPECT_NE(episode_seed(1, h, 0), episode_seed(1, h + 1, 0));
  EXPECT_NE(episode_seed(1, 0), episode_seed(1, 1));
  EXPECT_NE(episode_seed(1, 0), episode_seed(2, 0));
  // The GA's per-genome formula (its checkpoints and figures depend on it): pinned.
  EXPECT_EQ(episode_seed(7, 5, 3), mix64(mix64(mix64(7) ^ 5) + 3));
}

TEST(Seed, UnitIntervalStaysBelowOneAndCoversTheRange) {
  EXPECT_EQ(unit_interval(0), 0.0);
  EXPECT_LT(unit_interval(~0ULL), 1.0);
  EXPECT_EQ(unit_interval(1ULL << 63), 0.5);
  std::mt19937_64 rng(3);
  double lo = 1, hi = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = unit_interval(rng());
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
}

#if defined(__GLIBCXX__)
// The symbolic world's figures were measured with libstdc++'s distribution; unit_interval keeps
// them bit for bit on this library while not depending on any library's algorithm.
TEST(Seed, UnitIntervalEqualsLibstdcxxUniformRealDistribution) {
  std::mt19937_64 a(11), b(11);
  std::uniform_real_distribution<double> dist(0.0, 1.0);
  for (int i = 0; i < 100000; ++i) ASSERT_EQ(unit_interval(a()), dist(b)) << "draw " << i;
}
#endif

}  // namespace
}  // namespace btforge::sim
