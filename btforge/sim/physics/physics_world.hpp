#pragma once
// The physics world (docs/ARCHITECTURE.md, "Data flow": Worlds): the same trees that run in the symbolic world act
// here on a headless Simbody scene. Conditions are geometric tests on the bodies' poses, actions
// are gripper skills, one tick is 0.1 s. Disturbances (drops, knocks, random action failures)
// draw from a generator seeded by reset(seed), so an episode is reproducible bit for bit. A
// numerical failure sets fault() and the episode ends as an error; the program goes on.
// This header is Simbody-free (the Scene lives behind a pointer), so the CLI can include it.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

struct PhysicsStats {
  std::uint64_t steps = 0;              // integrator steps
  std::uint64_t realizations = 0;       // state realizations (the cost unit)
  std::uint64_t reinitialisations = 0;  // integrator restarts (grasp, release, sleep, wake, ...)
  std::uint64_t kinematic_ticks = 0;    // intervals fast-forwarded without integrating
  std::uint64_t retried_steps = 0;      // intervals redone in small steps after a suspect step
  std::uint64_t slowed_bricks = 0;      // intervals still suspect after that, their gained speed removed
  // Stepper calls redone because CPodes' accepted solution did not satisfy the equations of
  // motion where it ended (stepper.cpp: a Newton iteration on a stale Jacobian).
  std::uint64_t unsolved_steps = 0;
  std::uint64_t drops = 0, knocks = 0, random_failures = 0;
  // The farthest a dropped brick came to rest (asleep, or grasped again) from where it was let
  // go, horizontally (m).
  double farthest_drop_rest = 0.0;
  // And from where it first struck something (the table, a brick): the travel after the landing,
  // without the flight the carry's speed gave it (m).
  double farthest_landing_rest = 0.0;
  // Of the drop that came to rest farthest from its release: how far it flew before it struck
  // something (m, horizontally), its horizontal speed when let go (m/s, the carry's) and its
  // centre's height above the table then (m). Where a far drop's travel comes from.
  double farthest_drop_flight = 0.0;
  double farthest_drop_speed = 0.0;
  double farthest_drop_height = 0.0;
  // Which brick that was, what it first struck ("the table" or a brick's name) and its centre's
  // height above the table then (m).
  std::string farthest_drop_brick, farthest_drop_struck;
  double farthest_drop_strike_height = 0.0;
  // The most state realizations the integration of one simulated second took: what the crawl
  // guard (physics.integrator.max_second_realizations) compares with its limit.
  std::uint64_t slowest_second_realizations = 0;
  // The most one 0.1 s tick's integration took (physics.integrator.max_tick_realizations).
  std::uint64_t slowest_tick_realizations = 0;
};

class PhysicsWorld : public EpisodeWorld {
 public:
  struct Created {
    std::unique_ptr<PhysicsWorld> world;         // set when there are no errors
    std::vector<model::Diagnostic> diagnostics;  // config errors, or the init literal that does not hold
  };
  // Builds the scene from `config`; checks that every init literal holds in it (an error naming
  // the literal and its location otherwise). `grounded.domain` must outlive the world.
  static Created create(const model::Grounded& grounded, const SceneConfig& config);
  // Same, parsing the domain's physics: section.
  static Created create(const model::Grounded& grounded);

  ~PhysicsWorld() override;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  void reset(std::uint64_t seed) override;
  std::string fault() const override;
  // The first skill failure caused by a brick lying in the way (Skill::blocked), named.
  std::string dead_end() const override;
  void report(EpisodeResult& result) const override;
  // Every brick asleep (still), in the hand or being pressed.
  bool at_rest() const override;
  // No skill runs or is about to start or fail, every brick is at rest and no drop is due.
  bool quiescent() const override;

  bool evaluate(bt::LeafId condition) override;
  bt::Status start(bt::LeafId action) override;
  bt::Status resume(bt::LeafId action) override;
  void halt(bt::LeafId action) override;
  void advance() override;

  // Defaults to the domain's disturbances: section.
  void set_disturbances(const model::Disturbances& disturbances);
  const model::Disturbances& disturbances() const;

  const SceneConfig& config() const;
  double time() const;
  std::vector<BodyPose> brick_poses() const;
  // The grasp point (m), the wrist yaw (rad) and the brick held (-1: none): for recordings.
  struct GripperPose {
    double position[3];
    double yaw;
    int grasped;
  };
  GripperPose gripper_pose() const;
  // Puts the brick `pose.name` at `pose`, at rest and awake, its studs free: it falls and settles
  // from there as the world advances (tests set up how a drop came to rest with it). False when
  // there is no such brick or it is in the hand.
  bool set_brick_pose(const BodyPose& pose);
  // Literals that do not hold now (ids), among `literals`.
  std::vector<model::LiteralId> failing(const std::vector<model::LiteralId>& literals);
  // Why the last skill that failed did so ("place(green,red): target occupied").
  const std::string& last_failure() const;
  const PhysicsStats& stats() const;
  // Millimetres of brick position error against the goal poses the goal literals imply.
  double goal_error_mm() const;

 private:
  struct Impl;
  explicit PhysicsWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace btforge::sim::physics
