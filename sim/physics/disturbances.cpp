// DisturbanceDraws (disturbances.hpp), and what the physics world does with a draw: schedules or
// makes a drop, knocks a placed brick back to its start, sets a skill's random failure.
#include "sim/physics/disturbances.hpp"

#include <algorithm>
#include <cmath>

#include <Simbody.h>

#include "sim/physics/physics_world_impl.hpp"

namespace btforge::sim::physics {

void DisturbanceDraws::reset(std::uint64_t seed) {
  rng_.seed(seed);
  drop_at_.reset();
}

void DisturbanceDraws::carry_started(double now, double seconds) {
  drop_at_.reset();
  if (probabilities.drop_probability <= 0.0) return;
  const double draw = uniform01();
  const double when = uniform01();
  if (draw < probabilities.drop_probability) drop_at_ = now + when * seconds;
}

bool DisturbanceDraws::knock() {
  if (probabilities.knock_probability <= 0.0) return false;
  return uniform01() < probabilities.knock_probability;
}

std::optional<double> DisturbanceDraws::action_failure() {
  if (probabilities.action_failure_probability <= 0.0) return std::nullopt;
  const double draw = uniform01();
  const double when = uniform01();
  if (draw < probabilities.action_failure_probability) return when;
  return std::nullopt;
}

void PhysicsWorld::Impl::carry_started(double seconds) { draws.carry_started(now(), seconds); }

void PhysicsWorld::Impl::placed(int brick) {
  if (!draws.knock()) return;
  const auto& start = scene.config().bricks[static_cast<std::size_t>(brick)];
  if (geometry_.footprint_occupied(snapshot(), start.x, start.y, brick)) return;  // nowhere to go
  if (geometry_.rests_on_top(snapshot(), brick) >= 0) return;
  SimTK::State s = editable();
  const auto& b = scene.brick(static_cast<std::size_t>(brick));
  b.unlock(s);
  scene.control().merges[static_cast<std::size_t>(brick)].below = -1;
  b.setQToFitTransform(s, scene.resting_on_table(brick, start.x, start.y, start.yaw));
  b.setUToFitVelocity(s, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  scene.system().realize(s, SimTK::Stage::Position);
  b.lock(s, SimTK::Motion::Position);
  ++stats.knocks;
  restart(s);
}

void PhysicsWorld::Impl::maybe_fail(Skill& skill) {
  const std::optional<double> when = draws.action_failure();
  if (!when) return;
  skill.fail_at(now() + *when * skill.nominal_seconds(*this));
  ++stats.random_failures;
}

void PhysicsWorld::Impl::drop_if_due() {
  if (!draws.drop_due(now())) return;
  if (const int held = scene.control().grasped; held >= 0) {
    ++stats.drops;
    dropped_at[static_cast<std::size_t>(held)] = brick_transform(static_cast<std::size_t>(held)).p();
  }
  release();
}

void PhysicsWorld::Impl::note_drop_rests() {
  for (std::size_t i = 0; i < dropped_at.size(); ++i) {
    if (!dropped_at[i] || (!asleep(i) && static_cast<int>(i) != scene.control().grasped)) continue;
    const SimTK::Vec3 d = brick_transform(i).p() - *dropped_at[i];
    stats.farthest_drop_rest = std::max(stats.farthest_drop_rest, std::hypot(d[0], d[1]));
    dropped_at[i].reset();
  }
}

}  // namespace btforge::sim::physics
