// The action contract in the physics world (btforge/sim/physics/physics_world.cpp; docs/ARCHITECTURE.md
// "The action contract, as the worlds implement it"): a refused start changes nothing (C1), a
// start while a skill runs waits for advance() and begins only if the executor halted the
// other (C2), a restart at another node survives the other node's halt, and a halt stops the
// skill where it is (C4).
#include <gtest/gtest.h>

#include "btforge/bt/executor.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge {
namespace {

using bt::Status;
using testing::Tower3PhysicsTest;

class PhysicsContract : public Tower3PhysicsTest {
 protected:
  // Resumes `action` and advances, `ticks` times; the last status.
  static Status keep(sim::physics::PhysicsWorld& w, model::ActionId action, int ticks) {
    Status s = Status::Running;
    for (int t = 0; t < ticks && s == Status::Running; ++t) {
      s = w.resume(action);
      w.advance();
    }
    return s;
  }
  // Resumes `action` until it ends (at most 200 ticks).
  static Status finish(sim::physics::PhysicsWorld& w, model::ActionId action) { return keep(w, action, 200); }
};

TEST_F(PhysicsContract, C1ARefusedStartLeavesTheRunningSkillAlone) {
  auto w = tower->world();
  const auto pick = tower->action("pick(red,table)");
  ASSERT_EQ(w->start(pick), Status::Running);
  w->advance();
  ASSERT_EQ(keep(*w, pick, 3), Status::Running);
  // place(red,target) needs holding(red): refused at once, pick goes on.
  EXPECT_EQ(w->start(tower->action("place(red,target)")), Status::Failure);
  EXPECT_EQ(w->last_failure(), "place(red,target): precondition holding(red) does not hold");
  EXPECT_EQ(finish(*w, pick), Status::Success) << w->last_failure();
  EXPECT_TRUE(w->evaluate(tower->literal("holding(red)")));
}

TEST_F(PhysicsContract, C1TheIssuesSequenceNoLongerKillsThePlace) {
  // s( pick place ): once pick succeeded, the next tick starts pick again (refused: red is held)
  // and the Sequence fails, so the executor halts place; before, the refused start stopped place
  // and failed with "the hand is not empty".
  auto w = tower->world();
  const bt::Tree tree = tower->tree("s( pick(red,table) place(red,target) )");
  bt::Executor ex(tree);
  Status root = Status::Running;
  for (int t = 0; t < 100 && root == Status::Running; ++t) root = ex.tick(*w);
  EXPECT_EQ(root, Status::Failure);
  EXPECT_EQ(w->last_failure().find("the hand is not empty"), std::string::npos) << w->last_failure();
  EXPECT_NE(w->last_failure().find(": precondition "), std::string::npos) << w->last_failure();
}

TEST_F(PhysicsContract, C2AStartWhileASkillRunsFailsIfTheOtherStillRunsAtAdvance) {
  auto w = tower->world();
  const auto red = tower->action("pick(red,table)"), green = tower->action("pick(green,table)");
  ASSERT_EQ(w->start(red), Status::Running);
  w->advance();
  EXPECT_EQ(w->resume(red), Status::Running);
  ASSERT_EQ(w->start(green), Status::Running);  // a Parallel reached both
  w->advance();
  EXPECT_EQ(w->resume(green), Status::Failure);
  EXPECT_EQ(w->last_failure(), "pick(green,table): one agent: pick(red,table) is running");
  w->advance();
  EXPECT_EQ(finish(*w, red), Status::Success) << w->last_failure();
  EXPECT_TRUE(w->evaluate(tower->literal("holding(red)")));
  EXPECT_FALSE(w->evaluate(tower->literal("holding(green)")));
}

TEST_F(PhysicsContract, C2AStartBeginsOnceTheExecutorHaltedTheOther) {
  auto w = tower->world();
  const auto red = tower->action("pick(red,table)"), green = tower->action("pick(green,table)");
  ASSERT_EQ(w->start(red), Status::Running);
  w->advance();
  ASSERT_EQ(keep(*w, red, 2), Status::Running);
  ASSERT_EQ(w->start(green), Status::Running);
  w->halt(red);  // the end of the tick: red was not reached
  w->advance();
  EXPECT_EQ(finish(*w, green), Status::Success) << w->last_failure();
  EXPECT_TRUE(w->evaluate(tower->literal("holding(green)")));
  EXPECT_TRUE(w->evaluate(tower->literal("on(red,table)")));
}

TEST_F(PhysicsContract, C2ARestartAtAnotherNodeSurvivesTheOtherNodesHalt) {
  // The livelock of the search trees: the same action at two nodes, the first restarting it
  // while the second is halted at the end of the tick. Before, the halt stopped the restart and
  // the next resume failed ("preempted by another skill"), every two ticks, for ever.
  auto w = tower->world();
  const auto pick = tower->action("pick(red,table)");
  ASSERT_EQ(w->start(pick), Status::Running);
  w->advance();
  ASSERT_EQ(keep(*w, pick, 2), Status::Running);
  ASSERT_EQ(w->start(pick), Status::Running);  // another node starts it
  w->halt(pick);                               // the node it ran at is halted
  w->advance();
  EXPECT_EQ(finish(*w, pick), Status::Success) << w->last_failure();
}

TEST_F(PhysicsContract, C2AStartHaltedInItsOwnTickNeverMoves) {
  auto w = tower->world();
  const auto pick = tower->action("pick(red,table)");
  ASSERT_EQ(w->start(pick), Status::Running);
  w->halt(pick);  // a Parallel that finished in the same tick
  const auto before = w->gripper_pose();
  for (int t = 0; t < 5; ++t) w->advance();
  EXPECT_NEAR(w->gripper_pose().position[2], before.position[2], 1e-6);
  EXPECT_TRUE(w->evaluate(tower->literal("hand_empty")));
}

TEST_F(PhysicsContract, C4AHaltStopsTheSkillWhereItIs) {
  auto w = tower->world();
  const auto pick = tower->action("pick(red,table)");
  ASSERT_EQ(w->start(pick), Status::Running);
  w->advance();
  ASSERT_EQ(keep(*w, pick, 3), Status::Running);
  w->halt(pick);
  for (int t = 0; t < 10; ++t) w->advance();
  EXPECT_TRUE(w->evaluate(tower->literal("hand_empty")));
  EXPECT_TRUE(w->evaluate(tower->literal("on(red,table)")));
  w->halt(pick);  // not running: nothing
  EXPECT_EQ(testing::run_action(*w, pick), Status::Success) << w->last_failure();
}

}  // namespace
}  // namespace btforge
