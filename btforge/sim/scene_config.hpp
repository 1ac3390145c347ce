#pragma once
// The `physics:` section of a domain file: the scene Simbody builds (table, bricks, spots,
// gripper, contact, integrator) and how the domain's predicates bind to geometric tests and its
// actions to gripper skills. All quantities are SI (m, kg, N/m, s) except angles, which the file
// gives in degrees and this struct holds in radians. Simbody-free, so the CLI can include it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/diagnostic.hpp"
#include "btforge/model/domain.hpp"

namespace btforge::sim::physics {

// A brick's index into SceneConfig::bricks (and into every per-brick table of the scene), a
// place's into SceneConfig::places; -1 means none.
using BrickIndex = int;
using PlaceIndex = int;
// A table with an entry per brick, indexed by BrickIndex.
template <class T>
using PerBrick = bt::IdVector<T, BrickIndex>;

struct BrickConfig {
  model::ObjectId object = -1;
  std::string name;
  // The brick's table pose: where it starts when it starts on the table, and where
  // place(brick, table) and a knock put it (`start: [x, y, yaw_deg]`, or `home:` for a brick
  // that starts on another brick or on a spot).
  double x = 0.0, y = 0.0, yaw = 0.0;
  // `start: {on: NAME}`: starts centred on the brick (index into bricks) or on the spot (index
  // into places), at its yaw; -1 and -1 = starts on the table at (x, y, yaw).
  int start_brick = -1;
  int start_place = -1;
  bool start_pressed = false;                          // `start: {on: BRICK, pressed: true}`: studs merged with it
  std::array<double, 3> size{0.0318, 0.0318, 0.0192};  // m: footprint x, y and height
  double mass = 0.006;                                 // kg
  model::SourceLoc loc;                                // its key in physics.bricks
};

// Where a brick starts (from SceneConfig::start_layout): its centre and yaw, and what it rests
// on (the brick or the place index; on_place is a spot or the table place, -1 for neither).
struct StartPose {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  int on_brick = -1;
  int on_place = -1;
};

enum class PlaceKind {
  Table,  // anywhere on the table that is not a spot; a brick placed here goes to its start pose
  Spot,   // a marked footprint on the table
};

struct PlaceConfig {
  model::ObjectId object = -1;
  std::string name;
  PlaceKind kind = PlaceKind::Table;
  double x = 0.0, y = 0.0, yaw = 0.0;  // spots only
  // Spots only: how far (m) a brick's centre may be from the spot's and still be on it; 0 means
  // tolerances.xy. A spot marks where a tower stands, which needs less precision than stacking.
  double tolerance = 0.0;
  double yaw_tolerance = 0.0;  // rad; 0 means tolerances.yaw
};

// The geometric tests a predicate can be bound to (see btforge/sim/physics/predicates.hpp).
enum class GeometricTest {
  On,         // on(brick, support): resting on a brick, a spot or the free table
  Clear,      // clear(support): nothing rests on it (the table is always clear)
  Holding,    // holding(brick): in the gripper's grasp
  HandEmpty,  // hand_empty(): nothing in the grasp
  Pressed,    // pressed(brick): studs merged with the brick it rests on
};
const char* to_string(GeometricTest test);

enum class SkillKind { Pick, Place, Press };
const char* to_string(SkillKind skill);

struct PredicateBinding {
  model::PredicateId predicate = -1;
  GeometricTest test = GeometricTest::On;
};

struct ActionBinding {
  int template_index = -1;
  SkillKind skill = SkillKind::Pick;
  int brick_param = -1;    // template parameter naming the brick the skill moves
  int support_param = -1;  // place: where it goes; press: the brick below; pick: -1
};

struct Tolerances {
  double xy = 1.0e-3;             // on(): horizontal offset from the support's centre / spot
  double z = 1.0e-3;              // on(): height error of a resting brick
  double yaw = 0.0349;            // on(): yaw error modulo 90 degrees (2 degrees)
  double tilt = 0.0349;           // on(): a resting brick must be upright within this (2 degrees)
  double reach = 0.5e-3;          // a skill's gripper motion is done within this of its reference
  double grasp = 3.0e-3;          // holding(): the brick's centre within this of the grasp point
  double press_capture = 4.0e-3;  // press snaps a brick at most this far off its support
};

struct ContactConfig {
  double stiffness = 1.0e4;           // N/m per contact sample point
  double damping_ratio = 2.0;         // per sample point, against a quarter of the brick mass
  double friction = 0.5;              // Coulomb coefficient
  double transition_velocity = 0.01;  // m/s: friction regularisation
  double damping_depth = 1.0e-5;      // m: damping ramps in over this depth
};

struct GripperConfig {
  double mass = 0.3;                // kg: the driven carriage
  double stiffness = 3000.0;        // N/m: PD gain; damping is critical
  double speed = 0.25;              // m/s: average speed of a minimum-jerk motion
  double min_motion_seconds = 0.2;  // no motion is shorter than this
  // m above the table: grasp point height in transit. Unless the file gives it, derived from the
  // tallest stack in the start layout and the goal (see parse_scene_config).
  double carry_height = 0.10;
  double approach_clearance = 0.02;  // m: gripper waits this high above a brick before descending
  // A carry at carry height covers its last approach_distance at approach_speed and stops over
  // approach_stop (gripper.hpp approach_profile). A brick let go over the last centimetres before
  // its target tower lands on the tower's top edge with the hand's velocity; at the cruise's
  // 0.3 m/s a `tall` brick tips forward over the edge and tumbles off (0.15-0.20 m from its
  // release in mixed16), at 0.1 m/s it stays within 0.05 m (tests/physics/material_test.cpp,
  // bench/RESULTS.md "Far drops against ABS"). 6 cm covers the 3-5 cm before the target those
  // drops came from and a fall's flight; 0.1 s stops at 1.9 m/s^2 at most.
  double approach_distance = 0.06;  // m
  double approach_speed = 0.1;      // m/s
  double approach_stop = 0.1;       // s
  double release_height = 0.5e-3;   // m: a placed brick is let go this high above its rest
  double grasp_stiffness = 3.0e4;   // N/m: the soft weld between fingers and brick
  double grasp_damping_ratio = 0.3;
  double press_force = 3.0;  // N: press pushes until it reaches this
  double press_hold = 0.03;  // s: and holds it this long before the studs merge
  double timeout = 3.0;      // s a skill may take beyond its nominal duration
};

enum class IntegratorMethod { CPodes, RungeKuttaMerson };

struct IntegratorConfig {
  IntegratorMethod method = IntegratorMethod::CPodes;
  double accuracy = 1.0e-3;
  double fixed_step = 0.0;      // s: > 0 forces a fixed step (explicit methods only)
  double fast_step = 2.0e-3;    // s: largest step while anything moves fast (no tunnelling)
  double fast_speed = 0.05;     // m/s: a free brick faster than this counts as moving fast
  double sleep_speed = 2.0e-3;  // m/s: a free brick slower than this for a tick goes to sleep
  // Integrator steps one 0.1 s tick may take; more ends the episode as a numerical failure
  // instead of crawling on (a contact too stiff for the stepper can need millions).
  int max_steps_per_tick = 20000;
  // The crawl guard (btforge/sim/physics/crawl_guard.hpp), in state realizations (counted work, so the
  // same decision on every machine at any load; bench/RESULTS.md "Counted work"). A 0.1 s tick
  // whose integration takes more than max_tick_realizations is a crawl, and so is a simulated
  // second (the last 10 ticks) that takes more than max_second_realizations. Healthy episodes
  // of the shipped scenes with drops and knocks took at most 39,000 in a tick (a pile-up among
  // 12 bricks; the 3- to 6-brick scenes 13,000); 120,000 realizations are about 3 CPU s on this
  // project's machines.
  int max_tick_realizations = 120000;
  int max_second_realizations = 400000;
};

struct SceneConfig {
  // physics.brick: the defaults of every brick's size and mass (BrickConfig has each one's own).
  std::array<double, 3> brick_size{0.0318, 0.0318, 0.0192};  // m: footprint x, y and height
  double brick_mass = 0.006;                                 // kg
  double table_height = 0.0;                                 // m: z of the table top
  ContactConfig contact;
  GripperConfig gripper;
  IntegratorConfig integrator;
  Tolerances tolerances;
  std::vector<BrickConfig> bricks;  // in the order of the `bricks:` map
  std::vector<PlaceConfig> places;
  std::vector<PredicateBinding> predicates;  // one per domain predicate
  std::vector<ActionBinding> actions;        // one per domain action template

