// The physics world's tick loop and its World interface (physics_world.hpp): conditions
// evaluated on the bindings (binding.hpp), skills started, resumed and halted, reset from a seed,
// one 0.1 s tick advanced (fast-forwarded, fast_forward.cpp, or integrated, integration.cpp,
// between drops, then still bricks put to sleep, sleeping.cpp, and the crawl guard asked,
// crawl_guard.hpp), and the results an episode reports. The public PhysicsWorld forwards to its
// Impl (physics_world_impl.hpp lists where the rest of it lives). Called by sim::run_episode
// (btforge/sim/episode.hpp) through bt::Executor, the CLI and the viewer.
#include "btforge/sim/physics/physics_world.hpp"

#include <algorithm>
#include <exception>

#include <Simbody.h>

#include "btforge/model/state.hpp"
#include "btforge/sim/physics/goal_poses.hpp"
#include "btforge/sim/physics/physics_world_impl.hpp"

namespace btforge::sim::physics {

using bt::Status;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

PhysicsWorld::Impl::Impl(const model::Grounded& g, const SceneConfig& c)
    : grounded(g), scene(c), geometry_(scene.config()) {
  // The stepper stops exactly at the times we ask for: a step never runs past a tick, a drop
  // or a fast-motion chunk, which is what keeps a falling brick from tunnelling.
  integ = make_stepper(scene.system(), scene.config().integrator);
  if (g.domain) draws.probabilities = g.domain->disturbances;
  bindings = bind(grounded, scene.config());
}

// ---- episode state ----
void PhysicsWorld::Impl::reset(std::uint64_t seed) {
  scene.control() = scene.initial_control();
  draws.reset(seed);
  fault_.clear();
  last_failure_.clear();
  dead_end_.clear();
  crawl_guard.reset();
  active.reset();
  pending.clear();
  refused.clear();
  frozen.reset();
  executed.clear();
  stillness.reset(scene.brick_count());
  dropped.assign(scene.brick_count(), std::nullopt);
  fast = false;
  dirty = false;
  restart(scene.initial_state());
  stats = PhysicsStats{};  // after the restart, which adds the last episode's counts
}

// ---- ticking ----
// One 0.1 s tick, its work counted by the crawl guard; a brick turned upright in the lift stays so.
void PhysicsWorld::Impl::advance() {
  if (!fault_.empty()) return;
  if (active) active->absorbs_halt = false;
  if (!pending.empty()) begin_pending();
  crawl_guard.begin_tick(total_realizations());
  advance_tick();
  upright_done();
  note_drop_rests();
  const CrawlGuard::Closed c = crawl_guard.end_tick(total_realizations());
  stats.slowest_second_realizations = std::max(stats.slowest_second_realizations, c.second);
  stats.slowest_tick_realizations = std::max(stats.slowest_tick_realizations, c.tick);
  if (fault_.empty()) crawling(c.tick, c.second, c.ticks);
}

// Up to the tick's end in intervals that end at a drop or, while a brick moves fast, after
// fast_step: each fast-forwarded or integrated, then checked; then a due drop is made and the
// sleeping bricks a fast one may hit are woken. At the end, the bricks that kept still sleep.
void PhysicsWorld::Impl::advance_tick() {
  const SceneConfig& cfg = scene.config();
  try {
    const double t_end = now() + bt::kTickSeconds;
    tick_first_step = total_steps();
    while (now() < t_end - 1e-9) {
      double next = t_end;
      if (draws.drop_at()) next = std::min(next, std::max(*draws.drop_at(), now()));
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
      note_drop_landings();
      drop_if_due();
      fast = any_fast_free_brick();
      if (fast) wake_near_fast_bricks(2.0 * cfg.integrator.fast_step);
      flush();
    }
    put_still_bricks_to_sleep();
  } catch (const std::exception& e) {
    fault_ = std::string("numerical failure: Simbody: ") + e.what();
  }
}

// ---- conditions and skills (bt::World) ----
bool PhysicsWorld::Impl::evaluate(bt::LeafId condition) const {
  if (!fault_.empty()) return false;
  const BoundLiteral& b = bindings.literals[condition];
  return test_holds(b, geometry_, frozen ? *frozen : snapshot()) != b.negated;
}

std::string PhysicsWorld::Impl::action_name(bt::LeafId action) const { return grounded.action(action).name; }

Status PhysicsWorld::Impl::finish(bt::LeafId action, Status s) {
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

// C1: the grounded preconditions, on what the tree sees (frozen poses during a sub-motion).
bool PhysicsWorld::Impl::preconditions_hold(bt::LeafId action) {
  for (model::LiteralId l : grounded.action(action).pre)
    if (!evaluate(l)) {
      // A skill's own failure reason stays: it says more than the note of a refused start.
      const bool note_only = last_failure_.empty() || last_failure_.find(": precondition ") != std::string::npos;
      if (note_only)
        last_failure_ = action_name(action) + ": precondition " + grounded.literal_name(l) + " does not hold";
      return false;
    }
  return true;
}

// The action contract (docs/ARCHITECTURE.md): a refused start changes nothing (C1); a passing
// one never stops the running skill (C2: the executor halts it at the end of the tick if the
// tick did not reach it) but waits until advance(), where it begins if the gripper is free.
Status PhysicsWorld::Impl::start(bt::LeafId action) {
  if (!fault_.empty()) return Status::Failure;
  if (!preconditions_hold(action)) return Status::Failure;
  const BoundAction& b = bindings.actions[action];
  std::unique_ptr<Skill> skill;
  switch (b.skill) {
    case SkillKind::Pick: skill = make_pick(b.brick); break;
    case SkillKind::Place: skill = make_place(b.brick, b.support_brick, b.place); break;
    case SkillKind::Press: skill = make_press(b.brick, b.support_brick); break;
  }
  maybe_fail(*skill);
  refused.erase(std::remove(refused.begin(), refused.end(), action), refused.end());
  // The same ground action started at another node restarts it: the halt of the node it ran
  // at, at the end of this tick, must not cancel the new run.
  bool restart = false;
  if (active && active->action == action) {
    stop_active();
    restart = true;
  }
  for (auto it = pending.begin(); it != pending.end(); ++it)
    if (it->action == action) {
      restart = restart || it->absorbs_halt;
      pending.erase(it);
      break;
    }
  pending.push_back(Active{action, std::move(skill), restart});
  return Status::Running;
}

// The first action started this tick begins when no skill runs any more; the rest fail.
void PhysicsWorld::Impl::begin_pending() {
  std::vector<Active> starting;
  starting.swap(pending);
  for (Active& p : starting) {
    if (active) {
      last_failure_ = action_name(p.action) + ": one agent: " + action_name(active->action) + " is running";
      refused.push_back(p.action);
      continue;
    }
    active = std::move(p);
    const bt::LeafId action = active->action;
    const Status s = active->skill->start(*this);
    if (s == Status::Failure) {
      finish(action, s);
      refused.push_back(action);
    }
  }
}

Status PhysicsWorld::Impl::resume(bt::LeafId action) {
  if (!fault_.empty()) return Status::Failure;
  if (auto it = std::find(refused.begin(), refused.end(), action); it != refused.end()) {
    refused.erase(it);
    return Status::Failure;
  }
  for (const Active& p : pending)
    if (p.action == action) return Status::Running;
  if (!active || active->action != action) {
    last_failure_ = action_name(action) + ": not running (halted)";
    return Status::Failure;
  }
  return finish(action, active->skill->update(*this));
}

void PhysicsWorld::Impl::halt(bt::LeafId action) {
  for (auto it = pending.begin(); it != pending.end(); ++it)
    if (it->action == action) {
      if (it->absorbs_halt)
        it->absorbs_halt = false;
      else
        pending.erase(it);
      return;
    }
  refused.erase(std::remove(refused.begin(), refused.end(), action), refused.end());
  if (!active || active->action != action) return;
  if (active->absorbs_halt) {
    active->absorbs_halt = false;
    return;
  }
  stop_active();
}

// Halts the running skill. A reactive tree moves on as soon as a skill's effects hold (pick is
// halted once the brick is held, during the lift): it counts as executed when all its add
// effects hold.
void PhysicsWorld::Impl::stop_active() {
  const bt::LeafId action = active->action;
  if (fault_.empty()) active->skill->halt(*this);
  active.reset();
  frozen.reset();
  bool achieved = fault_.empty();
  for (model::LiteralId l : grounded.action(action).add) achieved = achieved && evaluate(l);
  if (achieved) executed.push_back(action);
}

// ---- results ----
std::vector<Vec3> PhysicsWorld::Impl::brick_positions() const {
  std::vector<Vec3> positions;
  positions.reserve(scene.brick_count());
  for (std::size_t i = 0; i < scene.brick_count(); ++i) positions.push_back(brick_transform(i).p());
  return positions;
}

double PhysicsWorld::Impl::goal_error_mm() const {
  return physics::goal_error_mm(bindings.literals, grounded.goal, scene.config(), brick_positions());
}

bool PhysicsWorld::Impl::set_brick_pose(const BodyPose& pose) {
  int brick = -1;
  for (std::size_t i = 0; i < scene.brick_count(); ++i)
    if (scene.config().bricks[i].name == pose.name) brick = static_cast<int>(i);
  if (brick < 0 || brick == scene.control().grasped) return false;
  const std::size_t i = bt::to_index(brick);
  State s = editable();
  const auto& b = scene.brick(i);
  if (b.isLocked(s)) b.unlock(s);
  for (auto& m : scene.control().merges)
    if (m.below == brick) m.below = -1;
  scene.control().merges[brick].below = -1;
  const SimTK::Quaternion q(
      SimTK::Vec4(pose.orientation[0], pose.orientation[1], pose.orientation[2], pose.orientation[3]));
  b.setQToFitTransform(s, Transform(SimTK::Rotation(q), Vec3(pose.position[0], pose.position[1], pose.position[2])));
  b.setUToFitVelocity(s, SimTK::SpatialVec(Vec3(0), Vec3(0)));
  stillness.restart(i);
  restart(s);
  return true;
}

std::vector<BodyPose> PhysicsWorld::Impl::brick_poses() const {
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

// ---- PhysicsWorld ----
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
  bt::IdVector<bool, model::LiteralId> in_init(grounded.literals.size(), false);
  const std::string file = grounded.domain ? grounded.domain->file : std::string();
  for (model::LiteralId id : grounded.init) {
    in_init[id] = true;
    if (!world->evaluate(id)) {
      // The location of the literal in the domain's init: list.
      const model::Atom& atom = grounded.literal(id);
      model::SourceLoc loc = atom.loc;
      if (grounded.domain)
        for (const model::Atom& a : grounded.domain->init)
          if (a == atom) loc = a.loc;
      if (loc.file.empty()) loc.file = file;
      c.diagnostics.push_back({model::Severity::Error, loc,
                               "init literal " + grounded.literal_name(id) +
                                   " does not hold in the physics scene (check physics.bricks start poses)"});
    }
  }
  for (model::LiteralId id = 0; id < static_cast<model::LiteralId>(grounded.literals.size()); ++id)
    if (!in_init[id] && world->evaluate(id))
      c.diagnostics.push_back(
          {model::Severity::Warning,
           {file, 0, 0},
           "literal " + grounded.literal_name(id) + " holds in the initial physics scene but is not in init"});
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

bool PhysicsWorld::quiescent() const {
  return !impl_->active && impl_->pending.empty() && impl_->refused.empty() && !impl_->draws.drop_at() && at_rest();
}

void PhysicsWorld::report(EpisodeResult& result) const {
  result.executed_actions.clear();
  for (std::size_t i = 0; i < impl_->executed.size() && i < kListedActions; ++i)
    result.executed_actions.push_back(impl_->action_name(impl_->executed[i]));
  result.executed_count = impl_->executed.size();
  result.action_cost = model::executed_cost(impl_->grounded, impl_->executed);
  result.unmet_goals.clear();
  for (model::LiteralId g : impl_->grounded.goal)
    if (!impl_->evaluate(g)) result.unmet_goals.push_back(impl_->grounded.literal_name(g));
  result.goal_error_mm = impl_->goal_error_mm();
  result.final_poses = impl_->brick_poses();
  const bool tree_failed = result.outcome == Outcome::Failure || result.tree_failures > 0;
  const bool named = result.reason.rfind("unrecoverable: ", 0) == 0;  // names the failure already
  if (tree_failed && !named && !impl_->last_failure_.empty()) {
    // A success has no reason of its own: the failure it got over is the whole reason.
    if (result.outcome == Outcome::Success)
      result.reason = "recovered from a failure of " + impl_->last_failure_;
    else
      result.reason += (result.reason.empty() ? "" : " ") + ("(last skill failure: " + impl_->last_failure_ + ")");
  }
  // Where the bricks of unmet on() goals came to rest: every failure names its outcome.
  if (result.outcome != Outcome::Success && result.outcome != Outcome::Error) {
    const PoseSnapshot s = impl_->snapshot();
    PerBrick<bool> told(impl_->scene.brick_count(), false);
    std::string where;
    for (model::LiteralId g : impl_->grounded.goal) {
      const BoundLiteral& b = impl_->bindings.literals[g];
      if (b.test != GeometricTest::On || b.brick < 0 || told[b.brick] || impl_->evaluate(g)) continue;
      told[b.brick] = true;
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

void PhysicsWorld::set_disturbances(const model::Disturbances& d) { impl_->draws.probabilities = d; }
const model::Disturbances& PhysicsWorld::disturbances() const { return impl_->draws.probabilities; }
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
  v.unsolved_steps += impl_->integ->redone_calls();
  return v;
}
double PhysicsWorld::goal_error_mm() const { return impl_->goal_error_mm(); }

}  // namespace btforge::sim::physics
