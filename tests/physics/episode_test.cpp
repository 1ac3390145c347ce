// Whole episodes in the physics world (CTest label `slow`): the tower with the reactive tree,
// recovery from drops, determinism, and a numerical blow-up reported as an error.
#include <gtest/gtest.h>

#include <cstring>

#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/sim/seed.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

struct EpisodeTest : Tower3PhysicsTest {
  static sim::EpisodeResult run(sim::physics::PhysicsWorld& world, const std::string& genome, std::uint64_t seed,
                                std::uint64_t max_ticks = 1500, sim::Until until = sim::Until::Goal) {
    sim::EpisodeOptions options;
    options.until = until;
    options.seed = seed;
    options.max_ticks = max_ticks;
    const bt::Tree tree = tower->tree(genome);
    return sim::run_episode(tree, world, options, tower->domain.cost);
  }
};

TEST_F(EpisodeTest, ReactiveTowerTreeBuildsTheTower) {
  auto world = tower->world();
  const auto r = run(*world, tower_genome(), 1);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_TRUE(r.unmet_goals.empty());
  EXPECT_LT(r.goal_error_mm, 3.0);
  EXPECT_EQ(r.executed_actions.size(), 8u) << "ticks " << r.ticks << " visits " << r.node_visits;
  ASSERT_EQ(r.final_poses.size(), 3u);
  // Red at the target spot, the others stacked on it.
  EXPECT_NEAR(r.final_poses[0].position[0], 0.0, 1e-3);
  EXPECT_NEAR(r.final_poses[2].position[2], 2.5 * tower->config.brick_size[2], 2e-4);
}

TEST_F(EpisodeTest, ReactiveTreeRecoversFromDrops) {
  auto world = tower->world();
  model::Disturbances d;
  d.drop_probability = 0.5;  // per carry, at a random point of the motion
  world->set_disturbances(d);
  // Seeds whose episodes drop at least once (asserted): each must still end with the tower built.
  for (std::uint64_t seed : {1u, 2u, 5u}) {
    const auto r = run(*world, tower_genome(), seed, 3000);
    EXPECT_GE(world->stats().drops, 1u) << "seed " << seed;
    EXPECT_EQ(r.outcome, sim::Outcome::Success) << "seed " << seed << ": " << r.reason;
    EXPECT_TRUE(r.unmet_goals.empty()) << "seed " << seed;
    // The open-loop sequence of the same actions, with the same drops, cannot recover: its first
    // failure is the drop (ticked again, until goal, it later meets a dead end instead).
    const auto open = run(*world, open_loop_tower_genome(), seed, 3000, sim::Until::Status);
    EXPECT_EQ(open.outcome, sim::Outcome::Failure) << "seed " << seed;
    EXPECT_NE(open.reason.find("lost from the grasp"), std::string::npos) << open.reason;
  }
}

struct PlannersTreeTest : EpisodeTest {
  static bt::Tree planned() {
    const planner::Result r = planner::plan(planner::Problem::from_grounded(tower->grounded), planner::Limits{});
    if (r.status != planner::Status::Solved) throw std::runtime_error("no plan: " + r.reason);
    return r.tree;
  }
  static sim::EpisodeResult run_planned(sim::physics::PhysicsWorld& world, std::uint64_t seed) {
    sim::EpisodeOptions options;
    options.seed = seed;
    options.max_ticks = 3000;
    return sim::run_episode(planned(), world, options, tower->domain.cost);
  }
};

TEST_F(PlannersTreeTest, WaitsWhileADroppedBrickFalls) {
  // The planner's tree checks its actions' preconditions, so it looks at a dropped brick; in
  // mid-air nothing about it holds, and a tree ticked then fails. Episodes 2 and 6 of the
  // reliability benchmark (seeds episode_seed(1, i), drop 0.2) fail so without the wait.
  auto world = tower->world();
  model::Disturbances d;
  d.drop_probability = 0.2;
  world->set_disturbances(d);
  for (std::uint64_t e : {2u, 6u}) {
    const auto r = run_planned(*world, sim::episode_seed(1, e));
    EXPECT_GE(world->stats().drops, 1u) << "episode " << e;
    EXPECT_EQ(r.outcome, sim::Outcome::Success) << "episode " << e << ": " << r.reason;
  }
}

TEST_F(PlannersTreeTest, PicksABrickThatLiesAcrossTheTargetAndPutsItThere) {
  // Red starts 17 mm off the target's centre, as a brick dropped near it lands: not on the
  // target, and the target counts as clear, so the tree picks red up and places it.
  sim::physics::SceneConfig across = tower->config;
  across.brick(tower->brick("red")).x = 0.0;
  across.brick(tower->brick("red")).y = -0.017;
  auto world = tower->world(&across);
  const auto r = run_planned(*world, 1);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_LT(r.goal_error_mm, 3.0);
}

TEST_F(EpisodeTest, SameSeedSameFinalPosesBitForBit) {
  model::Disturbances d;
  d.drop_probability = 0.5;
  auto a = tower->world();
  auto b = tower->world();
  a->set_disturbances(d);
  b->set_disturbances(d);
  const auto r1 = run(*a, tower_genome(), 1, 3000);
  const auto r2 = run(*a, tower_genome(), 1, 3000);  // same world, reset
  const auto r3 = run(*b, tower_genome(), 1, 3000);  // a fresh world
  EXPECT_GE(a->stats().drops, 1u);                   // the disturbances are part of what must repeat
  ASSERT_EQ(r1.final_poses.size(), r2.final_poses.size());
  for (const auto* other : {&r2, &r3}) {
    EXPECT_EQ(r1.ticks, other->ticks);
    EXPECT_EQ(r1.executed_actions, other->executed_actions);
    for (std::size_t i = 0; i < r1.final_poses.size(); ++i) {
      EXPECT_EQ(0, std::memcmp(r1.final_poses[i].position, other->final_poses[i].position, sizeof(double) * 3))
          << r1.final_poses[i].name;
      EXPECT_EQ(0, std::memcmp(r1.final_poses[i].orientation, other->final_poses[i].orientation, sizeof(double) * 4))
          << r1.final_poses[i].name;
    }
  }
}

TEST_F(EpisodeTest, NumericalBlowUpEndsTheEpisodeAsAnErrorAndTheWorldGoesOn) {
  // An explicit integrator at a fixed 1 ms step cannot hold a contact 10^5 times stiffer than
  // the shipped one: the first brick that touches anything explodes.
  sim::physics::SceneConfig stiff = tower->config;
  stiff.contact.stiffness = 1.0e9;
  stiff.integrator.method = sim::physics::IntegratorMethod::RungeKuttaMerson;
  stiff.integrator.fixed_step = 1.0e-3;
  auto world = tower->world(&stiff);
  const auto r = run(*world, tower_genome(), 1, 300);
  EXPECT_EQ(r.outcome, sim::Outcome::Error);
  EXPECT_NE(r.reason.find("numerical failure"), std::string::npos) << r.reason;
  // The same world resets and runs again (and fails the same way).
  const auto again = run(*world, tower_genome(), 1, 300);
  EXPECT_EQ(again.outcome, sim::Outcome::Error);
  EXPECT_EQ(again.reason, r.reason);
  // A healthy world built after it works.
  auto healthy = tower->world();
  EXPECT_TRUE(healthy->fault().empty());
}

}  // namespace
}  // namespace btforge::testing
