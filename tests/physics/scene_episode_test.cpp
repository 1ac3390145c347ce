// The planner's tree run in scenes for real tasks: a tower that starts stacked and is rebuilt
// reversed on another spot, sixteen bricks of four sizes built into four towers, and the other
// scenes of domains/ the benchmarks use.
#include <gtest/gtest.h>

#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/planner/solve.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

sim::EpisodeResult run_planners_tree(const PhysicsDomain& d, std::uint64_t max_ticks) {
  const planner::Result plan = planner::plan(planner::Problem::from_grounded(d.grounded), planner::Limits{});
  if (plan.status != planner::Status::Solved) throw std::runtime_error("no plan: " + plan.reason);
  auto world = d.world();
  sim::EpisodeOptions options;
  options.seed = 1;
  options.max_ticks = max_ticks;
  return sim::run_episode(plan.tree, *world, options, d.domain.cost);
}

const sim::BodyPose& pose(const sim::EpisodeResult& r, const std::string& name) {
  for (const auto& p : r.final_poses)
    if (p.name == name) return p;
  throw std::runtime_error("no brick " + name);
}

TEST(SceneEpisode, StackedTowerIsRebuiltReversedOnTheOtherSpot) {
  PhysicsDomain reverse("domains/reverse4.yaml");
  const auto r = run_planners_tree(reverse, 2000);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_TRUE(r.unmet_goals.empty());
  // Unstacked from the top, yellow first: four picks and four places, no detour via the table.
  EXPECT_EQ(r.executed_actions.size(), 8u);
  const double h = 0.0192;
  EXPECT_NEAR(pose(r, "yellow").position[0], 0.06, 1e-3);  // spot_b
  EXPECT_NEAR(pose(r, "yellow").position[2], 0.5 * h, 2e-4);
  EXPECT_NEAR(pose(r, "red").position[0], 0.06, 3e-3);
  EXPECT_NEAR(pose(r, "red").position[2], 3.5 * h, 5e-4);
  EXPECT_LT(r.goal_error_mm, 5.0);
}

TEST(SceneEpisode, SixteenBricksOfMixedSizesAreBuiltIntoFourTowers) {
  PhysicsDomain mixed("domains/mixed16.yaml");
  ASSERT_EQ(mixed.config.bricks.size(), 16u);
  const auto r = run_planners_tree(mixed, 5000);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_TRUE(r.unmet_goals.empty());
  // Each tower: long (0.0192) + square (0.0192) + tall (0.0384) + small (0.0192), centres at
  // the half sums of the heights below.
  for (int t = 1; t <= 4; ++t) {
    const std::string k = std::to_string(t);
    EXPECT_NEAR(pose(r, "long" + k).position[2], 0.0096, 5e-4) << t;
    EXPECT_NEAR(pose(r, "square" + k).position[2], 0.0288, 5e-4) << t;
    EXPECT_NEAR(pose(r, "tall" + k).position[2], 0.0576, 5e-4) << t;
    EXPECT_NEAR(pose(r, "small" + k).position[2], 0.0864, 5e-4) << t;
  }
}

// The table holds every brick at once: with place_on_table deleting nothing of the table, the
// symbolic world agrees with the physics one, where clear(table) always holds. Under the old
// encoding (place deleting clear(table)) the planner proved this task unsolvable.
TEST(SceneEpisode, EveryBrickOnTheTableEndsTheSameInBothWorlds) {
  PhysicsDomain scene("tests/data/unstack_all.yaml");
  const planner::Result plan = planner::solve(planner::Problem::from_grounded(scene.grounded));
  ASSERT_EQ(plan.status, planner::Status::Solved) << plan.reason;
  sim::EpisodeOptions options;
  options.seed = 1;
  options.max_ticks = 2000;
  sim::SymbolicWorld symbolic(scene.grounded);
  const auto s = sim::run_episode(plan.tree, symbolic, options, scene.domain.cost);
  auto world = scene.world();
  const auto p = sim::run_episode(plan.tree, *world, options, scene.domain.cost);
  EXPECT_EQ(s.outcome, sim::Outcome::Success) << s.reason;
  EXPECT_EQ(p.outcome, s.outcome) << p.reason;
  EXPECT_TRUE(p.unmet_goals.empty());
  EXPECT_EQ(p.executed_actions, s.executed_actions);
  EXPECT_EQ(s.executed_actions.size(), 8u);  // four picks, four places on the table: no detour
}

// The scenes the physics benchmarks run: the planner's tree builds each without disturbances.
class ShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScene, PlannersTreeReachesTheGoal) {
  PhysicsDomain scene(std::string("domains/") + GetParam() + ".yaml");
  const auto r = run_planners_tree(scene, 5000);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_TRUE(r.unmet_goals.empty());
  EXPECT_LT(r.goal_error_mm, 0.5 * static_cast<double>(scene.config.bricks.size()));
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene, ::testing::Values("tower5", "towers2x3", "towers4x3"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

}  // namespace
}  // namespace btforge::testing
