// The kinematic fast-forward. While every brick sleeps, or only the held brick is awake and
// stays clear of everything, nothing needs integrating: the gripper's PD + feed-forward tracks
// its minimum-jerk reference exactly from zero error, and the held brick sits at the grasp point
// (the soft weld's sag under a 6 g brick is 2 um). The stepper runs only while something
// touches, falls, settles or is pushed: this is what makes episodes cheap. The tick loop
// (physics_world.cpp) asks kinematic_eligible() for each interval and then either moves the
// bodies here or integrates (integration.cpp).
#include <cmath>

#include "btforge/sim/physics/physics_world_impl.hpp"

namespace btforge::sim::physics {

using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

// The held brick moves kinematically while it does not touch anything: down to contact
// (1 um of overlap allowed, the sink of a resting brick; it costs a 0.1 N push at most when
// the stepper takes over). The stepper takes over once it touches or is let go.
constexpr double kClearance = -1e-6;

}  // namespace

// World-axis bounding box half extents of a brick.
Vec3 PhysicsWorld::Impl::box_half_extents(int brick, const SimTK::Rotation& R) const {
  const Vec3 h = scene.half_size(brick);
  Vec3 e(0);
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 3; ++k) e[a] += std::abs(R.col(k)[a]) * h[k];
  return e;
}

// The held brick at the grasp point of reference `r`, clear of the table and other bricks.
bool PhysicsWorld::Impl::carried_clear(const GripperPath::Reference& r) const {
  const int held = scene.control().grasped;
  const SimTK::Rotation R = SimTK::Rotation(r.yaw, SimTK::ZAxis) * scene.control().grasp_tilt.offset(r.p[2]);
  const Vec3 e = box_half_extents(held, R);
  if (r.p[2] - e[2] < scene.table_z() + kClearance) return false;
  for (std::size_t i = 0; i < scene.brick_count(); ++i) {
    if (static_cast<int>(i) == held) continue;
    const Transform X = brick_transform(i);
    const Vec3 ei = box_half_extents(static_cast<int>(i), X.R());
    bool separated = false;
    for (int a = 0; a < 3; ++a) separated = separated || std::abs(X.p()[a] - r.p[a]) - (e[a] + ei[a]) > kClearance;
    if (!separated) return false;
  }
  return true;
}

bool PhysicsWorld::Impl::kinematic_eligible(double until) const {
  const SceneControl& c = scene.control();
  if (c.pushed >= 0) return false;
  for (std::size_t i = 0; i < scene.brick_count(); ++i)
    if (static_cast<int>(i) != c.grasped && !asleep(i)) return false;
  if (c.grasped < 0) return true;
  if (asleep(bt::to_index(c.grasped))) return false;
  // The whole interval of the held brick's path must be clear (sampled finely enough for
  // the gripper's speed: 5 mm apart at 0.25 m/s average).
  const double t0 = now();
  const int samples = 1 + static_cast<int>(std::ceil((until - t0) / 0.01));
  for (int k = 0; k <= samples; ++k)
    if (!carried_clear(c.path.at(t0 + (until - t0) * k / samples))) return false;
  return true;
}

void PhysicsWorld::Impl::kinematic_advance(double until) {
  if (!kinematic) {
    kinematic_state = state();
    kinematic = true;
  }
  State& s = kinematic_state;
  const SceneControl& c = scene.control();
  const GripperPath::Reference r = c.path.at(until);
  s.setTime(until);
  scene.carriage().setQ(s, r.p);
  scene.carriage().setU(s, r.v);
  scene.wrist().setQ(s, r.yaw);
  scene.wrist().setU(s, r.yaw_rate);
  if (c.grasped >= 0) {
    const auto& b = scene.brick(bt::to_index(c.grasped));
    const SimTK::Rotation R_wrist(r.yaw, SimTK::ZAxis);
    const GraspTilt& tilt = c.grasp_tilt;
    const Vec3 w = Vec3(0, 0, r.yaw_rate) + R_wrist * (tilt.axis * tilt.turn_rate(r.p[2], r.v[2]));
    b.setQToFitTransform(s, Transform(R_wrist * tilt.offset(r.p[2]), r.p));
    b.setUToFitVelocity(s, SimTK::SpatialVec(w, r.v));
  }
  scene.system().realize(s, SimTK::Stage::Velocity);
  ++stats.kinematic_ticks;
}

}  // namespace btforge::sim::physics
