// Skill tests on the tower3 scene: pick, place, press, and the predicates they make true.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "btforge/bt/world.hpp"
#include "btforge/sim/physics/gripper.hpp"
#include "btforge/sim/skill_timing.hpp"

#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using bt::Status;

struct SkillsTest : Tower3PhysicsTest {
  const sim::BodyPose& pose(const std::vector<sim::BodyPose>& poses, const std::string& name) {
    for (const auto& p : poses)
      if (p.name == name) return p;
    throw std::runtime_error("no brick " + name);
  }
};

TEST_F(SkillsTest, PickLiftsTheBrickAtLeastTwoCentimetres) {
  auto world = tower->world();
  const double z0 = pose(world->brick_poses(), "red").position[2];
  ASSERT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->fault().empty()) << world->fault();
  const double z1 = pose(world->brick_poses(), "red").position[2];
  EXPECT_GE(z1 - z0, 0.02);
  EXPECT_TRUE(world->evaluate(tower->literal("holding(red)")));
  EXPECT_FALSE(world->evaluate(tower->literal("hand_empty")));
  EXPECT_FALSE(world->evaluate(tower->literal("on(red,table)")));
  // The others did not move.
  EXPECT_TRUE(world->evaluate(tower->literal("on(green,table)")));
  EXPECT_TRUE(world->evaluate(tower->literal("on(blue,table)")));
}

TEST_F(SkillsTest, APlaceStartedLowRisesStraightUpBeforeMovingAcross) {
  // A reactive tree halts pick as soon as the brick is held, low in the lift; the place that
  // follows must not carry the brick on a diagonal through whatever stands in between.
  auto world = tower->world();
  const auto pick = tower->action("pick(red,table)");
  const auto held = tower->literal("holding(red)");
  Status s = world->start(pick);
  world->advance();
  for (int t = 0; t < 100 && s == Status::Running && !world->evaluate(held); ++t) {
    s = world->resume(pick);
    world->advance();
  }
  ASSERT_TRUE(world->evaluate(held)) << world->last_failure();
  world->halt(pick);
  const sim::BodyPose start = pose(world->brick_poses(), "red");
  const double carry_z = tower->config.table_height + tower->config.gripper.carry_height;
  ASSERT_LT(start.position[2], carry_z - 0.02);  // really low
  const auto place = tower->action("place(red,target)");
  s = world->start(place);
  world->advance();
  double highest_before_moving = 0.0;
  for (int t = 0; t < 200 && s == Status::Running; ++t) {
    const sim::BodyPose p = pose(world->brick_poses(), "red");
    const double across = std::hypot(p.position[0] - start.position[0], p.position[1] - start.position[1]);
    const double to_target = std::hypot(p.position[0], p.position[1]);  // the spot is at the origin
    if (across > 0.002 && to_target > 0.002) {
      EXPECT_GE(p.position[2], carry_z - 0.002)
          << "tick " << t << ": moved " << across << " m across at z " << p.position[2];
    } else {
      highest_before_moving = std::max(highest_before_moving, p.position[2]);
    }
    s = world->resume(place);
    world->advance();
  }
  EXPECT_EQ(s, Status::Success) << world->last_failure();
  EXPECT_GE(highest_before_moving, carry_z - 0.002);  // it did rise on the spot
  EXPECT_TRUE(world->evaluate(tower->literal("on(red,target)")));
}

