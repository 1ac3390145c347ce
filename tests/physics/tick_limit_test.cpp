// An episode that runs out of ticks says which option gives it more: a long task (16 bricks
// take about 700 ticks against the default 1000) can end there with nothing wrong.
#include <gtest/gtest.h>

#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using TickLimitTest = Tower3PhysicsTest;

TEST_F(TickLimitTest, ATimeoutNamesTheOptionThatRaisesTheLimit) {
  auto world = tower->world();
  sim::EpisodeOptions options;
  options.seed = 1;
  options.max_ticks = 20;  // the tower takes about 90
  const auto r = sim::run_episode(tower->tree(tower_genome()), *world, options, tower->domain.cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Timeout) << r.reason;
  EXPECT_EQ(r.reason.rfind("tick limit 20 reached (raise it with --max-ticks)", 0), 0u) << r.reason;
}

}  // namespace
}  // namespace btforge::testing