  const BrickConfig& brick(BrickIndex i) const { return bt::IdSpan<BrickConfig, BrickIndex>(bricks)[i]; }
  BrickConfig& brick(BrickIndex i) { return bricks[bt::to_index(i)]; }
  const PlaceConfig& place(PlaceIndex p) const { return bt::IdSpan<PlaceConfig, PlaceIndex>(places)[p]; }

  // -1 when the object is not a brick / a place.
  int brick_index(model::ObjectId object) const;
  int place_index(model::ObjectId object) const;
  const PredicateBinding* predicate_binding(model::PredicateId predicate) const;
  const ActionBinding* action_binding(int template_index) const;
  // Brick i's height, and the radius within which another brick's centre overlaps its footprint
  // (half its larger side).
  double brick_height(int i) const { return brick(i).size[2]; }
  double footprint_radius(int i) const;
  // Every brick's start pose, in the order of `bricks` (supports resolved bottom up). The layout
  // must be acyclic, which parse_scene_config checks.
  std::vector<StartPose> start_layout() const;
  // Height above the table of the top of the tallest stack in the start layout.
  double tallest_start_stack() const;
};

struct SceneConfigResult {
  std::optional<SceneConfig> config;  // set when there are no errors
  std::vector<model::Diagnostic> diagnostics;
};

// Reads domain.physics (the raw YAML with marks). Every problem is a Diagnostic with the
// file:line:col of the offending node; never throws for bad input.
SceneConfigResult parse_scene_config(const model::Domain& domain);

}  // namespace btforge::sim::physics
