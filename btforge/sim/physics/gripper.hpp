#pragma once
// The two-finger gripper and what it does to bricks, as Simbody forces:
// - the gripper is a carriage (MobilizedBody::Translation) carrying a wrist (MobilizedBody::Pin,
//   yaw), driven along a minimum-jerk reference by PD + feed-forward (docs/ARCHITECTURE.md, "Simbody facts":
//   kp = 3000 N/m, kd critical, M = 0.3 kg reaches 0.1 mm);
// - the closed fingers hold a brick by a 6-DOF spring-damper "soft weld" from the grasp point
//   (the wrist frame's origin, between the finger pads) to the brick's centre (the cheapest of
//   the grasp options measured);
// - press pushes a brick down; merged studs are another soft weld, brick to brick.
// What the forces read lives in SceneControl, owned by the scene; the world snapshots it with
// the State so a reset restores both.
#include <array>
#include <vector>

#include <Simbody.h>

#include "btforge/sim/gripper_motion.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

// A motion of the grasp point and the wrist yaw from `from` to `to`, starting at t0: minimum
// jerk (peak speed 1.875 times the average), or with `ramp` > 0 a cruise at constant speed
// between two smooth ramps each `ramp` of the duration long (peak 1 / (1 - ramp) times the
// average, the same duration). A brick let go keeps the hand's velocity, and from carry height
// a 0.47 m/s minimum-jerk peak carried dropped bricks 0.16-0.22 m (bench/RESULTS.md).
struct GripperPath {
  SimTK::Vec3 from{0}, to{0};
  double yaw_from = 0.0, yaw_to = 0.0;
  double t0 = 0.0, duration = 0.0;
  double ramp = 0.0;
  // A speed profile along the line in phases (m/s), each turning the speed from v0 to v1 along a
  // smoothstep (or holding it) over `seconds`; when phase_count > 0 it replaces `ramp` and
  // minimum jerk, and `duration` is the phases' sum (approach_profile builds one).
  using Phase = MotionPhase;
  MotionPhases phases{};
  int phase_count = 0;

  struct Reference {
    SimTK::Vec3 p{0}, v{0}, a{0};
    double yaw = 0.0, yaw_rate = 0.0, yaw_acc = 0.0;
  };
  Reference at(double t) const;
  double end_time() const { return t0 + duration; }
};

// A brick held in the pose X_below_brick relative to the brick below (merged studs).
struct Merge {
  int below = -1;
  SimTK::Transform X_below_brick;
};

// How the fingers hold a brick that was grasped tilted (lying on its side, leaning): at first
// in the pose it lay in relative to the wrist, then turned upright, in proportion to the grasp
// point's height, while the lift takes it from `from_z` to `to_z` (clear of the table and of
// what it leant against). An upright brick is held upright from the start (angle 0).
struct GraspTilt {
  double angle = 0.0;         // rad: the brick's rotation from the wrist frame at the grasp
  SimTK::Vec3 axis{0, 0, 1};  // its axis, in the wrist frame
  double from_z = 0.0, to_z = 0.0;
  // The held brick's rotation in the wrist frame with the grasp point at height `z`, and how
  // fast that rotation turns (rad/s about `axis`) when the grasp point rises at `vz`.
  SimTK::Rotation offset(double z) const;
  double turn_rate(double z, double vz) const;
};

struct SceneControl {
  GripperPath path;
  int grasped = -1;         // brick index held by the fingers, -1 = open
  GraspTilt grasp_tilt;     // of the brick held
  int pushed = -1;          // brick index press pushes down, -1 = none
  double push_force = 0.0;  // N, reached smoothly over push_ramp seconds from push_start
  double push_start = 0.0, push_ramp = kPressRampSeconds;
  PerBrick<Merge> merges;
};

struct GripperGains {
  double mass = 0.3;            // carriage + wrist
  double stiffness = 3000.0;    // N/m
  double wrist_inertia = 1e-4;  // kg m^2 about z
  double gravity = 9.81;
  PerBrick<double> brick_masses;  // added to the feed-forward while the brick is held
};

class GripperDrive : public SimTK::Force::Custom::Implementation {
 public:
  GripperDrive(SimTK::MobilizedBody::Translation carriage, SimTK::MobilizedBody::Pin wrist, const SceneControl* control,
               const GripperGains& gains)
      : carriage_(carriage), wrist_(wrist), control_(control), gains_(gains) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  SimTK::MobilizedBody::Translation carriage_;
  SimTK::MobilizedBody::Pin wrist_;
  const SceneControl* control_;
  GripperGains gains_;
};

struct WeldGains {
  double stiffness = 3.0e4;    // N/m
  double damping = 0.0;        // N s/m
  double rot_stiffness = 0.0;  // N m/rad
  double rot_damping = 0.0;    // N m s/rad
  // 2 zeta sqrt(k m) for the translation, and the rotation against the brick's inertia about z.
  static WeldGains for_brick(double stiffness, double damping_ratio, double mass, const SimTK::Vec3& size);
};

// The grasp weld, the merge welds and the press push.
class Attachments : public SimTK::Force::Custom::Implementation {
 public:
  // grasp[i], merge[i]: the welds holding brick i (each brick its own gains).
  Attachments(std::vector<SimTK::MobilizedBody> bricks, SimTK::MobilizedBody wrist, SimTK::MobilizedBody carriage,
              const SceneControl* control, std::vector<WeldGains> grasp, std::vector<WeldGains> merge)
      : bricks_(std::move(bricks)),
        wrist_(wrist),
        carriage_(carriage),
        control_(control),
        grasp_(std::move(grasp)),
        merge_(std::move(merge)) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  PerBrick<SimTK::MobilizedBody> bricks_;
  SimTK::MobilizedBody wrist_, carriage_;
  const SceneControl* control_;
  PerBrick<WeldGains> grasp_, merge_;
};

}  // namespace btforge::sim::physics
