// A contact too stiff for the implicit stepper must end the episode as a numerical failure
// within the per-tick step budget (physics.integrator.max_steps_per_tick) or, with the default
// settings, within 2 s (the crawl guard, physics.integrator.max_cpu_seconds), not crawl for hours.
#include <gtest/gtest.h>

#include <time.h>

#include <chrono>

#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using StepBudgetTest = Tower3PhysicsTest;

sim::EpisodeResult run_tower(sim::physics::PhysicsWorld& world, const PhysicsDomain& tower) {
  sim::EpisodeOptions options;
  options.seed = 1;
  options.max_ticks = 300;
  return sim::run_episode(tower.tree(tower_genome()), world, options, tower.domain.cost);
}

TEST_F(StepBudgetTest, AStepperThatCrawlsEndsTheEpisodeAsAnErrorNamingTheBudget) {
  sim::physics::SceneConfig stiff = tower->config;
  stiff.contact.stiffness = 1.0e7;  // 10^3 times the shipped contact: CPodes needs tiny steps
  stiff.integrator.max_steps_per_tick = 2000;
  stiff.integrator.max_cpu_seconds = 1e6;  // the step budget, not the crawl guard, is under test
  stiff.integrator.max_tick_cpu_seconds = 1e6;
  auto world = tower->world(&stiff);
  const auto r = run_tower(*world, *tower);
  EXPECT_EQ(r.outcome, sim::Outcome::Error) << r.reason;
  EXPECT_NE(r.reason.find("max_steps_per_tick"), std::string::npos) << r.reason;
  // The budget is per tick: no tick took more steps than it allows (plus the one that ran over).
  EXPECT_LE(world->stats().steps, static_cast<std::uint64_t>(r.ticks) * 2001) << r.reason;
}

TEST_F(StepBudgetTest, TheShippedSceneStaysWellInsideTheBudget) {
  sim::physics::SceneConfig tight = tower->config;
  tight.integrator.max_steps_per_tick = 500;  // the tower without drops needs about 30 a tick at most
  auto world = tower->world(&tight);
  const auto r = run_tower(*world, *tower);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Issue 13: "an episode whose integration crawls ends within 2 s of wall time as a numerical
// failure naming the cause and the key to change". Nothing but the contact is changed: the
// default guard must do it. (At stiffness 1e7 the tower's episode crawls at t = 9.3 s, about
// 20,000 steps per tick, below the default step budget, so the per-tick CPU-time guard ends it.)
TEST_F(StepBudgetTest, WithTheDefaultsACrawlEndsWithinTwoSecondsNamingTheCauseAndTheKey) {
  ASSERT_EQ(tower->config.integrator.max_tick_cpu_seconds, sim::physics::IntegratorConfig{}.max_tick_cpu_seconds);
  ASSERT_EQ(tower->config.integrator.max_cpu_seconds, sim::physics::IntegratorConfig{}.max_cpu_seconds);
  ASSERT_EQ(tower->config.integrator.max_steps_per_tick, sim::physics::IntegratorConfig{}.max_steps_per_tick);
  sim::physics::SceneConfig stiff = tower->config;
  stiff.contact.stiffness = 1.0e7;
  auto world = tower->world(&stiff);
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  const auto r = run_tower(*world, *tower);
  const double cpu = thread_cpu_seconds() - cpu_start;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  EXPECT_EQ(r.outcome, sim::Outcome::Error) << r.reason;
  EXPECT_NE(r.reason.find("crawls"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("physics.integrator.max_tick_cpu_seconds"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("physics.contact.stiffness"), std::string::npos) << r.reason;  // the likely cause
  // The guard measures this thread's CPU time, so that a loaded machine does not end healthy
  // episodes: 2 s of CPU time, and of wall time while the thread has a core to itself. (The
  // integration slows down over a few ticks before it collapses: about 0.8 s CPU, then the
  // collapsing tick is ended at max_tick_cpu_seconds.)
  EXPECT_LT(cpu, 2.0) << "wall " << wall << " s";
  if (cpu > 0.75 * wall) {
    EXPECT_LT(wall, 2.0) << "CPU " << cpu << " s";
  }
}

// The sliding window: a simulated second whose ticks each stay under the per-tick limit but add
// up to more than max_cpu_seconds ends the episode too, naming that key.
TEST_F(StepBudgetTest, ASimulatedSecondOverItsBudgetEndsTheEpisodeNamingTheKey) {
  sim::physics::SceneConfig stiff = tower->config;
  stiff.contact.stiffness = 1.0e7;
  stiff.integrator.max_tick_cpu_seconds = 1e6;  // the window, not the per-tick limit, is under test
  stiff.integrator.max_cpu_seconds = 0.3;
  auto world = tower->world(&stiff);
  const double cpu_start = thread_cpu_seconds();
  const auto r = run_tower(*world, *tower);
  EXPECT_EQ(r.outcome, sim::Outcome::Error) << r.reason;
  EXPECT_NE(r.reason.find("s simulated took"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("physics.integrator.max_cpu_seconds 0.3"), std::string::npos) << r.reason;
  EXPECT_LT(thread_cpu_seconds() - cpu_start, 1.0);
}

}  // namespace
}  // namespace btforge::testing