TEST_F(SkillsTest, PlaceOnABrickLandsWithinOneMillimetreAtTheRightHeight) {
  auto world = tower->world();
  ASSERT_EQ(run_action(*world, tower->action("pick(green,table)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("place(green,red)")), Status::Success) << world->last_failure();
  for (int i = 0; i < 5; ++i) world->advance();  // settle
  const auto poses = world->brick_poses();
  const auto& red = pose(poses, "red");
  const auto& green = pose(poses, "green");
  EXPECT_LT(std::abs(green.position[0] - red.position[0]), 1e-3);
  EXPECT_LT(std::abs(green.position[1] - red.position[1]), 1e-3);
  EXPECT_NEAR(green.position[2] - red.position[2], tower->config.brick_size[2], 1e-4);
  EXPECT_TRUE(world->evaluate(tower->literal("on(green,red)")));
  EXPECT_TRUE(world->evaluate(tower->literal("hand_empty")));
  EXPECT_FALSE(world->evaluate(tower->literal("clear(red)")));
  EXPECT_TRUE(world->evaluate(tower->literal("clear(green)")));
  EXPECT_FALSE(world->evaluate(tower->literal("pressed(green)")));
}

TEST_F(SkillsTest, PlaceOnTheTargetSpotMakesOnTargetTrueAndTargetNotClear) {
  auto world = tower->world();
  EXPECT_TRUE(world->evaluate(tower->literal("clear(target)")));
  ASSERT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("place(red,target)")), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->evaluate(tower->literal("on(red,target)")));
  EXPECT_FALSE(world->evaluate(tower->literal("on(red,table)")));
  EXPECT_FALSE(world->evaluate(tower->literal("clear(target)")));
  EXPECT_TRUE(world->evaluate(tower->literal("clear(table)")));
}

TEST_F(SkillsTest, PressMergesTheStuds) {
  auto world = tower->world();
  ASSERT_EQ(run_action(*world, tower->action("pick(green,table)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("place(green,red)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("press(green,red)")), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->evaluate(tower->literal("pressed(green)")));
  EXPECT_TRUE(world->evaluate(tower->literal("on(green,red)")));
  const auto poses = world->brick_poses();
  // Merged: snapped onto the stud grid of the brick below.
  EXPECT_NEAR(pose(poses, "green").position[0], pose(poses, "red").position[0], 1e-4);
  EXPECT_NEAR(pose(poses, "green").position[1], pose(poses, "red").position[1], 1e-4);
  // Picking it again pulls the studs apart.
  ASSERT_EQ(run_action(*world, tower->action("pick(green,red)")), Status::Success) << world->last_failure();
  EXPECT_FALSE(world->evaluate(tower->literal("pressed(green)")));
}

TEST_F(SkillsTest, AtRestWhileTheRobotPressesButNotWhileADroppedBrickFalls) {
  // Episodes do not tick the tree while the world is not at rest: a brick the gripper pushes
  // must not count as moving on its own, or every press would stall for settle_ticks.
  auto world = tower->world();
  ASSERT_EQ(run_action(*world, tower->action("pick(green,table)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("place(green,red)")), Status::Success) << world->last_failure();
  for (int i = 0; i < 5 && !world->at_rest(); ++i) world->advance();  // green settles and sleeps
  ASSERT_TRUE(world->at_rest());
  const auto press = tower->action("press(green,red)");
  Status s = world->start(press);
  world->advance();
  int ticks = 0;
  for (; s == Status::Running && ticks < 200; ++ticks) {
    EXPECT_TRUE(world->at_rest()) << "tick " << ticks << " of the press";
    s = world->resume(press);
    world->advance();
  }
  EXPECT_EQ(s, Status::Success) << world->last_failure();
  EXPECT_GT(ticks, 3);
  // A dropped brick is not at rest until it has landed and settled.
  model::Disturbances d;
  d.drop_probability = 1.0;
  world->set_disturbances(d);
  ASSERT_EQ(run_action(*world, tower->action("pick(blue,table)")), Status::Success) << world->last_failure();
  const auto place = tower->action("place(blue,target)");
  s = world->start(place);
  world->advance();
  int moving_ticks = 0;
  for (int t = 0; t < 200 && (s == Status::Running || !world->at_rest()); ++t) {
    moving_ticks += world->at_rest() ? 0 : 1;
    if (s == Status::Running) s = world->resume(place);
    world->advance();
  }
  EXPECT_EQ(s, Status::Failure);
  EXPECT_GE(world->stats().drops, 1u);
  EXPECT_GE(moving_ticks, 1);  // the fall takes more than a tick
  EXPECT_TRUE(world->at_rest());
}

TEST_F(SkillsTest, SkillsFailWhenTheyCannotAct) {
  auto world = tower->world();
  // Not holding green: place is refused at once, by its grounded preconditions (the action
  // contract's C1, checked before the skill is made).
  EXPECT_EQ(world->start(tower->action("place(green,red)")), Status::Failure);
  EXPECT_NE(world->last_failure().find("precondition holding(green)"), std::string::npos) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("pick(green,table)")), Status::Success);
  // Hand full: pick fails.
  EXPECT_EQ(world->start(tower->action("pick(blue,table)")), Status::Failure);
  ASSERT_EQ(run_action(*world, tower->action("place(green,red)")), Status::Success);
  // Red is covered: it cannot be picked, and blue cannot be placed on it.
  EXPECT_EQ(world->start(tower->action("pick(red,table)")), Status::Failure);
  ASSERT_EQ(run_action(*world, tower->action("pick(blue,table)")), Status::Success);
  EXPECT_EQ(run_action(*world, tower->action("place(blue,red)")), Status::Failure);
  EXPECT_NE(world->last_failure().find("precondition clear(red)"), std::string::npos) << world->last_failure();
}

TEST_F(SkillsTest, HaltStopsTheGripperCleanly) {
  auto world = tower->world();
  const auto action = tower->action("pick(blue,table)");
  ASSERT_EQ(world->start(action), Status::Running);
  for (int i = 0; i < 3; ++i) world->advance();
  world->halt(action);
  for (int i = 0; i < 10; ++i) world->advance();
  EXPECT_TRUE(world->fault().empty()) << world->fault();
  EXPECT_TRUE(world->evaluate(tower->literal("hand_empty")));
  EXPECT_TRUE(world->evaluate(tower->literal("on(blue,table)")));
  // The halted action is gone: resuming it fails; starting anew works.
  EXPECT_EQ(world->resume(action), Status::Failure);
  EXPECT_EQ(run_action(*world, action), Status::Success) << world->last_failure();
}

TEST_F(SkillsTest, KnockDisturbanceSendsAPlacedBrickBackToItsStart) {
  auto world = tower->world();
  model::Disturbances d;
  d.knock_probability = 1.0;
  world->set_disturbances(d);
  ASSERT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("place(red,target)")), Status::Success) << world->last_failure();
  EXPECT_EQ(world->stats().knocks, 1u);
  EXPECT_FALSE(world->evaluate(tower->literal("on(red,target)")));
  EXPECT_TRUE(world->evaluate(tower->literal("on(red,table)")));
  const auto& red = pose(world->brick_poses(), "red");
  EXPECT_NEAR(red.position[0], tower->config.bricks[0].x, 1e-9);
  EXPECT_NEAR(red.position[1], tower->config.bricks[0].y, 1e-9);
}

TEST_F(SkillsTest, KnockDisturbanceHitsABrickPlacedByAReactiveTree) {
  // A reactive tree halts place as soon as on() holds, before the retreat ends: the knock is
  // drawn at the release, so a tree meets knocks too (it met none when they were drawn at the
  // end of the retreat).
  auto world = tower->world();
  model::Disturbances d;
  d.knock_probability = 1.0;
  world->set_disturbances(d);
  sim::EpisodeOptions options;
  options.seed = 1;
  options.max_ticks = 150;
  const auto r = sim::run_episode(tower->tree(tower_genome()), *world, options, tower->domain.cost);
  EXPECT_NE(r.outcome, sim::Outcome::Success);
  EXPECT_GE(world->stats().knocks, 1u);
}

TEST_F(SkillsTest, RandomActionFailureMakesASkillFail) {
  auto world = tower->world();
  model::Disturbances d;
  d.action_failure_probability = 1.0;
  world->set_disturbances(d);
  EXPECT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Failure);
  EXPECT_NE(world->last_failure().find("random action failure"), std::string::npos) << world->last_failure();
  EXPECT_TRUE(world->fault().empty());
}

