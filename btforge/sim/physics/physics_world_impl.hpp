#pragma once
// PhysicsWorld::Impl (physics_world.hpp): the state of one physics world, private to
// btforge/sim/physics. Its members are defined by concern, each file saying what it holds:
//   physics_world.cpp  the World interface (conditions, skills started, resumed, halted), the
//                      tick loop, reset, results, and the public PhysicsWorld forwarding to here
//   integration.cpp    integrator restarts, budgeted steps, the retry of a suspect step, the
//                      numerical-failure check
//   skill_host.cpp     the SkillHost the skills (skills.hpp) observe and command the gripper by
//   sleeping.cpp       which bricks sleep (locked, not integrated) and waking them
//   fast_forward.cpp   moving the gripper without integrating while nothing else needs it
//   disturbances.cpp   drops, knocks and random action failures (disturbances.hpp draws them)
// and use the pieces that stand alone: binding.hpp, goal_poses.hpp, crawl_guard.hpp,
// disturbances.hpp (DisturbanceDraws), sleeping.hpp (StillnessTracker).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Simbody.h>

#include "btforge/sim/physics/binding.hpp"
#include "btforge/sim/physics/crawl_guard.hpp"
#include "btforge/sim/physics/disturbances.hpp"
#include "btforge/sim/physics/physics_world.hpp"
#include "btforge/sim/physics/predicates.hpp"
#include "btforge/sim/physics/scene.hpp"
#include "btforge/sim/physics/skills.hpp"
#include "btforge/sim/physics/sleeping.hpp"
#include "btforge/sim/physics/stepper.hpp"

namespace btforge::sim::physics {

struct PhysicsWorld::Impl final : public SkillHost {
  struct Active {
    bt::LeafId action = -1;
    std::unique_ptr<Skill> skill;
    // Restarted at another node this tick: the halt of the node it ran at does not cancel it.
    bool absorbs_halt = false;
  };

  Impl(const model::Grounded& g, const SceneConfig& c);

  // ---- physics_world.cpp: episode state, the World interface, results ----
  void reset(std::uint64_t seed);
  void advance();
  void advance_tick();
  bool evaluate(bt::LeafId condition) const;
  bt::Status start(bt::LeafId action);
  bt::Status resume(bt::LeafId action);
  void halt(bt::LeafId action);
  bt::Status finish(bt::LeafId action, bt::Status s);
  void stop_active();
  bool preconditions_hold(bt::LeafId action);
  void begin_pending();
  std::string action_name(bt::LeafId action) const;
  std::vector<SimTK::Vec3> brick_positions() const;
  double goal_error_mm() const;
  bool set_brick_pose(const BodyPose& pose);
  std::vector<BodyPose> brick_poses() const;

  // ---- integration.cpp ----
  const SimTK::State& state() const { return kinematic ? kinematic_state : integ->state(); }
  // (Re-)initialise the integrator from `s`: after any discontinuous change (a grasp, a
  // release, a lock, a teleport, a new gripper motion) the stepper must start over.
  void restart(const SimTK::State& s);
  void flush() {
    if (dirty) restart(state());
  }
  // Copy of the current state for edits that restart the integrator.
  SimTK::State editable() const { return state(); }
  std::uint64_t total_steps() const { return stats.steps + integ->steps(); }
  // The crawl guard's unit of work (crawl_guard.hpp).
  std::uint64_t total_realizations() const { return stats.realizations + integ->realizations(); }
  void step_dynamics(double until);
  double brick_energy(std::size_t i, const SimTK::State& st) const;
  double free_brick_energy(const SimTK::State& st) const;
  double energy_slack() const;
  // Slows every free brick that has more mechanical energy than it had at (t0, y0).
  void remove_gained_energy(double t0, const SimTK::Vector& y0);
  bool step_to(double until);
  std::string numerical_failure() const;
  void follow_reference(SimTK::State& s) const;
  // Sets the fault when the crawl guard finds this tick or the last second too costly.
  bool crawling(std::uint64_t tick, std::uint64_t second, std::size_t ticks);

