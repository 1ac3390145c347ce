#pragma once
// Gripper skills as state machines over ticks (docs/ARCHITECTURE.md, "Data flow": Worlds): each update() runs at a
// tick boundary, commands the gripper and returns Running until its last motion reaches its
// reference within tolerance; Failure when it cannot (timeout, brick lost from the grasp, target
// occupied, preconditions that do not hold physically).
//   pick(b):     transit above b, descend to the grasp pose, close, lift to carry height
//   place(b, s): transit above s, descend, release, retreat
//   press(b, s): transit above b, descend onto it, push, merge studs (snap to s's grid), retreat
// A loose brick in the way of pick (lying on b) or place (lying on s or across the spot) is moved
// to free table room first, as a sub-motion of the skill (docs/file-formats.md "Physics predicates": it is
// on(z, table) before and after); place first sets its own brick down and picks it up again.
#include <memory>
#include <optional>
#include <string>

#include <Simbody.h>

#include "btforge/bt/status.hpp"
#include "btforge/sim/physics/predicates.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

// What a skill may observe and command; the physics world implements it.
class SkillHost {
 public:
  virtual ~SkillHost() = default;
  virtual double now() const = 0;
  virtual const SceneConfig& config() const = 0;
  virtual const Geometry& geometry() const = 0;
  virtual PoseSnapshot snapshot() const = 0;
  virtual double wrist_yaw_reference() const = 0;
  // Starts a minimum-jerk motion of the grasp point from the current reference; returns its
  // duration (s).
  virtual double move_to(const SimTK::Vec3& target, double yaw) = 0;
  // Duration move_to would take from `from` to `to`, turning by `turn` radians.
  virtual double motion_duration(const SimTK::Vec3& from, const SimTK::Vec3& to, double turn) const = 0;
  virtual SimTK::Vec3 reference_end() const = 0;
  // The current motion has ended and the gripper is within tolerance of its reference, at rest.
  virtual bool motion_done() const = 0;
  // Hold the current pose.
  virtual void stop() = 0;
  virtual void grasp(int brick) = 0;
  virtual void release() = 0;
  virtual void push(int brick, double force) = 0;
  // Snap `brick` onto `below`'s stud grid and attach it.
  virtual void merge(int brick, int below) = 0;
  // A carry of `seconds` is about to start: the world may schedule a drop within it. Place
  // passes its transit until the approach zone above the target only (gripper.approach_distance),
  // so no drop comes in its slow approach or its descent onto the target.
  virtual void carry_started(double seconds) = 0;
  // A place just let its brick go on the target: the world may knock the brick back to its
  // start. Called at the release, not at the end of the retreat: a reactive tree halts the
  // place as soon as its effects hold, before the retreat ends.
  virtual void placed(int brick) = 0;
  // While on, conditions are evaluated on the poses of the moment it was switched on: a skill's
  // sub-motion (moving a loose brick out of its way) changes no symbolic atom once done, and
  // the tree must not react to the hand holding another brick meanwhile. The world switches it
  // off when the skill ends, fails or is halted.
  virtual void freeze_conditions(bool on) = 0;
  // Some free brick is still moving (falling, tumbling, sliding): geometric tests describe a
  // passing moment, not where things will rest.
  virtual bool settling() const = 0;
};

class Skill {
 public:
  virtual ~Skill() = default;
  // First update, at start(). A skill started while bricks are still moving waits (Running) for
  // them to come to rest before it checks its preconditions, up to the timeout.
  bt::Status start(SkillHost& host);
  bt::Status update(SkillHost& host);
  // Stops cleanly: the gripper holds where it is; a held brick stays held (a brick being moved
  // out of the way is let go where it is).
  virtual void halt(SkillHost& host) { host.stop(); }
  // Moving a loose brick out of the way (conditions frozen, a random failure waits for its end).
  virtual bool in_sub_motion() const { return false; }
  const std::string& failure_reason() const { return reason_; }
  // The failure was a brick lying in the way that no precondition of the domain describes (a
  // loose brick on the target or on the brick to pick): ticking the tree again cannot help.
  bool blocked() const { return blocked_; }
  // The skill fails at this time (a random action failure), if set, or at its effect if that
  // comes first (fails_before_effect).
  void fail_at(double time) { fail_at_ = time; }
  // Nominal time from the start to the effect (for scheduling random failures).
  virtual double nominal_seconds_to_effect(const SkillHost& host) const = 0;

 protected:
  virtual bt::Status on_start(SkillHost& host) = 0;
  virtual bt::Status on_update(SkillHost& host) = 0;
  bt::Status fail(std::string reason) {
    reason_ = std::move(reason);
    return bt::Status::Failure;
  }
  bt::Status block(std::string reason) {
    blocked_ = true;
    return fail(std::move(reason));
  }
  // Asked right before the skill makes its effect (the grasp, the release, the merge): true
  // when a random failure is set for this run, which then fails here, before its effect, as
  // the action contract's C5 says (a failed run has no effects), whenever its time was drawn.
  bool fails_before_effect() {
    if (!fail_at_) return false;
    fail(kRandomFailure);
    return true;
  }
  static constexpr const char* kRandomFailure = "random action failure (disturbance)";
  // Starts the next motion and sets the phase deadline.
  void begin_motion(SkillHost& host, const SimTK::Vec3& target, double yaw);
  double phase_deadline_ = 0.0;

 private:
  std::string reason_;
  bool blocked_ = false;
  std::optional<double> fail_at_;
  bool waiting_ = false;  // for the scene to settle before checking preconditions
};

std::unique_ptr<Skill> make_pick(int brick);
// Target: a brick (support_brick >= 0) or a place.
std::unique_ptr<Skill> make_place(int brick, int support_brick, const PlaceConfig* support_place);
std::unique_ptr<Skill> make_press(int brick, int below);

// The yaw equivalent to `yaw` under the footprint's 90-degree symmetry closest to `near`.
double nearest_equivalent_yaw(double yaw, double near);

}  // namespace btforge::sim::physics
