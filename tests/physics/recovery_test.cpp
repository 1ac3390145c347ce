// Every drop is recoverable (README "Physics predicates"): a brick that comes to rest misaligned
// or rotated on another brick is on(x, table) -- loose -- so the
// planner's tree picks it from where it lies and places it again, and a misaligned brick in the
// goal position is never counted done. CTest label `slow`.
#include <gtest/gtest.h>

#include <cmath>

#include <Simbody.h>

#include "bt/executor.hpp"
#include "planner/pabt.hpp"
#include "planner/problem.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using bt::Status;

struct RecoveryTest : Tower3PhysicsTest {
  static bt::Tree planned() {
    const planner::Result r = planner::plan(planner::Problem::from_grounded(tower->grounded), planner::Limits{});
    if (r.status != planner::Status::Solved) throw std::runtime_error("no plan: " + r.reason);
    return r.tree;
  }
  static sim::BodyPose pose_of(const sim::physics::PhysicsWorld& world, const std::string& name) {
    for (const auto& p : world.brick_poses())
      if (p.name == name) return p;
    throw std::runtime_error("no brick " + name);
  }
  // A pose `dx` m beside and one brick height (plus `lift`) above `below`, turned `yaw` and
  // tilted `tilt` (radians, about y: its +x edge down) from upright.
  static sim::BodyPose on_top_of(const sim::physics::PhysicsWorld& world, const std::string& name,
                                 const std::string& below, double dx, double yaw, double tilt = 0.0,
                                 double lift = 0.0) {
    sim::BodyPose p = pose_of(world, below);
    p.name = name;
    p.position[0] += dx;
    p.position[2] += tower->config.brick_size[2] + lift;
    const SimTK::Rotation R = SimTK::Rotation(yaw, SimTK::ZAxis) * SimTK::Rotation(tilt, SimTK::YAxis);
    const SimTK::Quaternion q = R.convertRotationToQuaternion();
    for (int k = 0; k < 4; ++k) p.orientation[k] = q[k];
    return p;
  }
  // Advances until every brick rests again.
  static void settle(sim::physics::PhysicsWorld& world) {
    for (int t = 0; t < 50 && !world.at_rest(); ++t) world.advance();
    ASSERT_TRUE(world.at_rest());
  }
  // Ticks `tree` from the world's current state (no reset), as run_episode does.
  static Status tick_until_done(const bt::Tree& tree, sim::physics::PhysicsWorld& world, int max_ticks = 1500) {
    bt::Executor executor(tree);
    sim::SettlePause pause(30);
    Status s = Status::Running;
    for (int t = 0; t < max_ticks && s == Status::Running && world.fault().empty(); ++t) {
      if (pause.pauses(world))
        world.advance();
      else
        s = executor.tick(world);
    }
    return s;
  }
  bool holds(sim::physics::PhysicsWorld& world, const std::string& literal) {
    return world.evaluate(tower->literal(literal));
  }
  // Builds red on the target and green on red with the skills.
  void red_and_green_placed(sim::physics::PhysicsWorld& world) {
    for (const char* a : {"pick(red,table)", "place(red,target)", "pick(green,table)", "place(green,red)"})
      ASSERT_EQ(run_action(world, tower->action(a)), Status::Success) << a << ": " << world.last_failure();
    settle(world);
  }
  void expect_tower_built(sim::physics::PhysicsWorld& world) {
    for (model::LiteralId g : tower->grounded.goal)
      EXPECT_TRUE(world.evaluate(g)) << tower->grounded.literal_names[static_cast<std::size_t>(g)];
    EXPECT_LT(world.goal_error_mm(), 3.0);
  }
};

TEST_F(RecoveryTest, ABrickSetDownNineMillimetresOffOnAnotherIsPickedAndPlacedAgain) {
  auto world = tower->world();
  red_and_green_placed(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.009, 0.0)));
  settle(*world);
  ASSERT_GT(std::abs(pose_of(*world, "green").position[0] - pose_of(*world, "red").position[0]), 0.005);
  EXPECT_FALSE(holds(*world, "on(green,red)"));  // the goal demands the aligned pose
  EXPECT_TRUE(holds(*world, "on(green,table)"));  // loose: pick(green, table) applies
  EXPECT_TRUE(holds(*world, "clear(red)"));        // no brick aligned on red
  EXPECT_EQ(tick_until_done(planned(), *world), Status::Success) << world->last_failure() << world->fault();
  expect_tower_built(*world);
}

TEST_F(RecoveryTest, ABrickRotatedEighteenDegreesOnAnotherIsPickedAndPlacedAgain) {
  auto world = tower->world();
  red_and_green_placed(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.0, 18.0 * SimTK::Pi / 180)));
  settle(*world);
  EXPECT_FALSE(holds(*world, "on(green,red)"));
  EXPECT_TRUE(holds(*world, "on(green,table)"));
  EXPECT_EQ(tick_until_done(planned(), *world), Status::Success) << world->last_failure() << world->fault();
  expect_tower_built(*world);
}

TEST_F(RecoveryTest, AMisalignedBrickInTheGoalPositionIsNeverCountedDoneAndIsPlacedAgain) {
  // Green 3 mm off on red: close enough to press (press_capture 4 mm) but not aligned.
  auto world = tower->world();
  red_and_green_placed(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.003, 0.0)));
  settle(*world);
  EXPECT_FALSE(holds(*world, "on(green,red)"));
  const bt::Tree tree = planned();
  bt::Executor executor(tree);
  executor.tick(*world);  // the first tick starts a pick of green, not a press
  world->advance();
  EXPECT_FALSE(holds(*world, "on(green,red)"));
  EXPECT_EQ(tick_until_done(tree, *world), Status::Success) << world->last_failure() << world->fault();
  expect_tower_built(*world);
  const double off = std::hypot(pose_of(*world, "green").position[0] - pose_of(*world, "red").position[0],
                                pose_of(*world, "green").position[1] - pose_of(*world, "red").position[1]);
  EXPECT_LT(off, tower->config.tolerances.xy);
}

TEST_F(RecoveryTest, ABrickInTheWayNoActionCanMoveEndsTheEpisodeWithItsName) {
  // Blue lies loose on red where green must go: the domain has no action that clears red of a
  // loose brick, so place(green, red) is blocked and the episode ends naming blue.
  auto world = tower->world();
  for (const char* a : {"pick(red,table)", "place(red,target)", "pick(green,table)"})
    ASSERT_EQ(run_action(*world, tower->action(a)), Status::Success) << a << ": " << world->last_failure();
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "blue", "red", 0.009, 0.0)));
  settle(*world);
  EXPECT_EQ(run_action(*world, tower->action("place(green,red)")), Status::Failure);
  EXPECT_NE(world->dead_end().find("blue rests on red 9"), std::string::npos) << world->dead_end();
}

}  // namespace
}  // namespace btforge::testing