  // ---- skill_host.cpp: SkillHost ----
  double now() const override { return state().getTime(); }
  const SceneConfig& config() const override { return scene.config(); }
  const Geometry& geometry() const override { return geometry_; }
  SimTK::Transform brick_transform(std::size_t i) const;
  PoseSnapshot snapshot() const override;
  double wrist_yaw_reference() const override;
  double motion_duration(const SimTK::Vec3& from, const SimTK::Vec3& to, double turn) const override;
  // A brick held, from carry height to carry height: the carry's profile (approach_profile).
  bool carries_across(const SimTK::Vec3& from, const SimTK::Vec3& to) const;
  int carry_phases(const SimTK::Vec3& from, const SimTK::Vec3& to, double turn, MotionPhases& phases) const;
  double move_to(const SimTK::Vec3& target, double yaw) override;
  SimTK::Vec3 reference_end() const override;
  bool motion_done() const override;
  void stop() override;
  void grasp(int brick) override;
  void upright_done();
  void release() override;
  void push(int brick, double force) override;
  void merge(int brick, int below) override;
  void freeze_conditions(bool on) override;
  bool settling() const override;  // sleeping.cpp

  // ---- disturbances.cpp ----
  void carry_started(double seconds) override;
  void placed(int brick) override;
  // A skill about to start: it may be set to fail at random.
  void maybe_fail(Skill& skill);
  // Lets the held brick go when its drop is due.
  void drop_if_due();
  // At a tick's end: how far the dropped bricks that have come to rest since are from where
  // they were let go (PhysicsStats::farthest_drop_rest).
  void note_drop_rests();
  // After each interval: a dropped brick whose velocity left free fall has landed.
  void note_drop_landings();

  // ---- sleeping.cpp ----
  bool asleep(std::size_t i) const;
  bool free_awake(std::size_t i) const;
  void wake(int brick, bool touching);
  void wake_near_fast_bricks(double horizon);
  bool any_fast_free_brick() const;
  void put_still_bricks_to_sleep();

  // ---- fast_forward.cpp ----
  SimTK::Vec3 box_half_extents(int brick, const SimTK::Rotation& R) const;
  bool carried_clear(const GripperPath::Reference& r) const;
  bool kinematic_eligible(double until) const;
  void kinematic_advance(double until);

  const model::Grounded& grounded;
  Scene scene;
  Geometry geometry_;
  std::unique_ptr<Stepper> integ;
  bool integ_initialised = false;
  Bindings bindings;
  DisturbanceDraws draws;
  CrawlGuard crawl_guard;

  std::string fault_;
  std::string last_failure_;
  std::string dead_end_;  // the first blocked skill failure (Skill::blocked)
  std::optional<Active> active;
  // Started this tick (the action contract's C2): the first begins moving at advance() if no
  // skill is running then; the others, or all if one still runs, fail.
  std::vector<Active> pending;
  std::vector<bt::LeafId> refused;     // failed at advance: Failure at their next resume
  std::optional<PoseSnapshot> frozen;  // conditions see these poses (SkillHost::freeze_conditions)
  std::vector<model::ActionId> executed;
  StillnessTracker stillness;  // sleeping.cpp
  PhysicsStats stats;
  mutable PhysicsStats stats_view;
  bool dirty = false;                 // a change the stepper must restart for, made since it last ran
  bool fast = false;                  // a free brick moves fast: steps of at most fast_step
  bool kinematic = false;             // fast_forward.cpp: kinematic_state is the current state
  std::uint64_t tick_first_step = 0;  // total_steps() when this tick began
  struct DroppedBrick {
    SimTK::Vec3 released{0};            // where the drop let it go
    double time = 0.0;                  // when
    SimTK::Vec3 velocity{0};            // its velocity then (the carry's)
    std::optional<SimTK::Vec3> landed;  // where it first struck something
    int struck = -1;                    // what: a brick, or -1 for the table
  };
  std::vector<std::optional<DroppedBrick>> dropped;  // per brick, from the drop until it rests
  SimTK::State kinematic_state;
};

}  // namespace btforge::sim::physics
