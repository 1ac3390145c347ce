// The gripper's motion profile (btforge/sim/gripper_motion.hpp motion_progress), the one both
// worlds move the hand by: its figures at chosen times of each kind of motion, on a clock that
// does not start at 0, as the physics world's motions do (GripperPath::at).
#include <gtest/gtest.h>

#include "btforge/sim/gripper_motion.hpp"

namespace btforge::testing {
namespace {

using sim::physics::motion_progress;
using sim::physics::MotionPhases;

constexpr double kT0 = 1.4;  // a motion's start in simulated time (0.1 + 0.1 + ... rounds)

// Minimum jerk: s = 10 tau^3 - 15 tau^4 + 6 tau^5, peak speed 1.875 times the average.
TEST(MotionProfileTest, AMinimumJerkMotionHasItsPolynomialsFigures) {
  const MotionPhases none{};
  const double duration = 0.8, length = 0.2;
  const auto at = [&](double tau) {
    return motion_progress(kT0 + tau * duration, kT0, duration, length, 0.0, none, 0);
  };
  EXPECT_EQ(at(0.0).s, 0.0);
  EXPECT_NEAR(at(0.25).s, 0.103515625, 1e-12);
  EXPECT_NEAR(at(0.5).s, 0.5, 1e-12);
  EXPECT_NEAR(at(0.5).ds * duration, 1.875, 1e-12);
  EXPECT_NEAR(at(0.5).dds, 0.0, 1e-9);
  EXPECT_NEAR(at(0.75).s, 1.0 - 0.103515625, 1e-12);
  EXPECT_EQ(at(1.0).s, 1.0);
  EXPECT_EQ(at(1.0).ds, 0.0);
}

// A cruise between ramps each a sixth of the duration: 1.2 times the average speed, a tenth of
// the way done when its ramp ends.
TEST(MotionProfileTest, ARampedCruiseHasItsFigures) {
  const MotionPhases none{};
  const double duration = 0.9, length = 0.3, ramp = 1.0 / 6.0;
  const auto at = [&](double tau) {
    return motion_progress(kT0 + tau * duration, kT0, duration, length, ramp, none, 0);
  };
  EXPECT_NEAR(at(ramp).s, 0.1, 1e-12);
  EXPECT_NEAR(at(ramp).ds * duration, 1.2, 1e-12);
  EXPECT_NEAR(at(0.5).s, 0.5, 1e-12);
  EXPECT_NEAR(at(0.5).ds * duration, 1.2, 1e-12);
  EXPECT_NEAR(at(1.0 - ramp).s, 0.9, 1e-12);
  EXPECT_NEAR(at(0.5 * ramp).s, 1.2 * ramp * 0.078125, 1e-12);  // the smoothstep's area over [0, 1/2]
}

// A carry of 0.3 m that cruises at 0.29 m/s and approaches its last 6 cm at 0.1 m/s: where each
// phase ends (metres from the start), and the speeds inside them.
TEST(MotionProfileTest, ACarryReachesEachPhasesEndWhereItsSpeedsPutIt) {
  MotionPhases phases;
  const int count = sim::physics::approach_profile(0.3, 0.96, 1.0 / 6.0, 0.06, 0.1, 0.1, phases);
  ASSERT_EQ(count, 5);
  const double length = 0.3;
  const double duration = sim::physics::profile_seconds(phases, count);
  EXPECT_NEAR(duration, 0.16 + 0.64 + 0.16 + 0.55 + 0.1, 1e-12);
  const auto at = [&](double seconds) {
    return motion_progress(kT0 + seconds, kT0, duration, length, 0.0, phases, count);
  };
  EXPECT_NEAR(at(0.16).s * length, 0.0232, 1e-12);        // ramp up to 0.29 m/s
  EXPECT_NEAR(at(0.48).ds * length, 0.29, 1e-12);         // the cruise
  EXPECT_NEAR(at(0.80).s * length, 0.2088, 1e-12);        // its end
  EXPECT_NEAR(at(0.96).s * length, 0.24, 1e-12);          // slowed: the approach begins 6 cm out
  EXPECT_NEAR(at(0.96 + 0.275).ds * length, 0.1, 1e-12);  // at the approach speed
  EXPECT_NEAR(at(0.96 + 0.275).s * length, 0.24 + 0.0275, 1e-12);
  EXPECT_NEAR(at(1.51).s * length, 0.295, 1e-12);  // the stop begins
  EXPECT_NEAR(at(1.56).ds * length, 0.05, 1e-12);  // half way through the stop
  EXPECT_EQ(at(duration).s, 1.0);
  // Before its start the motion has not begun.
  EXPECT_EQ(at(-0.05).s, 0.0);
  EXPECT_EQ(at(-0.05).ds, 0.0);
}

}  // namespace
}  // namespace btforge::testing
