#include "sim/physics/physics_world.hpp"

#include <time.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <optional>
#include <random>

#include <Simbody.h>

#include "sim/physics/predicates.hpp"
#include "sim/physics/scene.hpp"
#include "sim/physics/skills.hpp"
#include "sim/physics/stepper.hpp"

namespace btforge::sim::physics {

using bt::Status;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

constexpr double kMaxBrickSpeed = 5.0;           // m/s: faster is a numerical failure
constexpr double kMaxBrickSpin = 1000.0;         // rad/s
constexpr double kWristTurnRate = 2.0;           // rad/s: average wrist turn rate of a motion
constexpr double kSleepSpin = 0.2;               // rad/s
constexpr double kSleepDrift = 1e-4;             // m moved in a tick by a brick that goes to sleep
constexpr int kSleepTicks = 1;                   // still at this many tick ends in a row
constexpr double kSpeedSlack = 0.1;              // m/s: speed-gain slack before a step is redone
constexpr double kSettledSpeed = 0.01;           // m/s: a free brick slower than this has settled
constexpr double kSettledSpin = 0.5;             // rad/s
constexpr double kRestSpeed = 0.01;              // m/s: the gripper is at rest when slower
constexpr double kWristTolerance = 0.01;         // rad
constexpr std::uint64_t kCrawlCheckSteps = 200;  // integrator steps between two crawl checks (well under 0.1 s CPU)
constexpr std::size_t kCrawlWindowTicks = 10;    // the crawl guard looks at the last simulated second

// Uniform in [0, 1) from 53 random bits: the same on every standard library.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

struct PhysicsWorld::Impl final : public SkillHost {
  struct LiteralBinding {
    GeometricTest test = GeometricTest::On;
    int brick = -1, other_brick = -1;  // other_brick: on(x, brick) / clear(brick)
    const PlaceConfig* place = nullptr;
    bool negated = false;  // "!p(...)": a negative precondition holds when the test does not
  };
  struct ActionBind {
    SkillKind skill = SkillKind::Pick;
    int brick = -1, support_brick = -1;
    const PlaceConfig* place = nullptr;
  };
  struct Active {
    bt::LeafId action = -1;
    std::unique_ptr<Skill> skill;
  };

  Impl(const model::Grounded& g, const SceneConfig& c) : grounded(g), scene(c), geometry_(scene.config()) {
    // The stepper stops exactly at the times we ask for: a step never runs past a tick, a drop
    // or a fast-motion chunk, which is what keeps a falling brick from tunnelling.
    integ = make_stepper(scene.system(), scene.config().integrator);
    if (g.domain) disturbances = g.domain->disturbances;
    bind();
  }

  void bind() {
    const SceneConfig& cfg = scene.config();
    literal_bindings.resize(grounded.literals.size());
    for (std::size_t i = 0; i < grounded.literals.size(); ++i) {
      const model::Atom& atom = grounded.literals[i];
      LiteralBinding b;
      b.negated = atom.negated;
      const PredicateBinding* pb = cfg.predicate_binding(atom.predicate);
      b.test = pb ? pb->test : GeometricTest::HandEmpty;
      if (!atom.args.empty()) b.brick = cfg.brick_index(atom.args[0]);
      if (b.test == GeometricTest::Clear) {
        b.other_brick = b.brick;
        b.brick = -1;
        const int p = atom.args.empty() ? -1 : cfg.place_index(atom.args[0]);
        if (p >= 0) b.place = &cfg.places[static_cast<std::size_t>(p)];
      }
      if (b.test == GeometricTest::On && atom.args.size() == 2) {
        b.other_brick = cfg.brick_index(atom.args[1]);
        const int p = cfg.place_index(atom.args[1]);
        if (p >= 0) b.place = &cfg.places[static_cast<std::size_t>(p)];
      }
      literal_bindings[i] = b;
    }
    action_bindings.resize(grounded.actions.size());
    for (std::size_t i = 0; i < grounded.actions.size(); ++i) {
      const model::GroundAction& a = grounded.actions[i];
      ActionBind b;
      const ActionBinding* ab = cfg.action_binding(a.template_index);
      if (!ab) continue;
      b.skill = ab->skill;
      b.brick = cfg.brick_index(a.args[static_cast<std::size_t>(ab->brick_param)]);
      if (ab->support_param >= 0) {
        const model::ObjectId s = a.args[static_cast<std::size_t>(ab->support_param)];
        b.support_brick = cfg.brick_index(s);
        const int p = cfg.place_index(s);
        if (p >= 0) b.place = &cfg.places[static_cast<std::size_t>(p)];
      }
      action_bindings[i] = b;
    }
  }

  // ---- episode state ----
  void reset(std::uint64_t seed) {
    scene.control() = scene.initial_control();
    rng.seed(seed);
    fault_.clear();
    last_failure_.clear();
    dead_end_.clear();
    tick_cpu.clear();
    active.reset();
    frozen.reset();
    executed.clear();
    drop_at.reset();
    still_ticks.assign(scene.brick_count(), 0);
    last_positions.assign(scene.brick_count(), Vec3(0));
    fast = false;
    dirty = false;
    restart(scene.initial_state());
    stats = PhysicsStats{};  // after the restart, which adds the last episode's counts
  }

  const State& state() const { return kinematic ? kinematic_state : integ->state(); }

