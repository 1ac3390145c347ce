// When an awake brick may go to sleep (btforge/sim/physics/sleeping.hpp), from the speeds and positions
// the world observes at tick ends.
#include <gtest/gtest.h>

#include "btforge/sim/physics/sleeping.hpp"

namespace btforge::testing {
namespace {

using sim::physics::StillnessTracker;

constexpr double kSleepSpeed = 2e-3;  // physics.integrator.sleep_speed's default
const SimTK::Vec3 kAt(0.1, 0.0, 0.0096);

TEST(StillnessTrackerTest, ABrickAtRestWhereItWasLastTickMaySleep) {
  StillnessTracker t;
  t.reset(2);
  // Its first tick end is compared with the origin: it has moved.
  EXPECT_FALSE(t.observe(0, kAt, 0.0, 0.0, false, kSleepSpeed));
  EXPECT_TRUE(t.observe(0, kAt + SimTK::Vec3(5e-5, 0, 0), 0.0, 0.0, false, kSleepSpeed));
  // The other brick has its own history.
  EXPECT_FALSE(t.observe(1, kAt, 0.0, 0.0, false, kSleepSpeed));
}

TEST(StillnessTrackerTest, MovingTurningDriftingOrBusyBricksStayAwake) {
  StillnessTracker t;
  t.reset(1);
  t.observe(0, kAt, 0.0, 0.0, false, kSleepSpeed);
  EXPECT_FALSE(t.observe(0, kAt, kSleepSpeed, 0.0, false, kSleepSpeed));                    // as fast as the limit
  EXPECT_FALSE(t.observe(0, kAt, 0.0, StillnessTracker::kSleepSpin, false, kSleepSpeed));   // turning
  EXPECT_FALSE(t.observe(0, kAt + SimTK::Vec3(0, 0, 2e-4), 0.0, 0.0, false, kSleepSpeed));  // slid 0.2 mm
  EXPECT_FALSE(t.observe(0, kAt + SimTK::Vec3(0, 0, 2e-4), 0.0, 0.0, true, kSleepSpeed));   // held or pushed
  EXPECT_TRUE(t.observe(0, kAt + SimTK::Vec3(0, 0, 2e-4), 0.0, 0.0, false, kSleepSpeed));   // let go, still
}

TEST(StillnessTrackerTest, ANewEpisodeForgetsWhereBricksWere) {
  StillnessTracker t;
  t.reset(1);
  t.observe(0, kAt, 0.0, 0.0, false, kSleepSpeed);
  t.reset(1);
  EXPECT_FALSE(t.observe(0, kAt, 0.0, 0.0, false, kSleepSpeed));
}

}  // namespace
}  // namespace btforge::testing
