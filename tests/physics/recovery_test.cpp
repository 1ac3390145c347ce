// Every drop is recoverable (docs/file-formats.md "Physics predicates"): a brick that comes to rest misaligned
// or rotated on another brick is on(x, table) -- loose -- so the
// planner's tree picks it from where it lies and places it again, and a misaligned brick in the
// goal position is never counted done. CTest label `slow`.
#include <gtest/gtest.h>

#include <cmath>

#include <Simbody.h>

#include "btforge/bt/executor.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/replan/replan.hpp"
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
  // Red picked and placed on the target, and settled there.
  static void red_on_target(sim::physics::PhysicsWorld& world) {
    for (const char* a : {"pick(red,table)", "place(red,target)"})
      ASSERT_EQ(run_action(world, tower->action(a)), Status::Success) << a << ": " << world.last_failure();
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
  // A brick lying on its side (a drop's outcome) at (x, y).
  static sim::BodyPose on_its_side(const sim::physics::PhysicsWorld& world, const std::string& name, double x,
                                   double y) {
    sim::BodyPose p = pose_of(world, name);
    const SimTK::Quaternion q = SimTK::Rotation(SimTK::Pi / 2, SimTK::XAxis).convertRotationToQuaternion();
    for (int k = 0; k < 4; ++k) p.orientation[k] = q[k];
    p.position[0] = x;
    p.position[1] = y;
    p.position[2] = tower->config.table_height + tower->config.brick_size[1] / 2;
    return p;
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
  // Red on the target, green in the hand, and blue set down loose on red 9 mm off-centre, where
  // green must go: place(green, red) has to move blue aside first.
  void green_held_over_loose_blue(sim::physics::PhysicsWorld& world) {
    for (const char* a : {"pick(red,table)", "place(red,target)", "pick(green,table)"})
      ASSERT_EQ(run_action(world, tower->action(a)), Status::Success) << a << ": " << world.last_failure();
    ASSERT_TRUE(world.set_brick_pose(on_top_of(world, "blue", "red", 0.009, 0.0)));
    settle(world);
  }
  void expect_tower_built(sim::physics::PhysicsWorld& world) {
    for (model::LiteralId g : tower->grounded.goal) EXPECT_TRUE(world.evaluate(g)) << tower->grounded.literal_name(g);
    EXPECT_LT(world.goal_error_mm(), 3.0);
  }
};

TEST_F(RecoveryTest, ABrickSetDownNineMillimetresOffOnAnotherIsPickedAndPlacedAgain) {
  auto world = tower->world();
  red_and_green_placed(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.009, 0.0)));
  settle(*world);
  ASSERT_GT(std::abs(pose_of(*world, "green").position[0] - pose_of(*world, "red").position[0]), 0.005);
  EXPECT_FALSE(holds(*world, "on(green,red)"));   // the goal demands the aligned pose
  EXPECT_TRUE(holds(*world, "on(green,table)"));  // loose: pick(green, table) applies
  EXPECT_TRUE(holds(*world, "clear(red)"));       // no brick aligned on red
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

TEST_F(RecoveryTest, ALooseBrickOnTheTargetBrickIsMovedAsideAndThePlaceGoesOn) {
  // Blue lies loose on red where green must go. It is on(blue, table) wherever it lies, so the
  // place moves it to free table room (green set down and picked up again) and no atom changes.
  auto world = tower->world();
  ASSERT_NO_FATAL_FAILURE(green_held_over_loose_blue(*world));
  ASSERT_TRUE(holds(*world, "on(blue,table)"));
  EXPECT_EQ(run_action(*world, tower->action("place(green,red)"), 600), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->dead_end().empty()) << world->dead_end();
  settle(*world);
  EXPECT_TRUE(holds(*world, "on(green,red)"));
  EXPECT_TRUE(holds(*world, "on(blue,table)"));
  EXPECT_TRUE(holds(*world, "hand_empty"));
  // Blue lies flat on the table, clear of the target and of the other bricks.
  const auto blue = pose_of(*world, "blue");
  EXPECT_NEAR(blue.position[2], tower->config.table_height + tower->config.brick_size[2] / 2, 1e-3);
  EXPECT_GT(std::hypot(blue.position[0], blue.position[1]), 0.04);
}