TEST_F(SkillsTest, ABrickAcrossTheTargetIsNotOnItAndIsMovedAsideForAnother) {
  // Green lies 17 mm off the target's centre (the spot's tolerance is 5 mm), as a brick dropped
  // near the tower does: clear(target) holds as in the symbolic model (nothing is on it), but
  // another brick does not fit there, so place(red, target) first moves green to free table room
  // (docs/file-formats.md "Physics predicates"); green itself can be put on the spot too.
  sim::physics::SceneConfig across = tower->config;
  across.brick(tower->brick("green")).x = 0.017;
  across.brick(tower->brick("green")).y = 0.0;
  auto world = tower->world(&across);
  EXPECT_TRUE(world->evaluate(tower->literal("clear(target)")));
  EXPECT_FALSE(world->evaluate(tower->literal("on(green,target)")));
  EXPECT_TRUE(world->evaluate(tower->literal("on(green,table)")));
  ASSERT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("place(red,target)"), 600), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->evaluate(tower->literal("on(red,target)")));
  EXPECT_TRUE(world->evaluate(tower->literal("on(green,table)")));
  const auto& green = pose(world->brick_poses(), "green");
  EXPECT_GT(std::hypot(green.position[0], green.position[1]), 0.04);
  ASSERT_EQ(run_action(*world, tower->action("pick(red,target)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("place_on_table(red,table)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("pick(green,table)")), Status::Success) << world->last_failure();
  ASSERT_EQ(run_action(*world, tower->action("place(green,target)")), Status::Success) << world->last_failure();
  EXPECT_TRUE(world->evaluate(tower->literal("on(green,target)")));
  EXPECT_FALSE(world->evaluate(tower->literal("clear(target)")));
}

