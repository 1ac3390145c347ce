// A contact too stiff for the implicit stepper must end the episode as a numerical failure
// within the per-tick step budget (physics.integrator.max_steps_per_tick) or, with the default
// settings, within the crawl guard's counted work (physics.integrator.max_tick_realizations),
// not crawl for hours; and the guard decides the same in every run.
#include <gtest/gtest.h>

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
  stiff.contact.stiffness = 1.0e8;    // 10^3 times the shipped contact: CPodes needs tiny steps
  stiff.contact.damping_ratio = 0.3;  // underdamped, as the scenes were: the crawl this test needs
  stiff.integrator.max_steps_per_tick = 2000;
  stiff.integrator.max_second_realizations = 1000000000;  // the step budget, not the crawl guard, is under test
  stiff.integrator.max_tick_realizations = 1000000000;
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

// A crawl ends at the per-tick work limit, naming the cause and the key, after no more work
// than the limit allows (plus the check interval's steps). The shipped contact does not
// crawl at any stiffness tried (1e6-1e8, critically damped or not, the shipped scenes settle
// or fail a skill first), so the limit is set below what the forced crawl needs (at 20,000, with
// the contact's faces blended, this one blew up first: a brick at 6.24 m/s at t = 5.8 s).
TEST_F(StepBudgetTest, ACrawlEndsAtTheTickWorkLimitNamingTheCauseAndTheKey) {
  sim::physics::SceneConfig stiff = tower->config;
  stiff.contact.stiffness = 1.0e8;
  stiff.contact.damping_ratio = 0.3;  // underdamped, as the scenes were: the crawl this test needs
  stiff.integrator.max_tick_realizations = 10000;
  auto world = tower->world(&stiff);
  const auto r = run_tower(*world, *tower);
  EXPECT_EQ(r.outcome, sim::Outcome::Error) << r.reason;
  EXPECT_NE(r.reason.find("crawls: this 0.1 s tick took more than 10000 state realizations "
                          "(physics.integrator.max_tick_realizations)"),
            std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("physics.contact.stiffness"), std::string::npos) << r.reason;  // the likely cause
  EXPECT_EQ(r.reason.find("CPU"), std::string::npos) << r.reason;
  EXPECT_LE(world->stats().slowest_tick_realizations, 30000u) << r.reason;  // checked every kCheckSteps steps
}

// The guard counts work, so the same crawling episode ends at the same tick with the same words
// in every run, however busy the machine (a CPU-time guard stopped at a load-dependent step).
TEST_F(StepBudgetTest, ACrawlEndsTheSameWayInEveryRun) {
  sim::physics::SceneConfig stiff = tower->config;
  stiff.contact.stiffness = 1.0e8;
  stiff.contact.damping_ratio = 0.3;  // underdamped, as the scenes were: the crawl this test needs
  stiff.integrator.max_tick_realizations = 20000;
  auto world = tower->world(&stiff);
  const auto first = run_tower(*world, *tower);
  const auto first_stats = world->stats();
  const auto second = run_tower(*world, *tower);
  EXPECT_EQ(first.outcome, sim::Outcome::Error) << first.reason;
  EXPECT_EQ(first.reason, second.reason);
  EXPECT_EQ(first.ticks, second.ticks);
  EXPECT_EQ(first_stats.realizations, world->stats().realizations);
  EXPECT_EQ(first_stats.steps, world->stats().steps);
}

// The sliding window: a simulated second whose ticks each stay under the per-tick limit but add
// up to more than max_second_realizations ends the episode too, naming that key.
TEST_F(StepBudgetTest, ASimulatedSecondOverItsBudgetEndsTheEpisodeNamingTheKey) {
  sim::physics::SceneConfig stiff = tower->config;
  stiff.contact.stiffness = 1.0e8;
  stiff.contact.damping_ratio = 0.3;                    // underdamped, as the scenes were: the crawl this test needs
  stiff.integrator.max_tick_realizations = 1000000000;  // the window, not the per-tick limit, is under test
  stiff.integrator.max_second_realizations = 5000;
  auto world = tower->world(&stiff);
  const auto r = run_tower(*world, *tower);
  EXPECT_EQ(r.outcome, sim::Outcome::Error) << r.reason;
  EXPECT_NE(r.reason.find("s simulated took more than 5000 state realizations "
                          "(physics.integrator.max_second_realizations)"),
            std::string::npos)
      << r.reason;
}

}  // namespace
}  // namespace btforge::testing
