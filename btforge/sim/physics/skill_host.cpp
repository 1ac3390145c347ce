// The physics world as the skills see it (skills.hpp SkillHost): poses read from the state, the
// gripper's minimum-jerk motions (gripper.hpp GripperPath), grasp, release, push and the merge of
// studs, each edit leaving the stepper to restart (integration.cpp). Called by the skills while
// the tick loop (physics_world.cpp) runs them; snapshot() and brick_transform() by every part.
#include <algorithm>
#include <cmath>

#include "btforge/sim/physics/physics_world_impl.hpp"

namespace btforge::sim::physics {

using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

constexpr double kRestSpeed = 0.01;       // m/s: the gripper is at rest when slower
constexpr double kWristTolerance = 0.01;  // rad

}  // namespace

// A brick's pose read from its generalized coordinates (a Free mobilizer on Ground: unit
// quaternion then position), valid at any stage, even after a failed step.
Transform PhysicsWorld::Impl::brick_transform(std::size_t i) const {
  const SimTK::Vec7& q = scene.brick(i).getQ(state());
  SimTK::Quaternion quat(SimTK::Vec4(q[0], q[1], q[2], q[3]), true);
  return Transform(SimTK::Rotation(quat), Vec3(q[4], q[5], q[6]));
}

PoseSnapshot PhysicsWorld::Impl::snapshot() const {
  PoseSnapshot s;
  const State& st = state();
  s.bricks.reserve(scene.brick_count());
  for (std::size_t i = 0; i < scene.brick_count(); ++i) s.bricks.push_back(brick_transform(i));
  s.grasp_point = scene.carriage().getQ(st);  // the wrist turns about the carriage origin
  s.grasped = scene.control().grasped;
  s.merges = scene.control().merges;
  return s;
}

double PhysicsWorld::Impl::wrist_yaw_reference() const { return scene.control().path.at(now()).yaw; }

bool PhysicsWorld::Impl::carries_across(const Vec3& from, const Vec3& to) const {
  const double carry_z = scene.table_z() + scene.config().gripper.carry_height;
  const double tol = scene.config().tolerances.z;
  return scene.control().grasped >= 0 && std::abs(from[2] - carry_z) <= tol && std::abs(to[2] - carry_z) <= tol;
}

int PhysicsWorld::Impl::carry_phases(const Vec3& from, const Vec3& to, double turn, MotionPhases& phases) const {
  if (!carries_across(from, to)) return 0;
  return carry_profile(scene.config().gripper, (to - from).norm(), turn, phases);
}

double PhysicsWorld::Impl::motion_duration(const Vec3& from, const Vec3& to, double turn) const {
  return motion_seconds(scene.config().gripper, (to - from).norm(), turn, carries_across(from, to));
}

double PhysicsWorld::Impl::move_to(const Vec3& target, double yaw) {
  GripperPath& path = scene.control().path;
  // A new minimum-jerk motion from a reference at rest continues it smoothly (position,
  // velocity and acceleration): no integrator restart needed. From a moving reference the
  // velocity jumps, and the stepper must start over.
  if (now() < path.end_time() - 1e-9) dirty = true;
  const GripperPath::Reference ref = path.at(now());
  path.from = ref.p;
  path.yaw_from = ref.yaw;
  path.to = target;
  path.yaw_to = yaw;
  path.t0 = now();
  path.duration = motion_duration(path.from, target, yaw - ref.yaw);
  // A brick carried across at carry height cruises instead of peaking at 1.875 times the average
  // speed, and approaches its target slowly: let go, it keeps the hand's velocity (gripper.hpp
  // GripperPath, approach_profile).
  path.phase_count = carry_phases(path.from, target, yaw - ref.yaw, path.phases);
  path.ramp = path.phase_count == 0 && carries_across(path.from, target) ? kCarryRamp : 0.0;
  return path.duration;
}

Vec3 PhysicsWorld::Impl::reference_end() const { return scene.control().path.to; }

bool PhysicsWorld::Impl::motion_done() const {
  const GripperPath& path = scene.control().path;
  if (now() < path.end_time() - 1e-9) return false;
  const State& st = state();
  const Vec3 p = scene.carriage().getQ(st);
  const Vec3 v = scene.carriage().getU(st);
  return (p - path.to).norm() <= scene.config().tolerances.reach && v.norm() <= kRestSpeed &&
         std::abs(scene.wrist().getAngle(st) - path.yaw_to) <= kWristTolerance;
}