  // (Re-)initialise the integrator from `s`: after any discontinuous change (a grasp, a
  // release, a lock, a teleport, a new gripper motion) the stepper must start over.
  void restart(const State& s) {
    if (integ_initialised) {
      stats.steps += integ->steps();
      stats.realizations += integ->realizations();
      ++stats.reinitialisations;
    }
    // The forces read SceneControl, which lives outside the State: recompute them.
    State copy = s;
    copy.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    integ->initialize(copy);
    integ_initialised = true;
    kinematic = false;
    dirty = false;
  }
  void flush() {
    if (dirty) restart(state());
  }
  // Copy of the current state for edits that restart the integrator.
  State editable() const { return state(); }

  // ---- SkillHost ----
  double now() const override { return state().getTime(); }
  const SceneConfig& config() const override { return scene.config(); }
  const Geometry& geometry() const override { return geometry_; }
  // A brick's pose read from its generalized coordinates (a Free mobilizer on Ground: unit
  // quaternion then position), valid at any stage, even after a failed step.
  Transform brick_transform(std::size_t i) const {
    const SimTK::Vec7& q = scene.brick(i).getQ(state());
    SimTK::Quaternion quat(SimTK::Vec4(q[0], q[1], q[2], q[3]), true);
    return Transform(SimTK::Rotation(quat), Vec3(q[4], q[5], q[6]));
  }
  PoseSnapshot snapshot() const override {
    PoseSnapshot s;
    const State& st = state();
    s.bricks.reserve(scene.brick_count());
    for (std::size_t i = 0; i < scene.brick_count(); ++i) s.bricks.push_back(brick_transform(i));
    s.grasp_point = scene.carriage().getQ(st);  // the wrist turns about the carriage origin
    s.grasped = scene.control().grasped;
    s.merges = scene.control().merges;
    return s;
  }
  double wrist_yaw_reference() const override { return scene.control().path.at(now()).yaw; }
  double motion_duration(const Vec3& from, const Vec3& to, double turn) const override {
    const auto& g = scene.config().gripper;
    return std::max({g.min_motion_seconds, (to - from).norm() / g.speed, std::abs(turn) / kWristTurnRate});
  }
  double move_to(const Vec3& target, double yaw) override {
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
    return path.duration;
  }
  Vec3 reference_end() const override { return scene.control().path.to; }
  bool motion_done() const override {
    const GripperPath& path = scene.control().path;
    if (now() < path.end_time() - 1e-9) return false;
    const State& st = state();
    const Vec3 p = scene.carriage().getQ(st);
    const Vec3 v = scene.carriage().getU(st);
    return (p - path.to).norm() <= scene.config().tolerances.reach && v.norm() <= kRestSpeed &&
           std::abs(scene.wrist().getAngle(st) - path.yaw_to) <= kWristTolerance;
  }
  void stop() override {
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
  void grasp(int brick) override {
    SceneControl& c = scene.control();
    c.merges[static_cast<std::size_t>(brick)].below = -1;  // picking a brick pulls its studs apart
    c.grasped = brick;
    // A brick grasped tilted is held as it lay and turned upright in the middle of the lift
    // (gripper.hpp GraspTilt): snapping it upright at once flings it or drives it into the table.
    c.grasp_tilt = GraspTilt{};
    const Transform X = brick_transform(static_cast<std::size_t>(brick));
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
  void upright_done() {
    GraspTilt& tilt = scene.control().grasp_tilt;
    if (tilt.angle != 0.0 && scene.carriage().getQ(state())[2] >= tilt.to_z) tilt = GraspTilt{};
  }
  void release() override {
    scene.control().grasped = -1;
    scene.control().grasp_tilt = GraspTilt{};
    drop_at.reset();
    dirty = true;
  }
  void push(int brick, double force) override {
    scene.control().pushed = force > 0.0 ? brick : -1;
    scene.control().push_force = force;
    scene.control().push_start = now();
    if (force > 0.0) wake(brick, false);
    dirty = true;
  }
  void merge(int brick, int below) override {
    State s = editable();
    scene.system().realize(s, SimTK::Stage::Velocity);
    const auto& b = scene.brick(static_cast<std::size_t>(brick));
    const auto& under = scene.brick(static_cast<std::size_t>(below));
    const Transform X_under = under.getBodyTransform(s);
    const Transform X_brick = b.getBodyTransform(s);
    const double relative =
        std::remainder(Geometry::yaw_of(X_brick.R()) - Geometry::yaw_of(X_under.R()), SimTK::Pi / 2);
    const double quarter_turns =
        std::round((Geometry::yaw_of(X_brick.R()) - Geometry::yaw_of(X_under.R()) - relative) / (SimTK::Pi / 2));
    const Transform X_rel(SimTK::Rotation(quarter_turns * SimTK::Pi / 2, SimTK::ZAxis),
                          Vec3(0, 0, 0.5 * (scene.brick_height(below) + scene.brick_height(brick))));
    const SimTK::SpatialVec V_under = under.getBodyVelocity(s);
    // Read first, then write: after setQ the velocity cache of `s` is stale (docs/ARCHITECTURE.md, "Simbody facts").
    b.setQToFitTransform(s, X_under * X_rel);
    b.setUToFitVelocity(s, SimTK::SpatialVec(V_under[0], V_under[1]));
    scene.control().merges[static_cast<std::size_t>(brick)] = Merge{below, X_rel};
    // Studs merged onto a resting brick: the two are one rigid body at rest, so the upper one
    // sleeps at once (it wakes with the lower one).
    if (under.isLocked(s)) {
      scene.system().realize(s, SimTK::Stage::Position);
      b.lock(s, SimTK::Motion::Position);
    }
    restart(s);
  }
  void carry_started(double seconds) override {
    drop_at.reset();
    if (disturbances.drop_probability <= 0.0) return;
    const double draw = uniform01(rng);
    const double when = uniform01(rng);
    if (draw < disturbances.drop_probability) drop_at = now() + when * seconds;
  }
  void placed(int brick) override {
    if (disturbances.knock_probability <= 0.0) return;
    if (uniform01(rng) >= disturbances.knock_probability) return;
    const auto& start = scene.config().bricks[static_cast<std::size_t>(brick)];
    if (geometry_.footprint_occupied(snapshot(), start.x, start.y, brick)) return;  // nowhere to go
    if (geometry_.rests_on_top(snapshot(), brick) >= 0) return;
    State s = editable();
    const auto& b = scene.brick(static_cast<std::size_t>(brick));
    b.unlock(s);
    scene.control().merges[static_cast<std::size_t>(brick)].below = -1;
    b.setQToFitTransform(s, scene.resting_on_table(brick, start.x, start.y, start.yaw));
    b.setUToFitVelocity(s, SimTK::SpatialVec(Vec3(0), Vec3(0)));
    scene.system().realize(s, SimTK::Stage::Position);
    b.lock(s, SimTK::Motion::Position);
    ++stats.knocks;
    restart(s);
  }

  void freeze_conditions(bool on) override {
    if (on)
      frozen = snapshot();
    else
      frozen.reset();
  }

  bool settling() const override {
    const State& st = state();
    for (std::size_t j = 0; j < scene.brick_count(); ++j) {
      if (!free_awake(j)) continue;
      if (scene.brick(j).getBodyOriginVelocity(st).norm() > kSettledSpeed ||
          scene.brick(j).getBodyAngularVelocity(st).norm() > kSettledSpin)
        return true;
    }
    return false;
  }

  // ---- sleeping ----
  bool asleep(std::size_t i) const { return scene.brick(i).isLocked(state()); }
  // Awake and not in the hand: moved by gravity and contact alone.
  bool free_awake(std::size_t i) const { return !asleep(i) && static_cast<int>(i) != scene.control().grasped; }

  // Unlocks a brick (and, when `touching`, every sleeping brick in contact with it, transitively,
  // and its merge partners always).
  void wake(int brick, bool touching) {
    std::vector<int> stack{brick};
    State s = editable();
    bool changed = false;
    const double reach = 2.0 * scene.largest_half_diagonal() + 1e-3;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const auto& b = scene.brick(static_cast<std::size_t>(i));
      if (!b.isLocked(s)) {
        if (i != brick) continue;
      } else {
        b.unlock(s);
        changed = true;
      }
      still_ticks[static_cast<std::size_t>(i)] = 0;
      const auto& merges = scene.control().merges;
      for (std::size_t j = 0; j < scene.brick_count(); ++j) {
        if (static_cast<int>(j) == i || !scene.brick(j).isLocked(s)) continue;
        const bool merged = merges[j].below == i || merges[static_cast<std::size_t>(i)].below == static_cast<int>(j);
        const bool near = touching && (scene.brick(j).getBodyOriginLocation(state()) -
                                       scene.brick(static_cast<std::size_t>(i)).getBodyOriginLocation(state()))
                                              .norm() < reach;
        if (merged || near) stack.push_back(static_cast<int>(j));
      }
    }
    if (changed) restart(s);
  }

  // Wakes sleeping bricks a fast free brick may hit before the next check.
  void wake_near_fast_bricks(double horizon) {
    const State& st = state();
    const double reach = 2.0 * scene.largest_half_diagonal() + 5e-3;
    for (std::size_t j = 0; j < scene.brick_count(); ++j) {
      if (!free_awake(j)) continue;
      const double speed = scene.brick(j).getBodyOriginVelocity(st).norm();
      if (speed <= scene.config().integrator.fast_speed) continue;
      for (std::size_t i = 0; i < scene.brick_count(); ++i) {
        if (!asleep(i)) continue;
        const double d = (scene.brick(i).getBodyOriginLocation(st) - scene.brick(j).getBodyOriginLocation(st)).norm();
        if (d < reach + speed * horizon) wake(static_cast<int>(i), true);
      }
    }
  }

  bool any_fast_free_brick() const {
    const State& st = state();
    for (std::size_t j = 0; j < scene.brick_count(); ++j) {
      if (!free_awake(j)) continue;
      if (scene.brick(j).getBodyOriginVelocity(st).norm() > scene.config().integrator.fast_speed) return true;
    }
    return false;
  }

  void put_still_bricks_to_sleep() {
    const State& st = state();
    std::vector<int> sleepers;
    for (std::size_t i = 0; i < scene.brick_count(); ++i) {
      const auto& b = scene.brick(i);
      if (b.isLocked(st)) continue;
      const Vec3 p = b.getBodyOriginLocation(st);
      const bool busy = static_cast<int>(i) == scene.control().grasped || static_cast<int>(i) == scene.control().pushed;
      const bool still = b.getBodyOriginVelocity(st).norm() < scene.config().integrator.sleep_speed &&
                         b.getBodyAngularVelocity(st).norm() < kSleepSpin &&
                         (p - last_positions[i]).norm() < kSleepDrift;
      last_positions[i] = p;
      still_ticks[i] = !busy && still ? still_ticks[i] + 1 : 0;
      if (still_ticks[i] >= kSleepTicks) sleepers.push_back(static_cast<int>(i));
    }
    if (sleepers.empty()) return;
    State s = editable();
    for (int i : sleepers) scene.brick(static_cast<std::size_t>(i)).lock(s, SimTK::Motion::Position);
    restart(s);
  }

  // ---- faults ----
  std::string numerical_failure() const {
    const State& st = state();
    const std::string at = " at t = " + fmt("%.3f", st.getTime()) + " s";
    for (int i = 0; i < st.getQ().size(); ++i)
      if (SimTK::isNaN(st.getQ()[i])) return "numerical failure: NaN in the positions" + at;
    for (int i = 0; i < st.getU().size(); ++i)
      if (SimTK::isNaN(st.getU()[i])) return "numerical failure: NaN in the velocities" + at;
    for (std::size_t i = 0; i < scene.brick_count(); ++i) {
      const auto& b = scene.brick(i);
      const std::string& name = scene.config().bricks[i].name;
      const double v = b.getBodyOriginVelocity(st).norm();
      if (v > kMaxBrickSpeed)
        return "numerical failure: brick " + name + " moves at " + fmt("%.3g", v) + " m/s (> 5)" + at;
      const double w = b.getBodyAngularVelocity(st).norm();
      if (w > kMaxBrickSpin)
        return "numerical failure: brick " + name + " spins at " + fmt("%.3g", w) + " rad/s (> 1000)" + at;
      if (b.getBodyOriginLocation(st)[2] < scene.table_z())
        return "numerical failure: brick " + name + " is below the table" + at;
    }
    return {};
  }

  // ---- kinematic fast-forward ----
  // While every brick sleeps, or only the held brick is awake and stays clear of everything,
  // nothing needs integrating: the gripper's PD + feed-forward tracks its minimum-jerk
  // reference exactly from zero error, and the held brick sits at the grasp point (the soft
  // weld's sag under a 6 g brick is 2 um). The stepper runs only while something touches, falls,
  // settles or is pushed: this is what makes episodes cheap.
  // The held brick moves kinematically while it does not touch anything: down to contact
  // (1 um of overlap allowed, the sink of a resting brick; it costs a 0.1 N push at most when
  // the stepper takes over). The stepper takes over once it touches or is let go.
  static constexpr double kClearance = -1e-6;

  // World-axis bounding box half extents of a brick.
  Vec3 box_half_extents(int brick, const SimTK::Rotation& R) const {
    const Vec3 h = scene.half_size(brick);
    Vec3 e(0);
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 3; ++k) e[a] += std::abs(R.col(k)[a]) * h[k];
    return e;
  }