TEST_F(SkillsTest, DropDisturbanceLetsTheCarriedBrickFall) {
  auto world = tower->world();
  model::Disturbances d;
  d.drop_probability = 1.0;
  world->set_disturbances(d);
  ASSERT_EQ(run_action(*world, tower->action("pick(blue,table)")), Status::Success) << world->last_failure();
  EXPECT_EQ(run_action(*world, tower->action("place(blue,target)")), Status::Failure);
  EXPECT_NE(world->last_failure().find("lost from the grasp"), std::string::npos) << world->last_failure();
  EXPECT_EQ(world->stats().drops, 1u);
  for (int i = 0; i < 20; ++i) world->advance();  // let it land and settle
  EXPECT_TRUE(world->fault().empty()) << world->fault();
  EXPECT_TRUE(world->evaluate(tower->literal("hand_empty")));
  EXPECT_FALSE(world->evaluate(tower->literal("holding(blue)")));
  // It fell: it is on the table again (somewhere), not in the air.
  EXPECT_LT(pose(world->brick_poses(), "blue").position[2], 0.5 * 0.0192 + 0.003);
}

// A drop comes in a carry's transit, never in the last descent onto the target: let go there, a
// few centimetres above its target, the brick lands on it aligned and counts as placed, which is
// no disturbance. Nor in the slow approach above the target (the last gripper.approach_distance
// of the carry across), which is the same case: a QA scene had a brick let go there land 0.8 mm
// off the centre of its target, and the tree skipped the rest of the place. Every carry still
// drops (probability 1), in the rise or the move across before the approach.
TEST_F(SkillsTest, ACarriedBrickIsNeverDroppedInTheDescentOntoTheTarget) {
  auto world = tower->world();
  model::Disturbances d;
  d.drop_probability = 1.0;
  world->set_disturbances(d);
  const double carry_z = tower->config.table_height + tower->config.gripper.carry_height;
  const auto& places = tower->config.places;
  const auto target = std::find_if(places.begin(), places.end(), [](const auto& p) { return p.name == "target"; });
  ASSERT_NE(target, places.end());
  const double approach = tower->config.gripper.approach_distance;
  ASSERT_GT(approach, 0.03);  // the test needs an approach longer than a tick of cruise
  const auto place = tower->action("place(blue,target)");
  int drops = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    world->reset(seed);
    ASSERT_EQ(run_action(*world, tower->action("pick(blue,table)")), Status::Success) << world->last_failure();
    Status s = world->start(place);
    for (int t = 0; t < 200 && s == Status::Running; ++t) {
      // The descent starts at a tick's resume, so the hand is below carry height at the start
      // of the tick in which the brick is let go exactly when the descent had begun.
      // The hand only comes nearer the target in the transit: where it was at the tick's start,
      // it was at least as far when the brick was let go in that tick.
      const auto hand = world->gripper_pose();
      const double off = std::hypot(hand.position[0] - target->x, hand.position[1] - target->y);
      const auto before = world->stats().drops;
      world->advance();
      if (world->stats().drops > before) {
        ++drops;
        EXPECT_GE(hand.position[2], carry_z - 1e-3) << "seed " << seed << ": let go in the descent";
        EXPECT_GE(off, approach) << "seed " << seed << ": let go " << off << " m from the target, in the approach";
      }
      s = world->resume(place);
    }
    for (int i = 0; i < 20; ++i) world->advance();  // let it land and settle
    EXPECT_FALSE(world->evaluate(tower->literal("on(blue,target)"))) << "seed " << seed << ": the drop placed it";
  }
  EXPECT_EQ(drops, 30);
}

