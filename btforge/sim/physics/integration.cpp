// How the physics world drives its stepper (stepper.hpp): restarts after discontinuous changes,
// steps within the tick's step budget (checked by the crawl guard, crawl_guard.hpp), the redo of
// an interval whose step looks wrong, and the numerical-failure check of the state. Called from
// the tick loop (physics_world.cpp) and from every edit of the scene (skill_host.cpp,
// sleeping.cpp, disturbances.cpp).
#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>
#include <vector>

#include "btforge/sim/number_text.hpp"
#include "btforge/sim/physics/physics_world_impl.hpp"

namespace btforge::sim::physics {

using SimTK::State;

namespace {

constexpr double kMaxBrickSpeed = 5.0;         // m/s: faster is a numerical failure
constexpr double kMaxBrickSpin = 1000.0;       // rad/s
constexpr double kEnergySlackHeight = 1.0e-3;  // m: energy gain, as a fall of the free bricks, before a step is redone

}  // namespace

void PhysicsWorld::Impl::restart(const State& s) {
  if (integ_initialised) {
    stats.steps += integ->steps();
    stats.realizations += integ->realizations();
    stats.unsolved_steps += integ->redone_calls();
    ++stats.reinitialisations;
  }
  // While a free brick moves fast (a drop's flight and tumble), an empty hand that pushes
  // nothing touches no brick (no force couples the gripper to a brick then), so it follows its
  // reference exactly, as in the kinematic fast-forward, instead of being integrated: CPodes'
  // difference-quotient Jacobian takes one realization per variable, and the gripper's 8 were 8
  // of 21 while a dropped brick tumbled alone. Not at every restart with an empty hand: so
  // prescribed into the descent onto a brick, the grasp after it crawled (towers4x3 bench seed
  // 307 episode 94: 80,247 realizations in one tick of the lift against 7,801), not understood.
  // The reference is read live: a new motion from rest needs no restart (skill_host.cpp move_to).
  if (fast && scene.control().grasped < 0 && scene.control().pushed < 0) {
    integ->set_prescribed({scene.carriage().getMobilizedBodyIndex(), scene.wrist().getMobilizedBodyIndex()},
                          [this](State& st) { follow_reference(st); });
  } else {
    integ->set_prescribed({}, nullptr);
  }
  // The forces read SceneControl, which lives outside the State: recompute them.
  State copy = s;
  copy.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
  integ->initialize(copy);
  integ_initialised = true;
  kinematic = false;
  dirty = false;
}

// The gripper at its reference for the State's time (q and u; the held brick is not moved).
void PhysicsWorld::Impl::follow_reference(State& s) const {
  const GripperPath::Reference r = scene.control().path.at(s.getTime());
  scene.carriage().setQ(s, r.p);
  scene.carriage().setU(s, r.v);
  scene.wrist().setQ(s, r.yaw);
  scene.wrist().setU(s, r.yaw_rate);
}

std::string PhysicsWorld::Impl::numerical_failure() const {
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

// Integrates to `until`. Where contacts switch on and off the penalty force is not smooth (the
// face of least overlap changes, and the force with it, when a brick tips over an edge), and
// such a switch can pump energy in: a brick let go at rest leaps up, a brick tipping over a
// tower's edge at 3 cm/s flew off at 1 m/s and 100 rad/s. Contact only dissipates, so free
// bricks that gained mechanical energy (kinetic, spin included, plus gravitational) over an
// interval mark a failed step: redo the interval from its start in fast_step chunks.
void PhysicsWorld::Impl::step_dynamics(double until) {
  const double t0 = now();
  const double e0 = free_brick_energy(state());
  // Time and Y suffice to redo the interval (locks and SceneControl do not change in it); a
  // whole State copy costs as much as several realizations and this runs every 2 ms chunk.
  const SimTK::Vector saved_y = state().getY();
  bool suspicious = false;
  bool gained_only = false;
  try {
    if (!step_to(until)) return;
    const bool failed = !numerical_failure().empty();
    suspicious = failed || free_brick_energy(state()) > e0 + energy_slack();
    gained_only = suspicious && !failed;
  } catch (const std::exception&) {
    suspicious = true;  // retried below; a second exception ends the episode
  }
  if (!suspicious) return;
  // An interval of one fast_step chunk that gained energy would be redone as the same chunk
  // with a fresh CPodes, and measured, that gained again in 24 of 27 such redos (towers4x3 and
  // mixed16, bench seeds 7 and 307), at the interval's work again with 3-4 bricks awake: take
  // the gain out at once (the gain removal only slows bricks, so the 3 others lose a little
  // speed they might have kept).
  if (gained_only && until - t0 <= scene.config().integrator.fast_step + 1e-12) {
    remove_gained_energy(t0, saved_y);
    return;
  }
  // Redo in fast_step chunks, and after a blow-up once more in chunks a quarter as long (a
  // stiff contact needs them). A chunk that still gains energy is a contact switch the stepper
  // cannot resolve (smaller chunks did not help, and tripled the cost): its gain is taken out,
  // each brick with more energy than at the chunk's start slowed to that (a safety net: it kept
  // a 6 g brick from being thrown across the table by a pile-up among 12 bricks).
  for (const double chunk : {scene.config().integrator.fast_step, scene.config().integrator.fast_step / 4}) {
    ++stats.retried_steps;
    State s = state();
    s.updTime() = t0;
    s.updY() = saved_y;
    restart(s);
    bool ok = true;
    while (ok && now() < until - 1e-12) {
      const double t = now();
      const double e = free_brick_energy(state());
      const SimTK::Vector y = state().getY();
      if (!step_to(std::min(until, t + chunk))) return;
      ok = numerical_failure().empty();
      if (ok && free_brick_energy(state()) > e + energy_slack()) remove_gained_energy(t, y);
    }
    if (ok) return;
  }
  // Still blowing up: the caller reports it.
}

// Kinetic energy (translation and spin) plus m g z of brick i.
double PhysicsWorld::Impl::brick_energy(std::size_t i, const State& st) const {
  const auto& b = scene.brick(i);
  const double m = scene.config().bricks[i].mass;
  const SimTK::Vec3 h = scene.half_size(static_cast<int>(i));
  const SimTK::Vec3 w = ~b.getBodyRotation(st) * b.getBodyAngularVelocity(st);  // in the brick's axes
  const double spin = m / 3.0 *
                      ((h[1] * h[1] + h[2] * h[2]) * w[0] * w[0] + (h[0] * h[0] + h[2] * h[2]) * w[1] * w[1] +
                       (h[0] * h[0] + h[1] * h[1]) * w[2] * w[2]);
  return 0.5 * m * b.getBodyOriginVelocity(st).normSqr() + 0.5 * spin + m * 9.81 * b.getBodyOriginLocation(st)[2];
}

// Of the free bricks (awake, neither held nor pushed: the gripper does work on those).
double PhysicsWorld::Impl::free_brick_energy(const State& st) const {
  double e = 0.0;
  for (std::size_t i = 0; i < scene.brick_count(); ++i)
    if (free_awake(i) && static_cast<int>(i) != scene.control().pushed) e += brick_energy(i, st);
  return e;
}

// What an interval may seem to gain: the energy the penalty springs held at its start and give
// back, a millimetre's fall of the lightest free brick, so resting and landing bricks never
// count. It was a millimetre's fall of every free brick: a 1.5 g brick that struck a tower's
// corner spinning leapt from 0.4 to 0.7 m/s, a gain of 0.17 J/kg (mixed16, bench seed 101,
// episode 21), and the heavier awake bricks' share of the slack hid it.
double PhysicsWorld::Impl::energy_slack() const {
  double m = 0.0;
  for (std::size_t i = 0; i < scene.brick_count(); ++i)
    if (free_awake(i)) m = m > 0.0 ? std::min(m, scene.config().bricks[i].mass) : scene.config().bricks[i].mass;
  return m * 9.81 * kEnergySlackHeight;
}

void PhysicsWorld::Impl::remove_gained_energy(double t0, const SimTK::Vector& y0) {
  State before = state();
  before.updTime() = t0;
  before.updY() = y0;
  scene.system().realize(before, SimTK::Stage::Velocity);
  // Read every velocity first, then write: after a write the velocity cache is stale.
  std::vector<std::pair<std::size_t, SimTK::SpatialVec>> slowed;
  const double slack_per_kg = 9.81 * kEnergySlackHeight;
  for (std::size_t i = 0; i < scene.brick_count(); ++i) {
    if (!free_awake(i) || static_cast<int>(i) == scene.control().pushed) continue;
    const double m = scene.config().bricks[i].mass;
    const double potential = m * 9.81 * scene.brick(i).getBodyOriginLocation(state())[2];
    const double kinetic = brick_energy(i, state()) - potential;
    const double allowed = std::max(0.0, brick_energy(i, before) + m * slack_per_kg - potential);
    if (kinetic > allowed)
      slowed.emplace_back(i, std::sqrt(allowed / kinetic) * scene.brick(i).getBodyVelocity(state()));
  }
  if (slowed.empty()) return;
  State s = state();
  for (const auto& [i, V] : slowed) scene.brick(i).setUToFitVelocity(s, V);
  ++stats.slowed_bricks;
  restart(s);
}

// Steps to `until` within what is left of this tick's step budget; false (and a fault) when
// the budget runs out first.
bool PhysicsWorld::Impl::step_to(double until) {
  const std::uint64_t budget = static_cast<std::uint64_t>(scene.config().integrator.max_steps_per_tick);
  for (std::uint64_t used = total_steps() - tick_first_step; used < budget; used = total_steps() - tick_first_step) {
    // In chunks, so a crawl is caught within a chunk of steps.
    if (integ->step_to(until, static_cast<int>(std::min<std::uint64_t>(budget - used, CrawlGuard::kCheckSteps))))
      return true;
    const std::uint64_t work = total_realizations();
    if (crawling(crawl_guard.tick_work(work), crawl_guard.window_work(work), crawl_guard.window_ticks())) return false;
  }
  fault_ = "numerical failure: the integrator took " + std::to_string(budget) + " steps (physics.integrator." +
           "max_steps_per_tick) without finishing the tick at t = " + fmt("%.3f", now()) +
           " s (contact too stiff for the stepper?)";
  return false;
}

bool PhysicsWorld::Impl::crawling(std::uint64_t tick, std::uint64_t second, std::size_t ticks) {
  std::string f = CrawlGuard::check(tick, second, ticks, scene.config().integrator, now());
  if (f.empty()) return false;
  fault_ = std::move(f);
  return true;
}

}  // namespace btforge::sim::physics