  // The held brick at the grasp point of reference `r`, clear of the table and other bricks.
  bool carried_clear(const GripperPath::Reference& r) const {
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

  bool kinematic_eligible(double until) const {
    const SceneControl& c = scene.control();
    if (c.pushed >= 0) return false;
    for (std::size_t i = 0; i < scene.brick_count(); ++i)
      if (static_cast<int>(i) != c.grasped && !asleep(i)) return false;
    if (c.grasped < 0) return true;
    if (asleep(static_cast<std::size_t>(c.grasped))) return false;
    // The whole interval of the held brick's path must be clear (sampled finely enough for
    // the gripper's speed: 5 mm apart at 0.25 m/s average).
    const double t0 = now();
    const int samples = 1 + static_cast<int>(std::ceil((until - t0) / 0.01));
    for (int k = 0; k <= samples; ++k)
      if (!carried_clear(c.path.at(t0 + (until - t0) * k / samples))) return false;
    return true;
  }

  void kinematic_advance(double until) {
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
      const auto& b = scene.brick(static_cast<std::size_t>(c.grasped));
      const SimTK::Rotation R_wrist(r.yaw, SimTK::ZAxis);
      const GraspTilt& tilt = c.grasp_tilt;
      const Vec3 w = Vec3(0, 0, r.yaw_rate) + R_wrist * (tilt.axis * tilt.turn_rate(r.p[2], r.v[2]));
      b.setQToFitTransform(s, Transform(R_wrist * tilt.offset(r.p[2]), r.p));
      b.setUToFitVelocity(s, SimTK::SpatialVec(w, r.v));
    }
    scene.system().realize(s, SimTK::Stage::Velocity);
    ++stats.kinematic_ticks;
  }

