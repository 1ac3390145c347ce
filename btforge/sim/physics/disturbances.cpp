// DisturbanceDraws (disturbances.hpp), and what the physics world does with a draw: schedules or
// makes a drop, knocks a placed brick back to its start, sets a skill's random failure.
#include "btforge/sim/physics/disturbances.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Simbody.h>

#include "btforge/sim/physics/physics_world_impl.hpp"
#include "btforge/sim/seed.hpp"

namespace btforge::sim::physics {

using SimTK::Transform;
using SimTK::Vec3;

void DisturbanceDraws::reset(std::uint64_t seed) {
  rng_.seed(seed);
  seed_ = seed;
  starts_ = 0;
  drop_at_.reset();
}

void DisturbanceDraws::carry_started(double now, double seconds) {
  drop_at_.reset();
  if (probabilities.drop_probability <= 0.0) return;
  const double draw = uniform01();
  const double when = uniform01();
  // A carry with no room for a drop (place's transit that starts within the approach zone, see
  // btforge/sim/physics/skills.cpp) draws all the same, so the later draws do not depend on it.
  if (draw < probabilities.drop_probability && seconds > 0.0) drop_at_ = now + when * seconds;
}

bool DisturbanceDraws::knock() {
  if (probabilities.knock_probability <= 0.0) return false;
  return uniform01() < probabilities.knock_probability;
}

std::optional<double> DisturbanceDraws::action_failure() {
  const ActionFailureDraw d = action_failure_draw(seed_, starts_++, probabilities.action_failure_probability);
  if (!d.fails) return std::nullopt;
  return d.when;
}

void PhysicsWorld::Impl::carry_started(double seconds) { draws.carry_started(now(), seconds); }

void PhysicsWorld::Impl::placed(int brick) {
  if (!draws.knock()) return;
  const auto& start = scene.config().brick(brick);
  if (geometry_.footprint_occupied(snapshot(), start.x, start.y, brick)) return;  // nowhere to go
  if (geometry_.rests_on_top(snapshot(), brick) >= 0) return;
  SimTK::State s = editable();
  const auto& b = scene.brick(bt::to_index(brick));
  b.unlock(s);
  scene.control().merges[brick].below = -1;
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
  // Within the skill's nominal time to its effect; Skill::fails_before_effect makes it come at
  // the effect at the latest when the skill gets there sooner.
  skill.fail_at(now() + *when * skill.nominal_seconds_to_effect(*this));
  ++stats.random_failures;
}

void PhysicsWorld::Impl::drop_if_due() {
  if (!draws.drop_due(now())) return;
  if (const int held = scene.control().grasped; held >= 0) {
    ++stats.drops;
    const std::size_t i = bt::to_index(held);
    dropped[i] = DroppedBrick{brick_transform(i).p(), now(), scene.brick(i).getBodyOriginVelocity(state()), {}};
  }
  release();
}

void PhysicsWorld::Impl::note_drop_landings() {
  constexpr double kLeftFreeFall = 0.05;  // m/s off the free-fall velocity
  constexpr double kStruckTable = 3e-3;   // m: a lowest point this near the table struck it
  for (std::size_t i = 0; i < dropped.size(); ++i) {
    if (!dropped[i] || dropped[i]->landed || !free_awake(i)) continue;
    const DroppedBrick& d = *dropped[i];
    const Vec3 falling = d.velocity + Vec3(0, 0, -9.81 * (now() - d.time));
    if ((scene.brick(i).getBodyOriginVelocity(state()) - falling).norm() <= kLeftFreeFall) continue;
    const Transform X = brick_transform(i);
    dropped[i]->landed = X.p();
    // The table when its lowest point is there, else the nearest brick.
    if (X.p()[2] - box_half_extents(static_cast<int>(i), X.R())[2] <= scene.table_z() + kStruckTable) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < scene.brick_count(); ++j) {
      const double apart = (brick_transform(j).p() - X.p()).norm();
      if (j != i && apart < nearest) {
        nearest = apart;
        dropped[i]->struck = static_cast<int>(j);
      }
    }
  }
}

void PhysicsWorld::Impl::note_drop_rests() {
  for (std::size_t i = 0; i < dropped.size(); ++i) {
    if (!dropped[i] || (!asleep(i) && static_cast<int>(i) != scene.control().grasped)) continue;
    const Vec3 p = brick_transform(i).p();
    const Vec3 d = p - dropped[i]->released;
    const Vec3 l = p - dropped[i]->landed.value_or(dropped[i]->released);
    const DroppedBrick& drop = *dropped[i];
    if (std::hypot(d[0], d[1]) > stats.farthest_drop_rest) {
      const Vec3 flight = drop.landed.value_or(p) - drop.released;
      stats.farthest_drop_rest = std::hypot(d[0], d[1]);
      stats.farthest_drop_flight = std::hypot(flight[0], flight[1]);
      stats.farthest_drop_speed = std::hypot(drop.velocity[0], drop.velocity[1]);
      stats.farthest_drop_height = drop.released[2] - scene.table_z();
      stats.farthest_drop_brick = scene.config().bricks[i].name;
      stats.farthest_drop_struck = drop.struck < 0 ? "the table" : scene.config().brick(drop.struck).name;
      stats.farthest_drop_strike_height = drop.landed.value_or(p)[2] - scene.table_z();
    }
    stats.farthest_landing_rest = std::max(stats.farthest_landing_rest, std::hypot(l[0], l[1]));
    dropped[i].reset();
  }
}

}  // namespace btforge::sim::physics
