#pragma once
// When an awake brick may go to sleep (be locked, so the stepper no longer integrates it,
// stepper.hpp): still at kSleepTicks tick ends in a row (slower than physics.integrator.sleep_speed,
// turning slower than kSleepSpin, moved less than kSleepDrift since the last tick end) and neither
// held nor pushed. The physics world (sleeping.cpp) observes every awake brick at each tick's end
// and starts a brick's count over when it wakes or is moved.
#include <cstddef>
#include <vector>

#include <Simbody.h>

namespace btforge::sim::physics {

class StillnessTracker {
 public:
  static constexpr double kSleepSpin = 0.2;    // rad/s
  static constexpr double kSleepDrift = 1e-4;  // m moved in a tick by a brick that goes to sleep
  static constexpr int kSleepTicks = 1;        // still at this many tick ends in a row

  // A new episode of `bricks` bricks, none still yet (the last positions are the origin).
  void reset(std::size_t bricks) {
    ticks_.assign(bricks, 0);
    last_.assign(bricks, SimTK::Vec3(0));
  }
  // Brick `i` at this tick's end (origin position, speed, spin); `busy`: held or pushed. True
  // when it may sleep now.
  bool observe(std::size_t i, const SimTK::Vec3& position, double speed, double spin, bool busy, double sleep_speed) {
    const bool still = speed < sleep_speed && spin < kSleepSpin && (position - last_[i]).norm() < kSleepDrift;
    last_[i] = position;
    ticks_[i] = !busy && still ? ticks_[i] + 1 : 0;
    return ticks_[i] >= kSleepTicks;
  }
  // Brick `i` was woken or moved: its stillness counts from the next tick end on.
  void restart(std::size_t i) { ticks_[i] = 0; }

 private:
  std::vector<int> ticks_;         // tick ends in a row each brick was still
  std::vector<SimTK::Vec3> last_;  // each brick's position at the last tick end it was observed
};

}  // namespace btforge::sim::physics
