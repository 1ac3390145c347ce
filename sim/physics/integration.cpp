// How the physics world drives its stepper (stepper.hpp): restarts after discontinuous changes,
// steps within the tick's step budget (checked by the crawl guard, crawl_guard.hpp), the redo of
// an interval whose step looks wrong, and the numerical-failure check of the state. Called from
// the tick loop (physics_world.cpp) and from every edit of the scene (skill_host.cpp,
// sleeping.cpp, disturbances.cpp).
#include <algorithm>
#include <exception>
#include <utility>
#include <vector>

#include "sim/physics/number_text.hpp"
#include "sim/physics/physics_world_impl.hpp"

namespace btforge::sim::physics {

using SimTK::State;

namespace {

constexpr double kMaxBrickSpeed = 5.0;    // m/s: faster is a numerical failure
constexpr double kMaxBrickSpin = 1000.0;  // rad/s
constexpr double kSpeedSlack = 0.1;       // m/s: speed-gain slack before a step is redone

}  // namespace

void PhysicsWorld::Impl::restart(const State& s) {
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

// Integrates to `until`. Where contacts switch on and off the penalty force is not smooth, and
// a large implicit step across such a switch can pump energy in (a brick let go at rest
// leaps up). Only gravity speeds up a free brick here, so a brick that gained more speed than
// gravity can give is a failed step: redo the interval from its start in fast_step chunks.
void PhysicsWorld::Impl::step_dynamics(double until) {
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
  // Still failing. A blow-up is the caller's to report; otherwise the energy a contact switch
  // pumped in is taken out again: a brick faster (or spinning faster) than gravity could have
  // made it since t0 is slowed to that (a safety net: it kept a 6 g brick from being thrown
  // across the table by a pile-up among 12 bricks).
  if (numerical_failure().empty()) remove_gained_speed(t0, saved_y);
}

// A brick's speed measure: its centre's speed plus its rim's speed from spinning.
double PhysicsWorld::Impl::brick_speed(std::size_t i, const State& st) const {
  const auto& b = scene.brick(i);
  return b.getBodyOriginVelocity(st).norm() +
         b.getBodyAngularVelocity(st).norm() * scene.half_size(static_cast<int>(i)).norm();
}

void PhysicsWorld::Impl::remove_gained_speed(double t0, const SimTK::Vector& y0) {
  State before = state();
  before.updTime() = t0;
  before.updY() = y0;
  scene.system().realize(before, SimTK::Stage::Velocity);
  // Read every velocity first, then write: after a write the velocity cache is stale.
  std::vector<std::pair<std::size_t, SimTK::SpatialVec>> slowed;
  for (std::size_t i = 0; i < scene.brick_count(); ++i) {
    if (!free_awake(i)) continue;
    const double allowed = brick_speed(i, before) + 9.81 * (now() - t0) + kSpeedSlack;
    const double speed = brick_speed(i, state());
    if (speed > allowed) slowed.emplace_back(i, (allowed / speed) * scene.brick(i).getBodyVelocity(state()));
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
