#include "sim/episode.hpp"

#include <gtest/gtest.h>

#include "sim/seed.hpp"
#include "sim/symbolic_world.hpp"
#include "tests/sim/sim_fixture.hpp"

namespace btforge {
namespace {

using testing::tower;

TEST(Episode, HandWrittenTowerTreeSucceedsWithTheExpectedActions) {
  const bt::Tree tree = tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  sim::SymbolicWorld world(tower().grounded);
  const auto r = sim::run_episode(tree, world, {}, tower().domain.cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_TRUE(r.unmet_goals.empty());
  const std::vector<std::string> expected = {"pick(red,table)",  "place(red,target)", "pick(green,table)",
                                             "place(green,red)", "press(green,red)",  "pick(blue,table)",
                                             "place(blue,green)", "press(blue,green)"};
  EXPECT_EQ(r.executed_actions, expected);
  // One tick per action plus the final tick that finds every goal condition true.
  EXPECT_EQ(r.ticks, expected.size() + 1);
  EXPECT_DOUBLE_EQ(r.sim_seconds, static_cast<double>(r.ticks) * bt::kTickSeconds);
  // Thesis cost: no brick error in the symbolic world, 0.1 per node.
  EXPECT_NEAR(r.cost, 0.1 * static_cast<double>(tree.size()), 1e-9);
}

// A memoryless sequence of actions re-ticks pick on the third tick, whose preconditions no longer
// hold: the reactive semantics, not a bug of the world.
TEST(Episode, TreeThatFailsReportsUnmetGoalsAndPenalties) {
  const bt::Tree tree = tower().tree("s( pick(red,table) place(red,target) on(green,red) )");
  sim::SymbolicWorld world(tower().grounded);
  model::CostWeights w;
  w.failure = 50;
  const auto r = sim::run_episode(tree, world, {}, w);
  EXPECT_EQ(r.outcome, sim::Outcome::Failure);
  EXPECT_EQ(r.ticks, 3u);
  EXPECT_EQ(r.executed_actions, (std::vector<std::string>{"pick(red,table)", "place(red,target)"}));
  EXPECT_EQ(r.unmet_goals, (std::vector<std::string>{"on(green,red)", "on(blue,green)", "pressed(green)", "pressed(blue)"}));
  EXPECT_NEAR(r.cost, 50 + 0.1 * 4 + w.per_unmet_goal * 4, 1e-9);
}

TEST(Episode, TimeoutWhenTheTickLimitIsHit) {
  model::Grounded slow = tower().grounded;
  slow.actions[tower().action("pick(red,table)")].duration_ticks = 100;
  sim::SymbolicWorld world(slow);
  const bt::Tree tree = tower().tree("s( pick(red,table) )");
  sim::EpisodeOptions options;
  options.max_ticks = 10;
  model::CostWeights w;
  w.timeout = 7;
  const auto r = sim::run_episode(tree, world, options, w);
  EXPECT_EQ(r.outcome, sim::Outcome::Timeout);
  EXPECT_EQ(r.ticks, 10u);
  EXPECT_EQ(r.unmet_goals.size(), tower().grounded.goal.size());
  EXPECT_NEAR(r.cost, 7 + 0.1 * 2 + w.per_unmet_goal * static_cast<double>(tower().grounded.goal.size()), 1e-9);
}

TEST(Seed, EpisodeSeedsDifferAndAreStable) {
  EXPECT_NE(sim::episode_seed(1, 0), sim::episode_seed(1, 1));
  EXPECT_NE(sim::episode_seed(1, 0), sim::episode_seed(2, 0));
  static_assert(sim::episode_seed(1, 0) == sim::episode_seed(1, 0));
  EXPECT_EQ(sim::stable_hash("a"), 0xaf63dc4c8601ec8cULL);  // the published FNV-1a 64 test vector
  EXPECT_NE(sim::stable_hash("s( a )"), sim::stable_hash("s( b )"));
}

}  // namespace
}  // namespace btforge
