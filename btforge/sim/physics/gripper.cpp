#include "btforge/sim/physics/gripper.hpp"

#include <algorithm>
#include <cmath>

namespace btforge::sim::physics {

using SimTK::SpatialVec;
using SimTK::Transform;
using SimTK::Vec3;

GripperPath::Reference GripperPath::at(double t) const {
  Reference r;
  if (duration <= 0.0 || t >= t0 + duration) {
    r.p = to;
    r.yaw = yaw_to;
    return r;
  }
  // The one profile both worlds evaluate (gripper_motion.hpp motion_progress).
  const MotionProgress m = motion_progress(t, t0, duration, (to - from).norm(), ramp, phases, phase_count);
  const double s = m.s, ds = m.ds, dds = m.dds;
  const Vec3 dp = to - from;
  const double dyaw = yaw_to - yaw_from;
  r.p = from + s * dp;
  r.v = ds * dp;
  r.a = dds * dp;
  r.yaw = yaw_from + s * dyaw;
  r.yaw_rate = ds * dyaw;
  r.yaw_acc = dds * dyaw;
  return r;
}

namespace {
// Fraction of the turn upright done at height z: a smoothstep, so the turn starts and ends at rest.
double upright_fraction(const GraspTilt& t, double z, double* rate_per_metre = nullptr) {
  const double span = t.to_z - t.from_z;
  const double u = span > 0.0 ? std::clamp((z - t.from_z) / span, 0.0, 1.0) : 1.0;
  if (rate_per_metre) *rate_per_metre = span > 0.0 && u > 0.0 && u < 1.0 ? 6.0 * u * (1.0 - u) / span : 0.0;
  return u * u * (3.0 - 2.0 * u);
}
}  // namespace

SimTK::Rotation GraspTilt::offset(double z) const {
  if (angle == 0.0) return SimTK::Rotation();
  return SimTK::Rotation((1.0 - upright_fraction(*this, z)) * angle, SimTK::UnitVec3(axis));
}

double GraspTilt::turn_rate(double z, double vz) const {
  if (angle == 0.0) return 0.0;
  double per_metre = 0.0;
  upright_fraction(*this, z, &per_metre);
  return -angle * per_metre * vz;
}

void GripperDrive::calcForce(const SimTK::State& state, SimTK::Vector_<SpatialVec>&, SimTK::Vector_<Vec3>&,
                             SimTK::Vector& mobility_forces) const {
  const GripperPath::Reference ref = control_->path.at(state.getTime());
  const double mass = gains_.mass + (control_->grasped >= 0 ? gains_.brick_masses[control_->grasped] : 0.0);
  const double kp = gains_.stiffness;
  const double kd = 2.0 * std::sqrt(kp * gains_.mass);
  const Vec3& q = carriage_.getQ(state);
  const Vec3& u = carriage_.getU(state);
  Vec3 f = mass * ref.a + kp * (ref.p - q) + kd * (ref.v - u);
  f[2] += mass * gains_.gravity;
  for (int i = 0; i < 3; ++i) carriage_.applyOneMobilityForce(state, i, f[i], mobility_forces);
  // Same bandwidth for the wrist: omega = sqrt(kp / M).
  const double omega2 = kp / gains_.mass;
  const double I = gains_.wrist_inertia;
  const double tau = I * ref.yaw_acc + I * omega2 * (ref.yaw - wrist_.getAngle(state)) +
                     2.0 * I * std::sqrt(omega2) * (ref.yaw_rate - wrist_.getRate(state));
  wrist_.applyOneMobilityForce(state, 0, tau, mobility_forces);
}

WeldGains WeldGains::for_brick(double stiffness, double damping_ratio, double mass, const Vec3& size) {
  WeldGains g;
  g.stiffness = stiffness;
  g.damping = 2.0 * damping_ratio * std::sqrt(stiffness * mass);
  // The rotational spring is the translational one acting at the brick's half-width.
  const double arm = 0.5 * std::max(size[0], size[1]);
  const double inertia = mass * (size[0] * size[0] + size[1] * size[1]) / 12.0;
  g.rot_stiffness = stiffness * arm * arm;
  g.rot_damping = 2.0 * damping_ratio * std::sqrt(g.rot_stiffness * inertia);
  return g;
}

namespace {

// Pulls body B towards the pose X_GA * X_AB held by body A, and pushes A back.
void weld(const SimTK::State& state, const SimTK::MobilizedBody& A, const Transform& X_AB,
          const SimTK::MobilizedBody& B, const WeldGains& g, SimTK::Vector_<SpatialVec>& body_forces) {
  const Transform& X_GA = A.getBodyTransform(state);
  const Transform& X_GB = B.getBodyTransform(state);
  const SpatialVec& V_GA = A.getBodyVelocity(state);
  const SpatialVec& V_GB = B.getBodyVelocity(state);
  const Transform X_target = X_GA * X_AB;
  const Vec3 p_target = X_target.p();
  const Vec3 v_target = V_GA[1] + SimTK::cross(V_GA[0], p_target - X_GA.p());
  const Vec3 force = g.stiffness * (p_target - X_GB.p()) + g.damping * (v_target - V_GB[1]);
  const SimTK::Rotation R_err = X_target.R() * ~X_GB.R();
  const SimTK::Vec4 aa = R_err.convertRotationToAngleAxis();
  const Vec3 rot_error = aa[0] * Vec3(aa[1], aa[2], aa[3]);
  const Vec3 torque = g.rot_stiffness * rot_error + g.rot_damping * (V_GA[0] - V_GB[0]);
  body_forces[B.getMobilizedBodyIndex()] += SpatialVec(torque, force);
  body_forces[A.getMobilizedBodyIndex()] += SpatialVec(-torque - SimTK::cross(X_GB.p() - X_GA.p(), force), -force);
}

}  // namespace

void Attachments::calcForce(const SimTK::State& state, SimTK::Vector_<SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                            SimTK::Vector&) const {
  const SceneControl& c = *control_;
  if (c.grasped >= 0) {
    const BrickIndex held = c.grasped;
    const double z = wrist_.getBodyOriginLocation(state)[2];
    weld(state, wrist_, Transform(c.grasp_tilt.offset(z), Vec3(0)), bricks_[held], grasp_[held], body_forces);
  }
  const auto bricks = static_cast<BrickIndex>(c.merges.size());
  for (BrickIndex i = 0; i < bricks; ++i) {
    const Merge& m = c.merges[i];
    if (m.below < 0) continue;
    const auto& below = bricks_[m.below];
    const auto& brick = bricks_[i];
    if (below.isLocked(state) && brick.isLocked(state)) continue;
    weld(state, below, m.X_below_brick, brick, merge_[i], body_forces);
  }
  if (c.pushed >= 0 && c.push_force > 0.0) {
    // A smooth ramp (cubic smoothstep): a step in force would ring the stiff contact.
    const double tau = c.push_ramp > 0.0 ? std::clamp((state.getTime() - c.push_start) / c.push_ramp, 0.0, 1.0) : 1.0;
    const double force = c.push_force * tau * tau * (3.0 - 2.0 * tau);
    const auto& brick = bricks_[c.pushed];
    body_forces[brick.getMobilizedBodyIndex()] += SpatialVec(Vec3(0), Vec3(0, 0, -force));
    body_forces[carriage_.getMobilizedBodyIndex()] += SpatialVec(Vec3(0), Vec3(0, 0, force));
  }
}

}  // namespace btforge::sim::physics