  // Largest speed of a free brick.
  double free_brick_speed() const {
    double v = 0.0;
    for (std::size_t j = 0; j < scene.brick_count(); ++j)
      if (free_awake(j)) v = std::max(v, scene.brick(j).getBodyOriginVelocity(state()).norm());
    return v;
  }

  // Integrates to `until`. Where contacts switch on and off the penalty force is not smooth, and
  // a large implicit step across such a switch can pump energy in (a brick let go at rest
  // leaps up). Only gravity speeds up a free brick here, so a brick that gained more speed than
  // gravity can give is a failed step: redo the interval from its start in fast_step chunks.
  void step_dynamics(double until) {
    const double t0 = now();
    const double v0 = free_brick_speed();
    // Time and Y suffice to redo the interval (locks and SceneControl do not change in it); a
    // whole State copy costs as much as several realizations and this runs every 2 ms chunk.
    const SimTK::Vector saved_y = state().getY();
    bool suspicious = false;
    try {
      if (!step_to(until)) return;
      suspicious = !numerical_failure().empty() || free_brick_speed() - v0 > 9.81 * (until - t0) + kSpeedSlack;
    } catch (const std::exception&) {
      suspicious = true;  // retried below; a second exception ends the episode
    }
    if (!suspicious) return;
    // Redo in fast_step chunks; if that is still suspect, once more in chunks a quarter as long.
    for (const double chunk : {scene.config().integrator.fast_step, scene.config().integrator.fast_step / 4}) {
      ++stats.retried_steps;
      State s = state();
      s.updTime() = t0;
      s.updY() = saved_y;
      restart(s);
      bool ok = true;
      while (ok && now() < until - 1e-12) {
        const double t = now();
        const double v = free_brick_speed();
        if (!step_to(std::min(until, t + chunk))) return;
        ok = numerical_failure().empty() && free_brick_speed() - v <= 9.81 * (now() - t) + kSpeedSlack;
      }
      if (ok) return;
    }
    // Still failing: the caller reports the numerical failure, if there is one.
  }