// A carry onto the table has no drop: a brick let go anywhere is on(x, table), so a drop there
// was the place done for free, earlier and wherever the brick fell (Place::on_start). red, taken
// off the target, goes back to its start 0.1 m away, beyond the approach zone, with every carry
// dropped: before, it fell near the target and place failed with on(red,table) true all the same.
TEST_F(SkillsTest, ACarryOntoTheTableIsNeverDropped) {
  auto world = tower->world();
  model::Disturbances certain;
  certain.drop_probability = 1.0;
  const auto& red = tower->config.bricks[bt::to_index(tower->brick("red"))];
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    world->reset(seed);
    world->set_disturbances({});
    ASSERT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Success) << world->last_failure();
    ASSERT_EQ(run_action(*world, tower->action("place(red,target)")), Status::Success) << world->last_failure();
    ASSERT_EQ(run_action(*world, tower->action("pick(red,target)")), Status::Success) << world->last_failure();
    world->set_disturbances(certain);
    EXPECT_EQ(run_action(*world, tower->action("place_on_table(red,table)")), Status::Success)
        << "seed " << seed << ": " << world->last_failure();
    EXPECT_EQ(world->stats().drops, 0u) << "seed " << seed;
    for (int i = 0; i < 10; ++i) world->advance();
    const auto poses = world->brick_poses();
    const sim::BodyPose& at = pose(poses, "red");
    EXPECT_LE(std::hypot(at.position[0] - red.x, at.position[1] - red.y), tower->config.tolerances.xy)
        << "seed " << seed << ": red is not where place_on_table puts it";
    EXPECT_TRUE(world->evaluate(tower->literal("on(red,table)")));
    // The carry after it, onto the target, still drops (the draws go on as before).
    ASSERT_EQ(run_action(*world, tower->action("pick(red,table)")), Status::Success) << world->last_failure();
    EXPECT_EQ(run_action(*world, tower->action("place(red,target)")), Status::Failure) << "seed " << seed;
    EXPECT_EQ(world->stats().drops, 1u) << "seed " << seed;
  }
}