TEST_F(RecoveryTest, ConditionsDoNotChangeWhileABrickIsMovedAside) {
  // The tree ticks place(green, red) while the hand sets green down and carries blue: every
  // condition reads as when the sub-motion began (holding(green), not hand_empty), so the
  // reactive tree does not preempt the place.
  auto world = tower->world();
  ASSERT_NO_FATAL_FAILURE(green_held_over_loose_blue(*world));
  const model::ActionId place = tower->action("place(green,red)");
  Status s = world->start(place);
  bool held_blue = false;
  for (int t = 0; s == Status::Running && t < 600; ++t) {
    world->advance();
    const int grasped = world->gripper_pose().grasped;
    held_blue = held_blue || grasped == tower->brick("blue");
    const sim::BodyPose green = pose_of(*world, "green"), red = pose_of(*world, "red");
    const bool green_set_down =
        std::hypot(green.position[0] - red.position[0], green.position[1] - red.position[1]) > 0.02;
    if (grasped == tower->brick("blue") || (grasped < 0 && green_set_down)) {  // the sub-motion
      EXPECT_TRUE(holds(*world, "holding(green)")) << "tick " << t;
      EXPECT_FALSE(holds(*world, "hand_empty")) << "tick " << t;
    }
    s = world->resume(place);
  }
  EXPECT_TRUE(held_blue);
  EXPECT_EQ(s, Status::Success) << world->last_failure();
  EXPECT_TRUE(holds(*world, "hand_empty"));  // live again once the skill ended
}

TEST_F(RecoveryTest, ARandomFailureWaitsForTheMoveAsideToEnd) {
  // A random action failure drawn within place's nominal duration falls in the sub-motion: it
  // takes effect once blue is aside and green is back in the hand, so the hand never fails
  // holding a brick no condition of the tree describes.
  auto world = tower->world();
  ASSERT_NO_FATAL_FAILURE(green_held_over_loose_blue(*world));
  model::Disturbances d;
  d.action_failure_probability = 1.0;
  world->set_disturbances(d);
  EXPECT_EQ(run_action(*world, tower->action("place(green,red)"), 600), Status::Failure);
  EXPECT_NE(world->last_failure().find("random action failure"), std::string::npos) << world->last_failure();
  EXPECT_TRUE(holds(*world, "holding(green)"));
  const sim::BodyPose blue = pose_of(*world, "blue"), red = pose_of(*world, "red");
  EXPECT_GT(std::hypot(blue.position[0] - red.position[0], blue.position[1] - red.position[1]), 0.03);
}

TEST_F(RecoveryTest, HaltingAMoveAsideLetsTheCarriedBrickGo) {
  auto world = tower->world();
  ASSERT_NO_FATAL_FAILURE(green_held_over_loose_blue(*world));
  const model::ActionId place = tower->action("place(green,red)");
  Status s = world->start(place);
  for (int t = 0; t < 300 && s == Status::Running && world->gripper_pose().grasped != tower->brick("blue"); ++t) {
    world->advance();
    s = world->resume(place);
  }
  ASSERT_EQ(world->gripper_pose().grasped, tower->brick("blue"));
  world->halt(place);
  EXPECT_TRUE(holds(*world, "hand_empty"));  // conditions are live again, and the hand is open
  EXPECT_FALSE(holds(*world, "holding(blue)"));
}

TEST_F(RecoveryTest, TheTreeMovesALooseBrickLyingOnTheBrickToPick) {
  // Blue dropped onto green where green waits on the table: pick(green, table) moves blue
  // aside first, and the planner's tree builds the tower.
  auto world = tower->world();
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "blue", "green", 0.007, 0.2)));
  settle(*world);
  ASSERT_TRUE(holds(*world, "on(blue,table)"));
  ASSERT_TRUE(holds(*world, "on(green,table)"));
  EXPECT_EQ(tick_until_done(planned(), *world, 3000), Status::Success) << world->last_failure() << world->fault();
  EXPECT_TRUE(world->dead_end().empty()) << world->dead_end();
  expect_tower_built(*world);
}

TEST_F(RecoveryTest, TheTreeMovesALooseBrickLyingAcrossTheTargetSpot) {
  // Blue lies flat 14 mm off the target's centre (tolerance 5 mm: not on it) while red is to go
  // there: place(red, target) moves blue aside; the tree then builds the tower with it.
  auto world = tower->world();
  sim::BodyPose blue = pose_of(*world, "blue");
  blue.position[0] = 0.0;
  blue.position[1] = 0.014;
  ASSERT_TRUE(world->set_brick_pose(blue));
  settle(*world);
  ASSERT_TRUE(holds(*world, "clear(target)"));
  EXPECT_EQ(tick_until_done(planned(), *world, 3000), Status::Success) << world->last_failure() << world->fault();
  EXPECT_TRUE(world->dead_end().empty()) << world->dead_end();
  expect_tower_built(*world);
}