  std::uint64_t total_steps() const { return stats.steps + integ->steps(); }

  // Steps to `until` within what is left of this tick's step budget; false (and a fault) when
  // the budget runs out first.
  bool step_to(double until) {
    const std::uint64_t budget = static_cast<std::uint64_t>(scene.config().integrator.max_steps_per_tick);
    for (std::uint64_t used = total_steps() - tick_first_step; used < budget; used = total_steps() - tick_first_step) {
      // In chunks, so a crawl is caught within a chunk of steps (the crawl guard below).
      if (integ->step_to(until, static_cast<int>(std::min<std::uint64_t>(budget - used, kCrawlCheckSteps))))
        return true;
      if (crawling(cpu_seconds() - tick_cpu_start, window_cpu_seconds(), window_ticks())) return false;
    }
    fault_ = "numerical failure: the integrator took " + std::to_string(budget) + " steps (physics.integrator." +
             "max_steps_per_tick) without finishing the tick at t = " + fmt("%.3f", now()) +
             " s (contact too stiff for the stepper?)";
    return false;
  }

  // ---- crawl guard ----
  // This thread's CPU clock: neither a loaded machine nor other threads (GA evaluation) make a
  // healthy episode look slow.
  static double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  // CPU seconds advance() took in the last kCrawlWindowTicks ticks, this one so far included.
  double window_cpu_seconds() const {
    double sum = cpu_seconds() - tick_cpu_start;
    const std::size_t first = tick_cpu.size() >= kCrawlWindowTicks ? tick_cpu.size() - (kCrawlWindowTicks - 1) : 0;
    for (std::size_t i = first; i < tick_cpu.size(); ++i) sum += tick_cpu[i];
    return sum;
  }
  std::size_t window_ticks() const { return std::min(tick_cpu.size() + 1, kCrawlWindowTicks); }
  // Sets the fault when this tick's integration (`tick` CPU seconds so far) took more than
  // max_tick_cpu_seconds, or the last `ticks` ticks' (`second`) more than max_cpu_seconds.
  // Checked every kCrawlCheckSteps steps and at each tick's end, so a crawl ends after about
  // max_tick_cpu_seconds of CPU time once it collapses into tiny steps (1 by default: 2 s, with
  // the slowdown before, of wall time while the thread has a core to itself), a sustained
  // slowness after about max_cpu_seconds. Two limits because a pile-up after drops among 12
  // bricks costs up to about 2 CPU s in its simulated second but spread over several ticks,
  // while a crawl piles up in one tick. CPU time, not wall time, so
  // that the outcome of an episode does not depend on the machine's load (on this 2-core machine
  // loaded six times over, healthy drop episodes took more than 1 s of wall time per simulated
  // second).
  bool crawling(double tick, double second, std::size_t ticks) {
    const IntegratorConfig& in = scene.config().integrator;
    std::string what;
    if (tick > in.max_tick_cpu_seconds)
      what = "this 0.1 s tick took " + fmt("%.2f", tick) + " s CPU (physics.integrator.max_tick_cpu_seconds " +
             fmt("%g", in.max_tick_cpu_seconds) + ")";
    else if (second > in.max_cpu_seconds)
      what = "the last " + fmt("%.1f", bt::kTickSeconds * static_cast<double>(ticks)) + " s simulated took " +
             fmt("%.2f", second) + " s CPU (physics.integrator.max_cpu_seconds " + fmt("%g", in.max_cpu_seconds) + ")";
    else
      return false;
    fault_ = "numerical failure: the integrator crawls: " + what + " at t = " + fmt("%.3f", now()) + " s, " +
             std::to_string(total_steps() - tick_first_step) +
             " steps in this tick; a contact too stiff for the stepper (physics.contact.stiffness, "
             "physics.integrator.accuracy) or a held brick dragged through others (physics.gripper.carry_height)";
    return true;
  }

  // ---- ticking ----
  void advance() {
    if (!fault_.empty()) return;
    tick_cpu_start = cpu_seconds();
    advance_tick();
    upright_done();
    tick_cpu.push_back(cpu_seconds() - tick_cpu_start);
    if (tick_cpu.size() > kCrawlWindowTicks) tick_cpu.pop_front();
    double second = 0.0;
    for (double c : tick_cpu) second += c;
    stats.slowest_second_cpu = std::max(stats.slowest_second_cpu, second);
    stats.slowest_tick_cpu = std::max(stats.slowest_tick_cpu, tick_cpu.back());
    if (fault_.empty()) crawling(tick_cpu.back(), second, tick_cpu.size());
  }