// A brick let go keeps the hand's velocity, and dropped at the minimum-jerk peak of a carry
// (1.875 x 0.25 m/s) from carry height it flew and tumbled 0.16-0.22 m: the carry across at
// carry height cruises at 1.2 x the average speed instead, in the same time.
TEST_F(SkillsTest, ABrickIsCarriedAcrossAtNoMoreThanItsCruiseSpeed) {
  auto world = tower->world();
  ASSERT_EQ(run_action(*world, tower->action("pick(blue,table)")), Status::Success) << world->last_failure();
  const auto place = tower->action("place(blue,target)");
  Status s = world->start(place);
  world->advance();
  sim::BodyPose last = pose(world->brick_poses(), "blue");
  double fastest = 0.0;  // m/s, the horizontal speed over a tick
  for (int t = 0; t < 200 && s == Status::Running; ++t) {
    s = world->resume(place);
    world->advance();
    const sim::BodyPose p = pose(world->brick_poses(), "blue");
    fastest = std::max(fastest, std::hypot(p.position[0] - last.position[0], p.position[1] - last.position[1]) / 0.1);
    last = p;
  }
  EXPECT_EQ(s, Status::Success) << world->last_failure();
  EXPECT_GT(fastest, 0.2);
  EXPECT_LE(fastest, 1.2 * tower->config.gripper.speed + 1e-3);
}

// The cruise profile: from rest to rest in the duration, its speed held at 1 / (1 - ramp) of the
// average between the ramps, and its velocity the derivative of its position throughout.
TEST(GripperPathTest, ACruiseReachesItsTargetInTheDurationAndHoldsItsSpeed) {
  sim::physics::GripperPath path;
  path.from = SimTK::Vec3(0.1, 0.0, 0.1);
  path.to = SimTK::Vec3(-0.2, 0.4, 0.1);
  path.t0 = 1.0;
  path.duration = 2.0;
  path.ramp = 1.0 / 6.0;
  const double average = (path.to - path.from).norm() / path.duration;
  EXPECT_LT(path.at(1.0).v.norm(), 1e-12);
  EXPECT_NEAR((path.at(3.0 - 1e-9).p - path.to).norm(), 0.0, 1e-9);
  EXPECT_NEAR(path.at(2.0).v.norm(), 1.2 * average, 1e-12);
  EXPECT_NEAR((path.at(2.0).p - (path.from + path.to) / 2).norm(), 0.0, 1e-12);
  double fastest = 0.0;
  for (int k = 1; k < 2000; ++k) {
    const double t = 1.0 + 2.0 * k / 2000;
    const auto r = path.at(t);
    fastest = std::max(fastest, r.v.norm());
    const SimTK::Vec3 dp = (path.at(t + 1e-6).p - path.at(t - 1e-6).p) / 2e-6;
    const SimTK::Vec3 dv = (path.at(t + 1e-6).v - path.at(t - 1e-6).v) / 2e-6;
    EXPECT_NEAR((dp - r.v).norm(), 0.0, 1e-6) << t;
    EXPECT_NEAR((dv - r.a).norm(), 0.0, 1e-4) << t;
  }
  EXPECT_LE(fastest, 1.2 * average + 1e-12);
}

// Carries blue from its start to the target in `world` and measures its horizontal speed over
// the ticks that end within `radius` of the target: the fastest and how many moved.
struct NearTarget {
  double fastest = 0.0;  // m/s
  int moving_ticks = 0;
};
NearTarget carry_near_target(const PhysicsDomain& tower, sim::physics::PhysicsWorld& world, double radius) {
  NearTarget out;
  EXPECT_EQ(run_action(world, tower.action("pick(blue,table)")), Status::Success) << world.last_failure();
  const auto place = tower.action("place(blue,target)");
  const auto& target = tower.config.place(tower.config.place_index(*tower.domain.find_object("target")));
  const auto blue = [&world] {
    for (const auto& p : world.brick_poses())
      if (p.name == "blue") return p;
    throw std::runtime_error("no brick blue");
  };
  Status s = world.start(place);
  world.advance();
  sim::BodyPose last = blue();
  for (int t = 0; t < 200 && s == Status::Running; ++t) {
    s = world.resume(place);
    world.advance();
    const sim::BodyPose p = blue();
    const double to_target = std::hypot(p.position[0] - target.x, p.position[1] - target.y);
    const double speed = std::hypot(p.position[0] - last.position[0], p.position[1] - last.position[1]) / 0.1;
    if (to_target < radius && speed > 1e-3) {
      out.fastest = std::max(out.fastest, speed);
      ++out.moving_ticks;
    }
    last = p;
  }
  EXPECT_EQ(s, Status::Success) << world.last_failure();
  return out;
}

