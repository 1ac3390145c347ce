// btforge/sim/seed.hpp: the one place seeds, hashes and unit-interval draws are made.
#include "btforge/sim/seed.hpp"

#include <random>

#include <gtest/gtest.h>

namespace btforge::sim {
namespace {

TEST(Seed, StableHashIsFnv1a) {
  EXPECT_EQ(stable_hash(""), 0xcbf29ce484222325ULL);   // the offset basis: the documented hash
  EXPECT_EQ(stable_hash("a"), 0xaf63dc4c8601ec8cULL);  // FNV-1a 64 of "a"
  EXPECT_NE(stable_hash("s( a b )"), stable_hash("s( b a )"));
}

// Recorded values: every seeded figure (episodes, GA runs, checkpoints, bench/RESULTS.md) depends
// on these functions, so a change to any of them must fail here, not pass by restating it.
TEST(Seed, MixAndEpisodeSeedsKeepTheirRecordedValues) {
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);  // SplitMix64's first output from state 0
  EXPECT_EQ(mix64(1), 0x910a2dec89025cc1ULL);
  EXPECT_EQ(mix_seed(1, 2), 0xe06dd043328bd285ULL);
  EXPECT_EQ(episode_seed(1, 0), 0x08b4fda8c892b50eULL);
  EXPECT_EQ(episode_seed(1, 1), 0xe9fd6049d65af21eULL);
  EXPECT_EQ(episode_seed(7, 5, 3), 0xd9d728aebcf0529eULL);
  const std::uint64_t h = stable_hash("s( a b )");
  EXPECT_EQ(h, 0x2ae57e07c92b9d10ULL);
  EXPECT_EQ(episode_seed(1, h, 0), 0x042e12c95400933dULL);
}

TEST(Seed, EpisodeSeedsDependOnRunStreamAndIndex) {
  const std::uint64_t h = stable_hash("s( a b )");
  EXPECT_NE(episode_seed(1, h, 0), episode_seed(1, h, 1));
  EXPECT_NE(episode_seed(1, h, 0), episode_seed(2, h, 0));
  EXPECT_NE(episode_seed(1, h, 0), episode_seed(1, h + 1, 0));
  EXPECT_NE(episode_seed(1, 0), episode_seed(1, 1));
  EXPECT_NE(episode_seed(1, 0), episode_seed(2, 0));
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
