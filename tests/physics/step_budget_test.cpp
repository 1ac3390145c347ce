// A contact too stiff for the implicit stepper must end the episode as a numerical failure
// within the per-tick step budget (physics.integrator.max_steps_per_tick), not crawl for hours.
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
  stiff.contact.stiffness = 1.0e8;  // 10^4 times the shipped contact: CPodes needs tiny steps
  stiff.integrator.max_steps_per_tick = 2000;
  stiff.integrator.max_cpu_seconds = 1e6;  // the step budget, not the crawl guard, is under test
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

}  // namespace
}  // namespace btforge::testing