// A brick let go in the last centimetres before its target tower lands on the tower's top edge
// with the hand's velocity: at the cruise's 0.3 m/s it tipped over the edge and tumbled off,
// 0.15-0.20 m from its release (mixed16). The carry slows to its approach speed (0.1 m/s)
// over its last 6 cm, as an arm approaching where it sets a brick down does.
TEST_F(SkillsTest, ACarriedBrickApproachesItsTargetSlowly) {
  auto world = tower->world();
  const NearTarget near = carry_near_target(*tower, *world, 0.06);
  EXPECT_GE(near.moving_ticks, 3);
  EXPECT_LE(near.fastest, 0.1 + 2e-3);
}

// One motion profile for both worlds (gripper_motion.hpp motion_progress): the physics world's
// reference is the shared profile on its own clock to the bit, and the symbolic world's hand
// after n ticks of a run (SkillRun::where, where a halt leaves it) is the physics reference n
// ticks into the same motions: to the bit when the motion starts at time 0, within rounding on
// a clock that started at another time. A caller of its own fails here: GripperPath::at passing
// (t - t0) on a clock from 0, as session 14 tried, differs in the last bits (and then fails
// ACarriedBrickApproachesItsTargetSlowly, docs/ARCHITECTURE.md "Symbolic timings from
// the hand's place");
// tests/sim/motion_profile_test.cpp pins the profile's figures.
TEST_F(SkillsTest, BothWorldsMoveTheHandByOneProfile) {
  namespace ph = sim::physics;
  const ph::SceneConfig& c = tower->config;
  const double carry_z = c.table_height + c.gripper.carry_height;
  const int blue = tower->brick("blue");
  const ph::BrickConfig& b = c.brick(blue);
  const auto& spot = c.place(c.place_index(*tower->domain.find_object("target")));
  const ph::HandPlace home{0.0, 0.0, carry_z, 0.0};
  const ph::HandPlace brick{b.x, b.y, c.table_height + 0.5 * c.brick_height(blue), b.yaw};
  const ph::HandPlace above_brick{b.x, b.y, carry_z, 0.3};
  const ph::HandPlace on_spot{spot.x, spot.y, c.table_height + 0.5 * c.brick_height(blue), spot.yaw};
  const ph::SkillRun pick = ph::plan_skill(c, ph::SkillKind::Pick, home, brick);
  const ph::SkillRun place = ph::plan_skill(c, ph::SkillKind::Place, above_brick, on_spot);
  int carries = 0, compared = 0;
  for (const ph::SkillRun* run : {&pick, &place}) {
    for (std::size_t i = 0; i < run->motion_count; ++i) {
      const ph::SkillMotion& m = run->motions[i];
      const int end = i + 1 < run->motion_count ? run->motions[i + 1].start : run->ticks.timing().duration;
      carries += m.phase_count > 0;
      ph::GripperPath path;
      path.from = SimTK::Vec3(m.from.x, m.from.y, m.from.z);
      path.to = SimTK::Vec3(m.to.x, m.to.y, m.to.z);
      path.yaw_from = m.from.yaw;
      path.yaw_to = m.to.yaw;
      path.duration = m.seconds;
      path.ramp = m.ramp;
      path.phases = run->carry;
      path.phase_count = m.phase_count;
      for (const double t0 : {0.0, 1.4, 12.3}) {
        path.t0 = t0;
        for (int n = m.start; n < end; ++n) {
          const double t = t0 + (n - m.start) * bt::kTickSeconds;
          const ph::GripperPath::Reference r = path.at(t);
          if (t < path.end_time()) {
            const ph::MotionProgress mp =
                ph::motion_progress(t, t0, m.seconds, (path.to - path.from).norm(), m.ramp, run->carry, m.phase_count);
            const SimTK::Vec3 dp = path.to - path.from;
            for (int k = 0; k < 3; ++k) {
              EXPECT_EQ(r.p[k], path.from[k] + mp.s * dp[k]) << i << " " << n << " " << t0;
              EXPECT_EQ(r.v[k], mp.ds * dp[k]) << i << " " << n << " " << t0;
            }
          }
          const ph::HandPlace h = run->where(n, true);
          const double tolerance = t0 == 0.0 && t < path.end_time() ? 0.0 : 1e-12;
          EXPECT_NEAR(h.x, r.p[0], tolerance) << i << " " << n << " " << t0;
          EXPECT_NEAR(h.y, r.p[1], tolerance) << i << " " << n << " " << t0;
          EXPECT_NEAR(h.z, r.p[2], tolerance) << i << " " << n << " " << t0;
          EXPECT_NEAR(h.yaw, r.yaw, tolerance) << i << " " << n << " " << t0;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(carries, 1);  // the place's carry across: the approach profile
  EXPECT_GE(compared, 3 * 30);
}

// The approach is the scene's (physics.gripper approach_distance, approach_speed): a slower one
// over a longer distance is what the carry does.
TEST_F(SkillsTest, TheApproachSpeedAndDistanceAreTheScenes) {
  sim::physics::SceneConfig slow = tower->config;
  slow.gripper.approach_distance = 0.08;
  slow.gripper.approach_speed = 0.05;
  auto world = tower->world(&slow);
  const NearTarget near = carry_near_target(*tower, *world, 0.08);
  EXPECT_GE(near.moving_ticks, 6);
  EXPECT_LE(near.fastest, 0.05 + 2e-3);
}

// The approach profile: from rest to rest in its phases' time, the cruise before the approach,
// the last approach_distance at no more than the approach speed, and the velocity the
// derivative of the position throughout.
TEST(GripperPathTest, AnApproachCoversItsLastCentimetresAtTheApproachSpeed) {
  for (double distance : {0.03, 0.08, 0.3}) {
    sim::physics::GripperPath path;
    path.from = SimTK::Vec3(0.1, 0.0, 0.1);
    path.to = path.from + distance * SimTK::Vec3(0.6, 0.8, 0.0);
    path.t0 = 1.0;
    const double cruise_seconds = std::max(0.2, (distance - 0.06) / 0.25);
    path.phase_count = sim::physics::approach_profile(distance, cruise_seconds, 1.0 / 6.0, 0.06, 0.1, 0.1, path.phases);
    ASSERT_GT(path.phase_count, 0) << distance;
    path.duration = sim::physics::profile_seconds(path.phases, path.phase_count);
    const double end = path.t0 + path.duration;
    EXPECT_LT(path.at(1.0).v.norm(), 1e-12);
    EXPECT_NEAR((path.at(end - 1e-9).p - path.to).norm(), 0.0, 1e-8) << distance;
    EXPECT_LT(path.at(end - 1e-9).v.norm(), 1e-6) << distance;
    double fastest = 0.0, fastest_near = 0.0;
    for (int k = 1; k < 4000; ++k) {
      const double t = path.t0 + path.duration * k / 4000;
      const auto r = path.at(t);
      fastest = std::max(fastest, r.v.norm());
      if ((path.to - r.p).norm() < 0.06 - 1e-9) fastest_near = std::max(fastest_near, r.v.norm());
      const SimTK::Vec3 dp = (path.at(t + 1e-6).p - path.at(t - 1e-6).p) / 2e-6;
      EXPECT_NEAR((dp - r.v).norm(), 0.0, 1e-6) << distance << " " << t;
    }
    EXPECT_LE(fastest_near, 0.1 + 1e-9) << distance;
    EXPECT_LE(fastest, 1.2 * 0.25 + 1e-9) << distance;
  }
}

}  // namespace
}  // namespace btforge::testing