  void advance_tick() {
    const SceneConfig& cfg = scene.config();
    try {
      const double t_end = now() + bt::kTickSeconds;
      tick_first_step = total_steps();
      while (now() < t_end - 1e-9) {
        double next = t_end;
        if (drop_at) next = std::min(next, std::max(*drop_at, now()));
        if (kinematic_eligible(next)) {
          // Changes made for the stepper (a grasp, a new motion) take effect when it next runs.
          dirty = false;
          if (next > now() + 1e-12) kinematic_advance(next);
        } else {
          if (kinematic || dirty) restart(state());
          dirty = false;
          if (fast) next = std::min(next, now() + cfg.integrator.fast_step);
          if (next > now() + 1e-12) step_dynamics(next);
          if (!fault_.empty()) return;
        }
        if (std::string f = numerical_failure(); !f.empty()) {
          fault_ = f;
          return;
        }
        if (drop_at && now() >= *drop_at - 1e-12) {
          if (scene.control().grasped >= 0) ++stats.drops;
          release();
        }
        fast = any_fast_free_brick();
        if (fast) wake_near_fast_bricks(2.0 * cfg.integrator.fast_step);
        flush();
      }
      put_still_bricks_to_sleep();
    } catch (const std::exception& e) {
      fault_ = std::string("numerical failure: Simbody: ") + e.what();
    }
  }

  bool evaluate(bt::LeafId condition) const {
    if (!fault_.empty()) return false;
    const LiteralBinding& b = literal_bindings[static_cast<std::size_t>(condition)];
    return test_holds(b) != b.negated;
  }

  bool test_holds(const LiteralBinding& b) const {
    const PoseSnapshot s = frozen ? *frozen : snapshot();
    switch (b.test) {
      case GeometricTest::On:
        if (b.other_brick >= 0) return geometry_.on_brick(s, b.brick, b.other_brick);
        return b.place && geometry_.on_place(s, b.brick, *b.place);
      case GeometricTest::Clear:
        if (b.other_brick >= 0) return geometry_.clear_brick(s, b.other_brick);
        return b.place && geometry_.clear_place(s, *b.place);
      case GeometricTest::Holding: return geometry_.holding(s, b.brick);
      case GeometricTest::HandEmpty: return geometry_.hand_empty(s);
      case GeometricTest::Pressed: return geometry_.pressed(s, b.brick);
    }
    return false;
  }

  std::string action_name(bt::LeafId action) const { return grounded.actions[static_cast<std::size_t>(action)].name; }

  Status finish(bt::LeafId action, Status s) {
    if (s != Status::Running) frozen.reset();
    if (s == Status::Success) {
      executed.push_back(action);
      active.reset();
    } else if (s == Status::Failure) {
      last_failure_ = action_name(action) + ": " + active->skill->failure_reason();
      if (active->skill->blocked() && dead_end_.empty()) dead_end_ = last_failure_;
      active.reset();
    }
    return s;
  }

  Status start(bt::LeafId action) {
    if (!fault_.empty()) return Status::Failure;
    // One gripper: a new skill preempts the running one (the executor halts that one after
    // this tick; by then it is gone).
    if (active) stop_active();
    const ActionBind& b = action_bindings[static_cast<std::size_t>(action)];
    std::unique_ptr<Skill> skill;
    switch (b.skill) {
      case SkillKind::Pick: skill = make_pick(b.brick); break;
      case SkillKind::Place: skill = make_place(b.brick, b.support_brick, b.place); break;
      case SkillKind::Press: skill = make_press(b.brick, b.support_brick); break;
    }
    if (disturbances.action_failure_probability > 0.0) {
      const double draw = uniform01(rng);
      const double when = uniform01(rng);
      if (draw < disturbances.action_failure_probability) {
        skill->fail_at(now() + when * skill->nominal_seconds(*this));
        ++stats.random_failures;
      }
    }
    active = Active{action, std::move(skill)};
    return finish(action, active->skill->start(*this));
  }

  Status resume(bt::LeafId action) {
    if (!fault_.empty()) return Status::Failure;
    if (!active || active->action != action) {
      last_failure_ = action_name(action) + ": preempted by another skill";
      return Status::Failure;
    }
    return finish(action, active->skill->update(*this));
  }

  void halt(bt::LeafId action) {
    if (active && active->action == action) stop_active();
  }

  // Halts the running skill. A reactive tree moves on as soon as a skill's effects hold (pick is
  // halted once the brick is held, during the lift): it counts as executed when all its add
  // effects hold.
  void stop_active() {
    const bt::LeafId action = active->action;
    if (fault_.empty()) active->skill->halt(*this);
    active.reset();
    frozen.reset();
    bool achieved = fault_.empty();
    for (model::LiteralId l : grounded.actions[static_cast<std::size_t>(action)].add)
      achieved = achieved && evaluate(l);
    if (achieved) executed.push_back(action);
  }