TEST_F(RecoveryTest, ABrickLyingOnItsSideIsPickedTurnedUprightInTheLiftAndPlaced) {
  // Red on its side at its start: the fingers hold it as it lies and turn it upright while the
  // lift takes it clear of the table; the planner's tree builds the tower.
  auto world = tower->world();
  const sim::BodyPose red = pose_of(*world, "red");
  ASSERT_TRUE(world->set_brick_pose(on_its_side(*world, "red", red.position[0], red.position[1])));
  settle(*world);
  ASSERT_TRUE(holds(*world, "on(red,table)"));
  ASSERT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->fault().empty()) << world->fault();
  const sim::BodyPose held = pose_of(*world, "red");
  const SimTK::Rotation R(SimTK::Quaternion(
      SimTK::Vec4(held.orientation[0], held.orientation[1], held.orientation[2], held.orientation[3])));
  EXPECT_GT(std::abs(R.col(2)[2]), std::cos(2.0 * SimTK::Pi / 180)) << "held upright";
  EXPECT_EQ(tick_until_done(planned(), *world, 3000), Status::Success) << world->last_failure() << world->fault();
  expect_tower_built(*world);
}

TEST_F(RecoveryTest, ABrickOnItsSideAcrossTheTargetIsMovedAside) {
  auto world = tower->world();
  ASSERT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Success) << world->last_failure();
  ASSERT_TRUE(world->set_brick_pose(on_its_side(*world, "blue", 0.0, 0.004)));
  settle(*world);
  EXPECT_EQ(run_action(*world, tower->action("place(red,target)"), 600), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->fault().empty()) << world->fault();
  settle(*world);
  EXPECT_TRUE(holds(*world, "on(red,target)"));
  EXPECT_TRUE(holds(*world, "on(blue,table)"));
}

TEST_F(RecoveryTest, ABrickAlignedOnALooseOneIsLooseTooAndBothAreMovedAside) {
  // Green lies loose on red (9 mm off) and blue stands aligned on green: the tower is wrong from
  // green up, so blue is loose as well (on(blue, table), not on(blue, green)) and pick(red,
  // target) moves blue, then green, aside and picks red.
  auto world = tower->world();
  red_on_target(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.009, 0.0)));
  settle(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "blue", "green", 0.0, 0.0)));
  settle(*world);
  EXPECT_FALSE(holds(*world, "on(blue,green)"));
  EXPECT_TRUE(holds(*world, "on(blue,table)"));
  EXPECT_TRUE(holds(*world, "clear(green)"));
  EXPECT_TRUE(holds(*world, "clear(red)"));
  EXPECT_EQ(run_action(*world, tower->action("pick(red,target)"), 1500), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->dead_end().empty()) << world->dead_end();
  EXPECT_TRUE(holds(*world, "holding(red)"));
  settle(*world);
  EXPECT_TRUE(holds(*world, "on(green,table)"));
  EXPECT_TRUE(holds(*world, "on(blue,table)"));
}

// reverse4's planner's-tree failures (bench seed 211, episodes 41 and 68): a dropped brick struck
// the tower and left a middle brick 1.3 mm off (or 2 degrees rotated) on the one below with the
// next one still aligned on it. Counted on the loose one, that brick made it unclear, and the
// static tree has no branch for clear() of a brick it has already placed: stuck. A brick aligned
// on a loose one is loose, so the tree picks the loose one (moving the other aside) and rebuilds.
TEST_F(RecoveryTest, ThePlannersTreeRebuildsATowerWhoseMiddleBrickWasKnockedLooseUnderAnAlignedOne) {
  auto world = tower->world();
  red_on_target(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.0013, 0.0)));
  settle(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "blue", "green", 0.0, 0.0)));
  settle(*world);
  ASSERT_FALSE(holds(*world, "on(green,red)"));
  EXPECT_EQ(tick_until_done(planned(), *world, 3000), Status::Success) << world->last_failure() << world->fault();
  expect_tower_built(*world);
}

// A brick placed on a loose one would be loose itself: place fails at once, naming the target.
TEST_F(RecoveryTest, APlaceOntoALooseBrickFailsNamingIt) {
  auto world = tower->world();
  red_on_target(*world);
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.009, 0.0)));
  settle(*world);
  ASSERT_EQ(run_action(*world, tower->action("pick(blue,table)")), Status::Success) << world->last_failure();
  EXPECT_EQ(run_action(*world, tower->action("place(blue,green)")), Status::Failure);
  EXPECT_NE(world->last_failure().find("the target brick does not stand (green rests on red 9"), std::string::npos)
      << world->last_failure();
}

TEST_F(RecoveryTest, ABrickRotatedEighteenDegreesOnTheTableIsPickedWhereItLies) {
  auto world = tower->world();
  sim::BodyPose green = pose_of(*world, "green");
  const SimTK::Quaternion q = SimTK::Rotation(18.0 * SimTK::Pi / 180, SimTK::ZAxis).convertRotationToQuaternion();
  for (int k = 0; k < 4; ++k) green.orientation[k] = q[k];
  green.position[0] += 0.009;
  ASSERT_TRUE(world->set_brick_pose(green));
  settle(*world);
  ASSERT_TRUE(holds(*world, "on(green,table)"));
  EXPECT_EQ(tick_until_done(planned(), *world, 3000), Status::Success) << world->last_failure() << world->fault();
  expect_tower_built(*world);
}

