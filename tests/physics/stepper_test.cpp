// The physics world's stepper (btforge/sim/physics/stepper.hpp): CPodes integrates the awake bodies only,
// and a sleeping (locked) brick stays exactly where it was locked.
#include <gtest/gtest.h>

#include <Simbody.h>

#include "btforge/sim/physics/scene.hpp"
#include "btforge/sim/physics/stepper.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using StepperTest = Tower3PhysicsTest;

// The scene's start: every brick asleep on the table, the gripper at home.
TEST_F(StepperTest, OnlyTheGripperIsIntegratedWhileEveryBrickSleeps) {
  sim::physics::Scene scene(tower->config);
  auto stepper = sim::physics::make_stepper(scene.system(), tower->config.integrator);
  stepper->initialize(scene.initial_state());
  // Carriage (3 q, 3 u) and wrist (1 q, 1 u); a free brick would add 7 q and 6 u.
  EXPECT_EQ(stepper->variables(), 8u);
  ASSERT_TRUE(stepper->step_to(0.1, 1000));
  EXPECT_DOUBLE_EQ(stepper->state().getTime(), 0.1);
}

TEST_F(StepperTest, AnAwakeBrickFallsWhileASleepingOneStaysExactlyPut) {
  sim::physics::Scene scene(tower->config);
  SimTK::State s = scene.initial_state();
  const auto& red = scene.brick(0);
  const auto& green = scene.brick(1);
  red.unlock(s);
  scene.system().realize(s, SimTK::Stage::Position);
  // Red 5 mm above its rest: it falls onto the table and comes to rest there.
  SimTK::Transform X = red.getBodyTransform(s);
  X.updP()[2] += 0.005;
  red.setQToFitTransform(s, X);
  const SimTK::Vec7 green_q = green.getQ(s);
  auto stepper = sim::physics::make_stepper(scene.system(), tower->config.integrator);
  stepper->initialize(s);
  EXPECT_EQ(stepper->variables(), 8u + 13u);
  ASSERT_TRUE(stepper->step_to(0.5, 100000));
  const SimTK::State& after = stepper->state();
  EXPECT_NEAR(red.getBodyOriginLocation(after)[2], scene.table_z() + scene.brick_height(0) / 2, 2e-4);
  EXPECT_LT(red.getBodyOriginVelocity(after).norm(), 0.01);
  // Unit quaternion kept (renormalised after each step, as Simbody's integrators do).
  const SimTK::Vec7 q = red.getQ(after);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(green.getQ(after)[k], green_q[k]) << k;
}

TEST_F(StepperTest, TheStepLimitStopsShortAndSteppingGoesOnFromThere) {
  sim::physics::Scene scene(tower->config);
  SimTK::State s = scene.initial_state();
  scene.brick(0).unlock(s);
  scene.system().realize(s, SimTK::Stage::Position);
  SimTK::Transform X = scene.brick(0).getBodyTransform(s);
  X.updP()[2] += 0.005;
  scene.brick(0).setQToFitTransform(s, X);
  auto stepper = sim::physics::make_stepper(scene.system(), tower->config.integrator);
  stepper->initialize(s);
  EXPECT_FALSE(stepper->step_to(0.5, 3));
  EXPECT_EQ(stepper->steps(), 3u);
  EXPECT_LT(stepper->state().getTime(), 0.5);
  EXPECT_TRUE(stepper->step_to(0.5, 100000));
  EXPECT_DOUBLE_EQ(stepper->state().getTime(), 0.5);
}

}  // namespace
}  // namespace btforge::testing