  // ---- results ----
  // Goal positions implied by the goal's on() literals: a spot's pose, or the support brick's
  // goal (or, without one, actual) position plus one brick height.
  std::vector<std::optional<Vec3>> goal_positions() const {
    const std::size_t n = scene.brick_count();
    std::vector<int> support_brick(n, -1);
    std::vector<const PlaceConfig*> support_place(n, nullptr);
    for (model::LiteralId id : grounded.goal) {
      const LiteralBinding& b = literal_bindings[static_cast<std::size_t>(id)];
      if (b.test != GeometricTest::On || b.brick < 0) continue;
      support_brick[static_cast<std::size_t>(b.brick)] = b.other_brick;
      if (b.place && b.place->kind == PlaceKind::Spot) support_place[static_cast<std::size_t>(b.brick)] = b.place;
    }
    std::vector<std::optional<Vec3>> goal(n);
    auto h = [&](std::size_t i) { return scene.brick_height(static_cast<int>(i)); };
    std::function<std::optional<Vec3>(std::size_t, int)> resolve = [&](std::size_t i,
                                                                       int depth) -> std::optional<Vec3> {
      if (goal[i]) return goal[i];
      if (depth > static_cast<int>(n)) return std::nullopt;  // a cycle in the goal: no pose
      if (support_place[i]) return Vec3(support_place[i]->x, support_place[i]->y, scene.table_z() + h(i) / 2);
      const int s = support_brick[i];
      if (s < 0) return std::nullopt;
      std::optional<Vec3> base = resolve(static_cast<std::size_t>(s), depth + 1);
      if (!base) base = brick_transform(static_cast<std::size_t>(s)).p();
      return *base + Vec3(0, 0, 0.5 * (h(static_cast<std::size_t>(s)) + h(i)));
    };
    for (std::size_t i = 0; i < n; ++i) goal[i] = resolve(i, 0);
    return goal;
  }

  double goal_error_mm() const {
    const auto goal = goal_positions();
    double error = 0.0;
    for (std::size_t i = 0; i < goal.size(); ++i)
      if (goal[i]) error += 1000.0 * (brick_transform(i).p() - *goal[i]).norm();
    return error;
  }

  bool set_brick_pose(const BodyPose& pose) {
    int brick = -1;
    for (std::size_t i = 0; i < scene.brick_count(); ++i)
      if (scene.config().bricks[i].name == pose.name) brick = static_cast<int>(i);
    if (brick < 0 || brick == scene.control().grasped) return false;
    const auto i = static_cast<std::size_t>(brick);
    State s = editable();
    const auto& b = scene.brick(i);
    if (b.isLocked(s)) b.unlock(s);
    for (auto& m : scene.control().merges)
      if (m.below == brick) m.below = -1;
    scene.control().merges[i].below = -1;
    const SimTK::Quaternion q(
        SimTK::Vec4(pose.orientation[0], pose.orientation[1], pose.orientation[2], pose.orientation[3]));
    b.setQToFitTransform(s, Transform(SimTK::Rotation(q), Vec3(pose.position[0], pose.position[1], pose.position[2])));
    b.setUToFitVelocity(s, SimTK::SpatialVec(Vec3(0), Vec3(0)));
    still_ticks[i] = 0;
    restart(s);
    return true;
  }

  std::vector<BodyPose> brick_poses() const {
    std::vector<BodyPose> poses;
    for (std::size_t i = 0; i < scene.brick_count(); ++i) {
      const Transform X = brick_transform(i);
      BodyPose p;
      p.name = scene.config().bricks[i].name;
      for (int k = 0; k < 3; ++k) p.position[k] = X.p()[k];
      const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
      for (int k = 0; k < 4; ++k) p.orientation[k] = q[k];
      poses.push_back(p);
    }
    return poses;
  }

  const model::Grounded& grounded;
  Scene scene;
  Geometry geometry_;
  std::unique_ptr<Stepper> integ;
  bool integ_initialised = false;
  model::Disturbances disturbances;
  std::vector<LiteralBinding> literal_bindings;
  std::vector<ActionBind> action_bindings;