// Red knocked partly off the target with green still aligned on it (tower3 benchmark episodes 28
// and 88; towers4x3's towers struck by a dropped brick): a base partly on a spot does not stand,
// so green is loose, clear(red) holds and the planner's tree picks red (moving green aside).
TEST_F(RecoveryTest, ABaseKnockedPartlyOffItsSpotUnderAnAlignedBrickIsRebuiltByThePlannersTree) {
  auto world = tower->world();
  world->reset(1);
  sim::BodyPose red = pose_of(*world, "red");
  red.position[0] = 0.012;
  red.position[1] = -0.004;
  ASSERT_TRUE(world->set_brick_pose(red));
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.0, 0.0)));
  settle(*world);
  ASSERT_TRUE(holds(*world, "on(red,table)"));
  EXPECT_TRUE(holds(*world, "on(green,table)"));
  EXPECT_TRUE(holds(*world, "clear(red)"));
  EXPECT_EQ(tick_until_done(planned(), *world, 3000), Status::Success) << world->last_failure() << world->fault();
  expect_tower_built(*world);
}

TEST_F(RecoveryTest, ALooseBaseCarryingAnAlignedBrickIsRecoveredByReplanning) {
  // Red clear of the target on the table with green aligned on it: a two-brick stack that
  // stands, so clear(red) is false, which held while planning; the static tree has no branch for
  // it and fails; `--replan` expands clear(red) at run time and builds the tower.
  const auto disturb = [](sim::EpisodeWorld& w) {
    auto& world = static_cast<sim::physics::PhysicsWorld&>(w);
    sim::BodyPose red = pose_of(world, "red");
    red.position[0] = -0.045;
    red.position[1] = -0.004;
    ASSERT_TRUE(world.set_brick_pose(red));
    ASSERT_TRUE(world.set_brick_pose(on_top_of(world, "green", "red", 0.0, 0.0)));
    settle(world);
  };
  auto world = tower->world();
  world->reset(1);
  disturb(*world);
  ASSERT_TRUE(holds(*world, "on(green,red)"));
  ASSERT_TRUE(holds(*world, "on(red,table)"));
  EXPECT_EQ(tick_until_done(planned(), *world, 3000), Status::Failure);

  bt::Tree tree = planned();
  replan::ReplanOptions options;
  options.episode.seed = 1;
  options.episode.max_ticks = 3000;
  options.before_tick = [&](std::uint64_t tick, sim::EpisodeWorld& w) {
    if (tick == 0) disturb(w);
  };
  replan::ReplanStats stats;
  const auto r = replan::run_episode_with_replanning(planner::Problem::from_grounded(tower->grounded), tree, *world,
                                                     options, tower->domain.cost, &stats);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_GE(stats.expansions, 1u);
  expect_tower_built(*world);
}

TEST_F(RecoveryTest, A2x4LyingBesideTheTowerIsPlacedWithoutTakingTheTowerApart) {
  // The bridge scene's state of QA session 15 (M2) built by hand: blue made a 2x4 and lying on
  // the table 1.2 mm beside red, which stands on the target with green aligned on it; green's
  // centre is 34.5 mm from blue's, one brick height up. Green does not lie on blue, so
  // pick(blue, table) leaves it there (before, the pick moved green aside, the tree put it back,
  // and so on to the tick limit).
  sim::physics::SceneConfig long_blue = tower->config;
  const double side = tower->config.brick_size[0], h = tower->config.brick_size[2];
  long_blue.brick(tower->brick("blue")).size = {2 * side, side, h};
  auto world = tower->world(&long_blue);
  sim::BodyPose red = pose_of(*world, "red");
  red.position[0] = red.position[1] = 0.0;  // the target spot's centre
  ASSERT_TRUE(world->set_brick_pose(red));
  ASSERT_TRUE(world->set_brick_pose(on_top_of(*world, "green", "red", 0.0, 0.0)));
  sim::BodyPose blue = pose_of(*world, "blue");
  blue.position[0] = 0.010;
  blue.position[1] = side + 0.0012;
  ASSERT_TRUE(world->set_brick_pose(blue));
  settle(*world);
  ASSERT_TRUE(holds(*world, "on(red,target)"));
  ASSERT_TRUE(holds(*world, "on(green,red)"));
  ASSERT_TRUE(holds(*world, "on(blue,table)"));
  EXPECT_EQ(tick_until_done(planned(), *world), Status::Success) << world->last_failure() << world->fault();
  for (model::LiteralId g : tower->grounded.goal) EXPECT_TRUE(world->evaluate(g)) << tower->grounded.literal_name(g);
}

}  // namespace
}  // namespace btforge::testing
