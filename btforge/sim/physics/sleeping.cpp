// Sleeping bricks: a brick that kept still (sleeping.hpp StillnessTracker) is locked in place
// (stepper.hpp integrates only the unlocked bodies) and woken when something may move it:
// grasped, pushed, merged with, or near a brick moving fast. Also the queries on the awake ones
// (settling, fast, their speed). Called by the tick loop (physics_world.cpp), the skill host
// (skill_host.cpp) and the integration (integration.cpp).
#include <algorithm>

#include "btforge/sim/physics/physics_world_impl.hpp"
#include "btforge/sim/physics/sleeping.hpp"

namespace btforge::sim::physics {

using SimTK::State;
using SimTK::Vec3;

namespace {

constexpr double kSettledSpeed = 0.01;  // m/s: a free brick slower than this has settled
constexpr double kSettledSpin = 0.5;    // rad/s
// m: a fast brick whose lowest point is no lower than this below a sleeping brick's top can
// touch it only on its top face (a resting brick sinks microns; a tumbling one's corner dips)
constexpr double kTopContact = 1e-3;

}  // namespace

bool PhysicsWorld::Impl::asleep(std::size_t i) const { return scene.brick(i).isLocked(state()); }

// Awake and not in the hand: moved by gravity and contact alone.
bool PhysicsWorld::Impl::free_awake(std::size_t i) const {
  return !asleep(i) && static_cast<int>(i) != scene.control().grasped;
}

// Unlocks a brick (and, when `touching`, every sleeping brick in contact with it, transitively,
// and its merge partners always).
void PhysicsWorld::Impl::wake(int brick, bool touching) {
  std::vector<int> stack{brick};
  State s = editable();
  bool changed = false;
  const double reach = 2.0 * scene.largest_half_diagonal() + 1e-3;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const auto& b = scene.brick(bt::to_index(i));
    if (!b.isLocked(s)) {
      if (i != brick) continue;
    } else {
      b.unlock(s);
      changed = true;
    }
    stillness.restart(bt::to_index(i));
    const auto& merges = scene.control().merges;
    for (BrickIndex j = 0; j < static_cast<BrickIndex>(scene.brick_count()); ++j) {
      const auto& other = scene.brick(bt::to_index(j));
      if (j == i || !other.isLocked(s)) continue;
      const bool merged = merges[j].below == i || merges[i].below == j;
      const bool near =
          touching && (other.getBodyOriginLocation(state()) - b.getBodyOriginLocation(state())).norm() < reach;
      if (merged || near) stack.push_back(j);
    }
  }
  if (changed) restart(s);
}

// Wakes sleeping bricks a fast free brick may hit before the next check, except those it can
// only strike on their top face from above: a sleeping brick rests on its support, which takes
// such a blow, so it stays locked (an obstacle that does not give) and the stack under it stays
// asleep. Woken, a merged tower's bricks all wake with it and CPodes' Jacobian grows by 13
// variables a brick: a drop onto a 4-brick tower cost 11,000 realizations in its tick. A brick
// that tumbles off the top comes down beside the stack, and the next check wakes what it may hit.
void PhysicsWorld::Impl::wake_near_fast_bricks(double horizon) {
  const State& st = state();
  const double reach = 2.0 * scene.largest_half_diagonal() + 5e-3;
  for (std::size_t j = 0; j < scene.brick_count(); ++j) {
    if (!free_awake(j)) continue;
    const double speed = scene.brick(j).getBodyOriginVelocity(st).norm();
    if (speed <= scene.config().integrator.fast_speed) continue;
    const Vec3 pj = scene.brick(j).getBodyOriginLocation(st);
    const double bottom_j = pj[2] - box_half_extents(static_cast<int>(j), scene.brick(j).getBodyRotation(st))[2];
    for (std::size_t i = 0; i < scene.brick_count(); ++i) {
      if (!asleep(i)) continue;
      const Vec3 pi = scene.brick(i).getBodyOriginLocation(st);
      const double d = (pi - pj).norm();
      if (d >= reach + speed * horizon) continue;
      const double top_i = pi[2] + box_half_extents(static_cast<int>(i), scene.brick(i).getBodyRotation(st))[2];
      if (bottom_j > top_i - kTopContact) continue;
      wake(static_cast<int>(i), true);
    }
  }
}

bool PhysicsWorld::Impl::any_fast_free_brick() const {
  const State& st = state();
  for (std::size_t j = 0; j < scene.brick_count(); ++j) {
    if (!free_awake(j)) continue;
    if (scene.brick(j).getBodyOriginVelocity(st).norm() > scene.config().integrator.fast_speed) return true;
  }
  return false;
}

void PhysicsWorld::Impl::put_still_bricks_to_sleep() {
  const State& st = state();
  std::vector<int> sleepers;
  for (std::size_t i = 0; i < scene.brick_count(); ++i) {
    const auto& b = scene.brick(i);
    if (b.isLocked(st)) continue;
    const bool busy = static_cast<int>(i) == scene.control().grasped || static_cast<int>(i) == scene.control().pushed;
    if (stillness.observe(i, b.getBodyOriginLocation(st), b.getBodyOriginVelocity(st).norm(),
                          b.getBodyAngularVelocity(st).norm(), busy, scene.config().integrator.sleep_speed))
      sleepers.push_back(static_cast<int>(i));
  }
  if (sleepers.empty()) return;
  State s = editable();
  for (int i : sleepers) scene.brick(bt::to_index(i)).lock(s, SimTK::Motion::Position);
  restart(s);
}

bool PhysicsWorld::Impl::settling() const {
  const State& st = state();
  for (std::size_t j = 0; j < scene.brick_count(); ++j) {
    if (!free_awake(j)) continue;
    if (scene.brick(j).getBodyOriginVelocity(st).norm() > kSettledSpeed ||
        scene.brick(j).getBodyAngularVelocity(st).norm() > kSettledSpin)
      return true;
  }
  return false;
}

}  // namespace btforge::sim::physics