  std::mt19937_64 rng;
  std::string fault_;
  std::string last_failure_;
  std::string dead_end_;        // the first blocked skill failure (Skill::blocked)
  std::deque<double> tick_cpu;  // CPU seconds of the last ticks' advance(), newest last
  double tick_cpu_start = 0.0;  // CPU clock when this tick began
  std::optional<Active> active;
  std::optional<PoseSnapshot> frozen;  // conditions see these poses (SkillHost::freeze_conditions)
  std::vector<model::ActionId> executed;
  std::optional<double> drop_at;
  std::vector<int> still_ticks;
  std::vector<Vec3> last_positions;
  PhysicsStats stats;
  mutable PhysicsStats stats_view;
  bool dirty = false;
  bool fast = false;
  bool kinematic = false;
  std::uint64_t tick_first_step = 0;  // total_steps() when this tick began
  State kinematic_state;
};

PhysicsWorld::PhysicsWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PhysicsWorld::~PhysicsWorld() = default;

PhysicsWorld::Created PhysicsWorld::create(const model::Grounded& grounded) {
  if (!grounded.domain) {
    Created c;
    c.diagnostics.push_back({model::Severity::Error, {}, "the physics world needs the grounded domain"});
    return c;
  }
  SceneConfigResult parsed = parse_scene_config(*grounded.domain);
  if (!parsed.config) {
    Created c;
    c.diagnostics = std::move(parsed.diagnostics);
    return c;
  }
  Created c = create(grounded, *parsed.config);
  c.diagnostics.insert(c.diagnostics.begin(), parsed.diagnostics.begin(), parsed.diagnostics.end());
  return c;
}

PhysicsWorld::Created PhysicsWorld::create(const model::Grounded& grounded, const SceneConfig& config) {
  Created c;
  std::unique_ptr<PhysicsWorld> world(new PhysicsWorld(std::make_unique<Impl>(grounded, config)));
  world->reset(0);
  // Every init literal must hold in the scene; literals that hold but are not in init are
  // worth a warning (the planner would not know about them).
  std::vector<bool> in_init(grounded.literals.size(), false);
  const std::string file = grounded.domain ? grounded.domain->file : std::string();
  for (model::LiteralId id : grounded.init) {
    in_init[static_cast<std::size_t>(id)] = true;
    if (!world->evaluate(id)) {
      // The location of the literal in the domain's init: list.
      const model::Atom& atom = grounded.literals[static_cast<std::size_t>(id)];
      model::SourceLoc loc = atom.loc;
      if (grounded.domain)
        for (const model::Atom& a : grounded.domain->init)
          if (a == atom) loc = a.loc;
      if (loc.file.empty()) loc.file = file;
      c.diagnostics.push_back({model::Severity::Error, loc,
                               "init literal " + grounded.literal_names[static_cast<std::size_t>(id)] +
                                   " does not hold in the physics scene (check physics.bricks start poses)"});
    }
  }
  for (std::size_t id = 0; id < grounded.literals.size(); ++id)
    if (!in_init[id] && world->evaluate(static_cast<bt::LeafId>(id)))
      c.diagnostics.push_back(
          {model::Severity::Warning,
           {file, 0, 0},
           "literal " + grounded.literal_names[id] + " holds in the initial physics scene but is not in init"});
  if (!model::has_errors(c.diagnostics)) c.world = std::move(world);
  return c;
}

void PhysicsWorld::reset(std::uint64_t seed) { impl_->reset(seed); }
std::string PhysicsWorld::fault() const { return impl_->fault_; }
std::string PhysicsWorld::dead_end() const { return impl_->dead_end_; }
bool PhysicsWorld::at_rest() const {
  for (std::size_t i = 0; i < impl_->scene.brick_count(); ++i)
    if (impl_->free_awake(i) && static_cast<int>(i) != impl_->scene.control().pushed) return false;
  return true;
}

void PhysicsWorld::report(EpisodeResult& result) const {
  result.executed_actions.clear();
  for (model::ActionId a : impl_->executed) result.executed_actions.push_back(impl_->action_name(a));
  result.unmet_goals.clear();
  for (model::LiteralId g : impl_->grounded.goal)
    if (!impl_->evaluate(g)) result.unmet_goals.push_back(impl_->grounded.literal_names[static_cast<std::size_t>(g)]);
  result.goal_error_mm = impl_->goal_error_mm();
  result.final_poses = impl_->brick_poses();
  const bool tree_failed = result.outcome == Outcome::Failure || result.tree_failures > 0;
  const bool named = result.reason.rfind("unrecoverable: ", 0) == 0;  // names the failure already
  if (tree_failed && !named && !impl_->last_failure_.empty())
    result.reason += " (last skill failure: " + impl_->last_failure_ + ")";
  // Where the bricks of unmet on() goals came to rest: every failure names its outcome.
  if (result.outcome != Outcome::Success && result.outcome != Outcome::Error) {
    const PoseSnapshot s = impl_->snapshot();
    std::vector<bool> told(impl_->scene.brick_count(), false);
    std::string where;
    for (model::LiteralId g : impl_->grounded.goal) {
      const Impl::LiteralBinding& b = impl_->literal_bindings[static_cast<std::size_t>(g)];
      if (b.test != GeometricTest::On || b.brick < 0 || told[static_cast<std::size_t>(b.brick)] || impl_->evaluate(g))
        continue;
      told[static_cast<std::size_t>(b.brick)] = true;
      where += (where.empty() ? "" : "; ") + impl_->geometry_.describe(s, b.brick);
    }
    if (!where.empty()) result.reason += " [" + where + "]";
  }
}

bool PhysicsWorld::evaluate(bt::LeafId condition) { return impl_->evaluate(condition); }
Status PhysicsWorld::start(bt::LeafId action) { return impl_->start(action); }
Status PhysicsWorld::resume(bt::LeafId action) { return impl_->resume(action); }
void PhysicsWorld::halt(bt::LeafId action) { impl_->halt(action); }
void PhysicsWorld::advance() { impl_->advance(); }

void PhysicsWorld::set_disturbances(const model::Disturbances& d) { impl_->disturbances = d; }
const model::Disturbances& PhysicsWorld::disturbances() const { return impl_->disturbances; }
const SceneConfig& PhysicsWorld::config() const { return impl_->scene.config(); }
double PhysicsWorld::time() const { return impl_->now(); }
std::vector<BodyPose> PhysicsWorld::brick_poses() const { return impl_->brick_poses(); }
PhysicsWorld::GripperPose PhysicsWorld::gripper_pose() const {
  const SimTK::State& st = impl_->state();
  const SimTK::Vec3 p = impl_->scene.carriage().getQ(st);  // the grasp point, as in snapshot()
  return {{p[0], p[1], p[2]}, impl_->scene.wrist().getAngle(st), impl_->scene.control().grasped};
}
bool PhysicsWorld::set_brick_pose(const BodyPose& pose) { return impl_->set_brick_pose(pose); }
std::vector<model::LiteralId> PhysicsWorld::failing(const std::vector<model::LiteralId>& literals) {
  std::vector<model::LiteralId> out;
  for (model::LiteralId l : literals)
    if (!impl_->evaluate(l)) out.push_back(l);
  return out;
}
const std::string& PhysicsWorld::last_failure() const { return impl_->last_failure_; }
const PhysicsStats& PhysicsWorld::stats() const {
  PhysicsStats& v = impl_->stats_view;
  v = impl_->stats;
  v.steps = impl_->total_steps();
  v.realizations += impl_->integ->realizations();
  return v;
}
double PhysicsWorld::goal_error_mm() const { return impl_->goal_error_mm(); }

}  // namespace btforge::sim::physics
