// The disturbance draws (btforge/sim/physics/disturbances.hpp): one generator per episode, drawn only for
// the disturbances that are on, so an episode's seed fixes every drop, knock and failure.
#include <gtest/gtest.h>

#include <vector>

#include "btforge/sim/physics/disturbances.hpp"
#include "btforge/sim/seed.hpp"

namespace btforge::testing {
namespace {

using sim::physics::DisturbanceDraws;

// What a sequence of carries, placements and skill starts draws.
std::vector<double> record(DisturbanceDraws& d, std::uint64_t seed) {
  d.reset(seed);
  std::vector<double> out;
  for (int k = 0; k < 20; ++k) {
    d.carry_started(1.0 * k, 2.0);
    out.push_back(d.drop_at() ? *d.drop_at() : -1.0);
    out.push_back(d.knock() ? 1.0 : 0.0);
    const auto f = d.action_failure();
    out.push_back(f ? *f : -1.0);
  }
  return out;
}

DisturbanceDraws with(double drop, double knock, double failure) {
  DisturbanceDraws d;
  d.probabilities.drop_probability = drop;
  d.probabilities.knock_probability = knock;
  d.probabilities.action_failure_probability = failure;
  return d;
}

TEST(DisturbanceDrawsTest, TheSameSeedDrawsTheSameEpisode) {
  DisturbanceDraws d = with(0.5, 0.5, 0.5);
  const auto a = record(d, 42);
  EXPECT_EQ(record(d, 42), a);
  EXPECT_NE(record(d, 43), a);
}

TEST(DisturbanceDrawsTest, AnOffDisturbanceDrawsNothingSoTheOthersAreUnchanged) {
  // Knocks off: asking for one draws nothing, so the drops and failures are those of an
  // episode that never asks.
  DisturbanceDraws asks = with(0.5, 0.0, 0.5);
  DisturbanceDraws never = with(0.5, 0.0, 0.5);
  asks.reset(7);
  never.reset(7);
  for (int k = 0; k < 20; ++k) {
    asks.carry_started(k, 1.0);
    never.carry_started(k, 1.0);
    EXPECT_FALSE(asks.knock());
    EXPECT_EQ(asks.action_failure(), never.action_failure());
    EXPECT_EQ(asks.drop_at(), never.drop_at());
  }
  // Drops off: a carry draws nothing either.
  DisturbanceDraws carries = with(0.0, 0.5, 0.0);
  DisturbanceDraws knocks_only = with(0.0, 0.5, 0.0);
  carries.reset(9);
  knocks_only.reset(9);
  for (int k = 0; k < 20; ++k) {
    carries.carry_started(k, 1.0);
    EXPECT_FALSE(carries.drop_at());
    EXPECT_EQ(carries.knock(), knocks_only.knock());
  }
}

TEST(DisturbanceDrawsTest, CertainDisturbancesAlwaysHappenWithinTheCarry) {
  DisturbanceDraws d = with(1.0, 1.0, 1.0);
  d.reset(3);
  for (int k = 0; k < 50; ++k) {
    d.carry_started(10.0, 2.0);
    ASSERT_TRUE(d.drop_at());
    EXPECT_GE(*d.drop_at(), 10.0);
    EXPECT_LT(*d.drop_at(), 12.0);
    EXPECT_FALSE(d.drop_due(*d.drop_at() - 1e-9));
    EXPECT_TRUE(d.drop_due(*d.drop_at()));
    EXPECT_TRUE(d.knock());
    const auto f = d.action_failure();
    ASSERT_TRUE(f);
    EXPECT_GE(*f, 0.0);
    EXPECT_LT(*f, 1.0);
  }
}

// The k-th skill start of an episode fails as the k-th start of the symbolic episode of the same
// seed (sim::action_failure_draw), whatever drops and knocks draw meanwhile.
TEST(DisturbanceDrawsTest, FailuresAreEachStartsOwnDrawAndIgnoreDropsAndKnocks) {
  DisturbanceDraws quiet = with(0.0, 0.0, 0.3);
  DisturbanceDraws busy = with(0.7, 0.6, 0.3);
  for (const std::uint64_t seed : {std::uint64_t{0}, std::uint64_t{11}, std::uint64_t{4001952043651136617u}}) {
    quiet.reset(seed);
    busy.reset(seed);
    int fails = 0;
    for (std::uint64_t k = 0; k < 60; ++k) {
      busy.carry_started(1.0 * k, 2.0);
      busy.knock();
      const auto f = quiet.action_failure();
      EXPECT_EQ(busy.action_failure(), f) << "seed " << seed << " start " << k;
      const sim::ActionFailureDraw d = sim::action_failure_draw(seed, k, 0.3);
      EXPECT_EQ(f.has_value(), d.fails);
      if (f) {
        EXPECT_EQ(*f, d.when);
      }
      fails += d.fails;
    }
    EXPECT_GT(fails, 5);
    EXPECT_LT(fails, 40);
  }
}

TEST(DisturbanceDrawsTest, ALetGoOrANewEpisodeCallsTheDropOff) {
  DisturbanceDraws d = with(1.0, 0.0, 0.0);
  d.reset(1);
  d.carry_started(0.0, 1.0);
  ASSERT_TRUE(d.drop_at());
  d.cancel_drop();
  EXPECT_FALSE(d.drop_at());
  EXPECT_FALSE(d.drop_due(100.0));
  d.carry_started(0.0, 1.0);
  d.reset(1);
  EXPECT_FALSE(d.drop_at());
  // No drops: a carry schedules none.
  DisturbanceDraws none = with(0.0, 0.0, 0.0);
  none.reset(1);
  none.carry_started(0.0, 1.0);
  EXPECT_FALSE(none.drop_at());
}

}  // namespace
}  // namespace btforge::testing