void PhysicsWorld::Impl::stop() {
  GripperPath& path = scene.control().path;
  if (now() >= path.end_time() - 1e-9 && scene.control().pushed < 0) return;  // already at rest
  const GripperPath::Reference ref = path.at(now());
  path.from = path.to = ref.p;
  path.yaw_from = path.yaw_to = ref.yaw;
  path.t0 = now();
  path.duration = 0.0;
  scene.control().pushed = -1;
  scene.control().push_force = 0.0;
  dirty = true;
}

void PhysicsWorld::Impl::grasp(int brick) {
  SceneControl& c = scene.control();
  c.merges[brick].below = -1;  // picking a brick pulls its studs apart
  c.grasped = brick;
  // A brick grasped tilted is held as it lay and turned upright in the middle of the lift
  // (gripper.hpp GraspTilt): snapping it upright at once flings it or drives it into the table.
  c.grasp_tilt = GraspTilt{};
  const Transform X = brick_transform(bt::to_index(brick));
  if (Geometry::tilt_of(X.R()) > scene.config().tolerances.tilt) {
    const SimTK::Rotation R_wrist(scene.wrist().getAngle(state()), SimTK::ZAxis);
    const SimTK::Vec4 aa = (~R_wrist * X.R()).convertRotationToAngleAxis();
    const double z0 = scene.carriage().getQ(state())[2];
    const double carry = scene.table_z() + scene.config().gripper.carry_height;
    c.grasp_tilt.angle = aa[0];
    c.grasp_tilt.axis = Vec3(aa[1], aa[2], aa[3]);
    c.grasp_tilt.from_z = z0 + 0.3 * (carry - z0);
    c.grasp_tilt.to_z = z0 + 0.8 * (carry - z0);
  }
  wake(brick, false);
  dirty = true;
}

// A brick turned upright in the lift stays upright when the hand goes down again (GraspTilt
// turns by height): once the lift has passed to_z the turn is over. The offset is the identity
// there, so the forces do not change.
void PhysicsWorld::Impl::upright_done() {
  GraspTilt& tilt = scene.control().grasp_tilt;
  if (tilt.angle != 0.0 && scene.carriage().getQ(state())[2] >= tilt.to_z) tilt = GraspTilt{};
}

void PhysicsWorld::Impl::release() {
  scene.control().grasped = -1;
  scene.control().grasp_tilt = GraspTilt{};
  draws.cancel_drop();
  dirty = true;
}

void PhysicsWorld::Impl::push(int brick, double force) {
  scene.control().pushed = force > 0.0 ? brick : -1;
  scene.control().push_force = force;
  scene.control().push_start = now();
  if (force > 0.0) wake(brick, false);
  dirty = true;
}

void PhysicsWorld::Impl::merge(int brick, int below) {
  State s = editable();
  scene.system().realize(s, SimTK::Stage::Velocity);
  const auto& b = scene.brick(bt::to_index(brick));
  const auto& under = scene.brick(bt::to_index(below));
  const Transform X_under = under.getBodyTransform(s);
  const Transform X_brick = b.getBodyTransform(s);
  const double relative = std::remainder(Geometry::yaw_of(X_brick.R()) - Geometry::yaw_of(X_under.R()), SimTK::Pi / 2);
  const double quarter_turns =
      std::round((Geometry::yaw_of(X_brick.R()) - Geometry::yaw_of(X_under.R()) - relative) / (SimTK::Pi / 2));
  const Transform X_rel(SimTK::Rotation(quarter_turns * SimTK::Pi / 2, SimTK::ZAxis),
                        Vec3(0, 0, 0.5 * (scene.brick_height(below) + scene.brick_height(brick))));
  const SimTK::SpatialVec V_under = under.getBodyVelocity(s);
  // Read first, then write: after setQ the velocity cache of `s` is stale (docs/ARCHITECTURE.md, "Simbody facts").
  b.setQToFitTransform(s, X_under * X_rel);
  b.setUToFitVelocity(s, SimTK::SpatialVec(V_under[0], V_under[1]));
  scene.control().merges[brick] = Merge{below, X_rel};
  // Studs merged onto a resting brick: the two are one rigid body at rest, so the upper one
  // sleeps at once (it wakes with the lower one).
  if (under.isLocked(s)) {
    scene.system().realize(s, SimTK::Stage::Position);
    b.lock(s, SimTK::Motion::Position);
  }
  restart(s);
}

void PhysicsWorld::Impl::freeze_conditions(bool on) {
  if (on)
    frozen = snapshot();
  else
    frozen.reset();
}

}  // namespace btforge::sim::physics
