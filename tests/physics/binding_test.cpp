// The binding of tower3's symbols to its scene (btforge/sim/physics/binding.hpp) and the goal poses its
// goal's on() literals imply (btforge/sim/physics/goal_poses.hpp), without a Simbody world.
#include <gtest/gtest.h>

#include "btforge/sim/physics/binding.hpp"
#include "btforge/sim/physics/goal_poses.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using sim::physics::GeometricTest;
using sim::physics::PlaceKind;
using sim::physics::SkillKind;

struct BindingTest : Tower3PhysicsTest {
  sim::physics::Bindings b = sim::physics::bind(tower->grounded, tower->config);
  const sim::physics::BoundLiteral& literal(const std::string& name) const { return b.literals[tower->literal(name)]; }
  const sim::physics::BoundAction& action(const std::string& name) const { return b.actions[tower->action(name)]; }
  int red = tower->brick("red"), green = tower->brick("green"), blue = tower->brick("blue");
};

TEST_F(BindingTest, EveryGroundSymbolIsBound) {
  EXPECT_EQ(b.literals.size(), tower->grounded.literals.size());
  EXPECT_EQ(b.actions.size(), tower->grounded.actions.size());
}

TEST_F(BindingTest, OnNamesTheBrickAndItsSupport) {
  const auto& on_brick = literal("on(green,red)");
  EXPECT_EQ(on_brick.test, GeometricTest::On);
  EXPECT_EQ(on_brick.brick, green);
  EXPECT_EQ(on_brick.other_brick, red);
  EXPECT_EQ(on_brick.place, nullptr);
  EXPECT_FALSE(on_brick.negated);

  const auto& on_spot = literal("on(red,target)");
  EXPECT_EQ(on_spot.brick, red);
  EXPECT_EQ(on_spot.other_brick, -1);
  ASSERT_NE(on_spot.place, nullptr);
  EXPECT_EQ(on_spot.place->kind, PlaceKind::Spot);
  ASSERT_NE(literal("on(blue,table)").place, nullptr);
  EXPECT_EQ(literal("on(blue,table)").place->kind, PlaceKind::Table);
}

TEST_F(BindingTest, ClearNamesTheSupportItTests) {
  const auto& clear_brick = literal("clear(red)");
  EXPECT_EQ(clear_brick.test, GeometricTest::Clear);
  EXPECT_EQ(clear_brick.brick, -1);
  EXPECT_EQ(clear_brick.other_brick, red);
  const auto& clear_spot = literal("clear(target)");
  EXPECT_EQ(clear_spot.other_brick, -1);
  ASSERT_NE(clear_spot.place, nullptr);
  EXPECT_EQ(clear_spot.place->kind, PlaceKind::Spot);
  EXPECT_EQ(literal("hand_empty").test, GeometricTest::HandEmpty);
  EXPECT_EQ(literal("holding(blue)").test, GeometricTest::Holding);
  EXPECT_EQ(literal("holding(blue)").brick, blue);
  EXPECT_EQ(literal("pressed(green)").test, GeometricTest::Pressed);
}

TEST_F(BindingTest, ActionsNameTheSkillTheBrickAndTheTarget) {
  const auto& pick = action("pick(red,table)");
  EXPECT_EQ(pick.skill, SkillKind::Pick);
  EXPECT_EQ(pick.brick, red);
  EXPECT_EQ(pick.support_brick, -1);
  EXPECT_EQ(pick.place, nullptr);  // tower3's pick binds no support (no onto:)
  const auto& put_back = action("place_on_table(red,table)");
  EXPECT_EQ(put_back.support_brick, -1);
  ASSERT_NE(put_back.place, nullptr);
  EXPECT_EQ(put_back.place->kind, PlaceKind::Table);
  const auto& place = action("place(blue,green)");
  EXPECT_EQ(place.skill, SkillKind::Place);
  EXPECT_EQ(place.brick, blue);
  EXPECT_EQ(place.support_brick, green);
  EXPECT_EQ(place.place, nullptr);
  const auto& press = action("press(green,red)");
  EXPECT_EQ(press.skill, SkillKind::Press);
  EXPECT_EQ(press.brick, green);
  EXPECT_EQ(press.support_brick, red);
}

TEST_F(BindingTest, TheGoalStacksTheTowerOnTheTargetSpot) {
  const double h = tower->config.brick_height(red);
  std::vector<SimTK::Vec3> positions(3, SimTK::Vec3(0.3, 0.3, 0.01));
  auto position = [&](int brick) -> SimTK::Vec3& { return positions[bt::to_index(brick)]; };
  const auto goal = sim::physics::goal_positions(b.literals, tower->grounded.goal, tower->config, positions);
  ASSERT_EQ(goal.size(), 3u);
  for (int brick : {red, green, blue}) ASSERT_TRUE(goal[brick]) << brick;
  auto at = [&](int brick) { return *goal[brick]; };
  const double z0 = tower->config.table_height + h / 2;
  EXPECT_NEAR((at(red) - SimTK::Vec3(0, 0, z0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((at(green) - SimTK::Vec3(0, 0, z0 + h)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((at(blue) - SimTK::Vec3(0, 0, z0 + 2 * h)).norm(), 0.0, 1e-12);

  // At the goal but blue 2 mm off in x and red 1 mm low: 3 mm of error.
  for (int brick : {red, green, blue}) position(brick) = at(brick);
  position(blue)[0] += 0.002;
  position(red)[2] -= 0.001;
  EXPECT_NEAR(sim::physics::goal_error_mm(b.literals, tower->grounded.goal, tower->config, positions), 3.0, 1e-9);
}

TEST_F(BindingTest, ASupportWithoutAGoalPoseCountsWhereItIs) {
  const double h = tower->config.brick_height(red);
  std::vector<SimTK::Vec3> at(3);
  at[bt::to_index(red)] = SimTK::Vec3(0.1, 0.2, 0.05);
  const std::vector<model::LiteralId> goal_literals = {tower->literal("on(green,red)")};
  const auto goal = sim::physics::goal_positions(b.literals, goal_literals, tower->config, at);
  EXPECT_FALSE(goal[red]);
  EXPECT_FALSE(goal[blue]);
  ASSERT_TRUE(goal[green]);
  EXPECT_NEAR((*goal[green] - SimTK::Vec3(0.1, 0.2, 0.05 + h)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace btforge::testing
