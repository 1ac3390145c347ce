// A dropped brick comes to rest near where it was let go. With the contact damped below
// critical, tumbling bricks struck each other and the table again and again, and a corner
// impact of a spinning brick pumped energy in (a 6 g brick dropped from 13 cm leapt to 2 m/s
// and 180 rad/s and came to rest 0.64 m away: split5, bench seed 7, episode 1). These episodes
// drop bricks on many carries and demand that each one rests within 0.15 m of its release.
#include <gtest/gtest.h>

#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/planner/solve.hpp"
#include "btforge/sim/seed.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

struct DropCase {
  const char* domain;
  std::uint64_t run_seed;
  int episodes;
  double drop_probability;
};

void expect_drops_rest_near(const DropCase& c) {
  PhysicsDomain d(c.domain);
  const planner::Result plan = planner::plan(planner::Problem::from_grounded(d.grounded), planner::Limits{});
  ASSERT_EQ(plan.status, planner::Status::Solved) << plan.reason;
  auto world = d.world();
  model::Disturbances disturbances = d.domain.disturbances;
  disturbances.drop_probability = c.drop_probability;
  world->set_disturbances(disturbances);
  std::uint64_t drops = 0;
  for (int e = 0; e < c.episodes; ++e) {
    sim::EpisodeOptions options;
    options.seed = sim::episode_seed(c.run_seed, static_cast<std::uint64_t>(e));
    options.max_ticks = 3000;
    const auto r = sim::run_episode(plan.tree, *world, options, d.domain.cost);
    const auto& stats = world->stats();
    drops += stats.drops;
    EXPECT_EQ(r.reason.find("crawls"), std::string::npos) << c.domain << " episode " << e << ": " << r.reason;
    EXPECT_LT(stats.farthest_drop_rest, 0.15) << c.domain << " episode " << e;
    // From where it struck something it travels no farther than from its release, give or take
    // the brick's own size (it may land beside where it tumbles back to).
    EXPECT_LE(stats.farthest_landing_rest, stats.farthest_drop_rest + 0.04) << c.domain << " episode " << e;
  }
  EXPECT_GT(drops, 0u) << c.domain;
}

// One episode of the bench's reliability run (`bench_physics reliability --drop 0.2 [--knock 0.3
// --until goal] --seed S`, episode E) of the planner's tree in `domain`: its outcome and the
// world's stats after it. Without `knock` the domain's knock probability and `--until status`.
struct BenchEpisode {
  sim::EpisodeResult result;
  sim::physics::PhysicsStats stats;
};

BenchEpisode bench_episode(const char* domain, std::uint64_t run_seed, std::uint64_t episode, bool knock) {
  PhysicsDomain d(domain);
  const planner::Result plan = planner::plan(planner::Problem::from_grounded(d.grounded), planner::Limits{});
  EXPECT_EQ(plan.status, planner::Status::Solved) << plan.reason;
  auto world = d.world();
  model::Disturbances disturbances = d.domain.disturbances;
  disturbances.drop_probability = 0.2;
  if (knock) disturbances.knock_probability = 0.3;
  world->set_disturbances(disturbances);
  sim::EpisodeOptions options;
  options.seed = sim::episode_seed(run_seed, episode);
  options.max_ticks = 3000;
  if (knock) options.until = sim::Until::Goal;
  BenchEpisode out;
  out.result = sim::run_episode(plan.tree, *world, options, d.domain.cost);
  out.stats = world->stats();
  return out;
}

BenchEpisode mixed16_bench_episode(std::uint64_t run_seed, std::uint64_t episode) {
  return bench_episode("domains/mixed16.yaml", run_seed, episode, true);
}

// The episode that threw a brick 0.64 m, and a few more of the scene. Since the carry's slow
// approach episode 1 still drops a 6 g brick (blue) from 0.135 m onto the table (`bench_physics
// reliability --verbose --rows planner --episodes 2 --only 1 --drop 0.2 --seed 7 --domain
// domains/split5.yaml`), which rests where it lands.
TEST(DropRest, Split5DroppedBricksRestNearWhereTheyFell) { expect_drops_rest_near({"domains/split5.yaml", 7, 2, 0.2}); }

// Half the carries drop their brick, many onto the tall tower, off which they tumble.
TEST(DropRest, Tower5WithHalfTheCarriesDroppedRestsNear) {
  expect_drops_rest_near({"domains/tower5.yaml", 11, 4, 0.5});
}

// Every carry drops its brick: onto the table, onto towers, onto each other.
TEST(DropRest, Towers2x3WithEveryCarryDroppedRestsNear) {
  expect_drops_rest_near({"domains/towers2x3.yaml", 13, 4, 1.0});
}

// A 1.5 g brick dropped onto a tower came to rest on its top, tipped over the edge at 3 cm/s,
// and the switch of the contact face there threw it off at 1 m/s and 100 rad/s, 0.23 m away
// (bench seed 7, episode 0): an interval that gains energy is redone, its gain taken out. Since
// drops end where place's approach above the target begins (btforge/sim/physics/skills.cpp
// seconds_outside_approach) no episode has a brick come off a tower with a gain taken out
// (`bench_physics reliability --verbose --rows planner --drop 0.2 --domain domains/mixed16.yaml`:
// 0 energy gains in 40 episodes at seed 7, 150 at seed 43, 300 at seed 101, 146 at seed 103; the one gain with
// knocks, DropRest.Mixed16ALightBricksGainIsNotHiddenByTheHeavyBricksAwake, stays on the tower),
// so the gain removal is checked there and in DropWork. What is left to check here is the
// tipping: episode 28 at seed 7 (`--episodes 29 --only 28 --seed 7`) drops tall2 onto square2's
// tower, off whose edge it tips, at rest 0.055 m from where it landed and 0.040 m from its
// release: the checks below confirm it is still that event.
TEST(DropRest, Mixed16ABrickTippingOverATowerEdgeIsNotThrown) {
  const BenchEpisode e = bench_episode("domains/mixed16.yaml", 7, 28, false);
  EXPECT_EQ(e.stats.farthest_drop_brick, "tall2");
  EXPECT_EQ(e.stats.farthest_drop_struck, "square2");
  EXPECT_GT(e.stats.farthest_landing_rest, 0.05);  // it came off the tower
  EXPECT_LT(e.stats.farthest_drop_rest, 0.15);
  EXPECT_LE(e.stats.farthest_landing_rest, e.stats.farthest_drop_rest + 0.04);
}

// A `square` brick dropped onto a `long` one came to rest tilted across its edge, where the two
// boxes' top and bottom overlaps tie; the contact took either face alone, its force jumped a
// thousandfold between them, and the crawl guard ended the episode at t = 9.29 s after 121,287
// realizations in one tick (bench seed 43, episode 24, drop 0.2, knock 0.3). The work is
// counted, so the bound is the same on every machine. Since drops end where place's approach
// above the target begins (btforge/sim/physics/skills.cpp seconds_outside_approach) episode 24
// of that run (`bench_physics reliability --verbose --rows planner --episodes 25 --only 24 --drop
// 0.2 --knock 0.3 --until goal --seed 43 --domain domains/mixed16.yaml`) again drops square1
// onto long1, from which it slides 0.05 m off where it landed (slowest tick 4,906
// realizations): the checks below confirm it is still that event.
TEST(DropRest, Mixed16ASquareTiltedAcrossALongBricksEdgeDoesNotCrawl) {
  const BenchEpisode e = mixed16_bench_episode(43, 24);
  EXPECT_EQ(e.result.outcome, sim::Outcome::Success) << e.result.reason;
  EXPECT_EQ(e.stats.farthest_drop_brick, "square1");
  EXPECT_EQ(e.stats.farthest_drop_struck, "long1");
  EXPECT_GT(e.stats.farthest_landing_rest, 0.02);
  // The slowest healthy tick seen in any scene took 39,123 realizations.
  EXPECT_LT(e.stats.slowest_tick_realizations, 40000u);
}

// A 1.5 g `small` brick dropped onto a tower struck its corner spinning at 39 rad/s and leapt
// off at 0.7 m/s with more energy than it had, 0.18 m from where it landed (bench seed 101,
// episode 21): the energy check's slack was a millimetre's fall of every awake brick, and the
// heavier ones' share hid the light brick's gain. Since drops end where place's approach above
// the target begins (btforge/sim/physics/skills.cpp seconds_outside_approach) a small brick
// rarely lands on a tower: of 150 episodes at seed 43 none, of 150 at seed 101 one, episode 44
// (`bench_physics reliability --verbose --rows planner --episodes 45 --only 44 --drop 0.2
// --knock 0.3 --until goal --seed 101 --domain domains/mixed16.yaml`), which drops small4 onto
// square4's tower, its gain taken out (the run's only one): the checks below confirm it is
// still that event.
TEST(DropRest, Mixed16ALightBricksGainIsNotHiddenByTheHeavyBricksAwake) {
  const BenchEpisode e = mixed16_bench_episode(101, 44);
  EXPECT_EQ(e.result.outcome, sim::Outcome::Success) << e.result.reason;
  EXPECT_EQ(e.stats.farthest_drop_brick, "small4");
  EXPECT_EQ(e.stats.farthest_drop_struck, "square4");
  EXPECT_GT(e.stats.slowed_bricks, 0u);
  EXPECT_LT(e.stats.farthest_landing_rest, 0.15);
}

// `tall1`, dropped at the top of its lift, fell 0.135 m straight back onto its start and sank
// through the table at its falling speed, 1.62 m/s, while the table pushed up with 400-1,000 N,
// until the world called it a blow-up ("brick tall1 moves at 7.13 m/s", bench seed 103, episode
// 68): CPodes had accepted steps whose Newton iteration, on a Jacobian taken at the instant of
// touch, had not converged. The stepper now redoes such a step (stepper.cpp). Since the carry's
// slow approach the episode still has a step CPodes did not solve (unsolved_steps, 1 of 2,731;
// `bench_physics reliability --verbose --rows planner --episodes 69 --only 68 --drop 0.2 --knock
// 0.3 --until goal --seed 103 --domain domains/mixed16.yaml`), which is the event checked here.
TEST(DropRest, Mixed16ABrickDroppedOntoTheTableDoesNotSinkThroughIt) {
  const BenchEpisode e = mixed16_bench_episode(103, 68);
  EXPECT_EQ(e.result.outcome, sim::Outcome::Success) << e.result.reason;
  EXPECT_GT(e.stats.drops, 0u);
  EXPECT_GT(e.stats.unsolved_steps, 0u);
  EXPECT_LT(e.stats.farthest_landing_rest, 0.15);
}

// The work a drop costs, counted in realizations (the same on every machine at any load). Two
// things made drops expensive and are checked here: the empty gripper's 8 variables integrated
// with the bricks (every Jacobian of CPodes takes one realization per variable), and each 2 ms
// interval that gained energy redone as the same chunk before its gain was taken out (towers4x3
// seed 7 episode 2 cost 36,626 realizations so, 27,158 without). Since drops end where place's
// approach above the target begins (btforge/sim/physics/skills.cpp seconds_outside_approach)
// towers4x3 gains no energy at all: its drops land on the table (`bench_physics reliability
// --episodes 150 --drop 0.2 --knock 0.3 --until goal --domain domains/towers4x3.yaml --rows
// planner` at seed 307, and 300 episodes at seed 101: every episode a success, 0 energy gains
// taken out, no dropped brick at rest farther than 0.013 m from its release). mixed16's bench
// episode 44 at seed 101 with knocks (the one of DropRest.Mixed16ALightBricksGainIsNotHidden
// ByTheHeavyBricksAwake) takes a gain out, none redone, at 23,620 realizations.
TEST(DropWork, Mixed16AGainTakenOutIsNotRedoneFirst) {
  const BenchEpisode e = mixed16_bench_episode(101, 44);
  const auto& stats = e.stats;
  EXPECT_EQ(e.result.outcome, sim::Outcome::Success) << e.result.reason;
  EXPECT_GT(stats.drops, 0u);
  // Its gain is taken out of the chunk that gained, not redone first.
  EXPECT_GT(stats.slowed_bricks, 0u);
  EXPECT_EQ(stats.retried_steps, 0u);
  EXPECT_LT(stats.realizations, 26000u);
}

// split5's tree first takes green off the tower and puts it on the table at its home
// (place_on_table(green,table)). A drop in that carry left green where it fell, which is
// on(green,table) too: the place done for free, and sooner. `btforge run domains/split5.yaml
// --world physics --drop 0.2 --episodes 20 --seed 1` had episodes 9 and 14 reach the goal in 166
// and 172 ticks, fewer than the 180 of an undisturbed episode; episode 2 took 205, now 194 with
// its drop on a later carry (bench/RESULTS.md "Drops and broken scenes"). These are those
// episodes: the carry onto the table now always puts green at its home, and the other carries
// still drop.
TEST(TableDrop, Split5sCarryOntoTheTableIsNoFreePlace) {
  PhysicsDomain d("domains/split5.yaml");
  planner::SolveOptions solve;  // as `btforge run` plans (cli/planning.cpp plan_domain)
  solve.search.max_seconds = solve.limits.max_seconds;
  const planner::Result plan = planner::solve(planner::Problem::from_grounded(d.grounded), solve);
  ASSERT_EQ(plan.status, planner::Status::Solved) << plan.reason;
  const model::ActionId onto_table = d.action("place_on_table(green,table)");
  const auto& green = d.config.bricks[bt::to_index(d.brick("green"))];
  auto world = d.world();
  model::Disturbances disturbances = d.domain.disturbances;
  disturbances.drop_probability = 0.2;
  world->set_disturbances(disturbances);
  std::uint64_t drops = 0;
  for (const std::uint64_t e : {2u, 9u, 14u}) {
    // The carry's drops, and how far from its home green is when the tree leaves the action
    // (halted once on(green,table) holds, Success after the retreat, Failure when it fell).
    int carries = 0;
    std::uint64_t carry_drops = 0, drops_at_start = 0;
    double off_home = 0.0;
    sim::EpisodeOptions options;
    options.seed = sim::episode_seed(1, e);
    options.max_ticks = 1000;
    options.on_status_change = [&](std::uint64_t, std::int32_t node, bt::Status before, bt::Status now) {
      const bt::Node& n = plan.tree.node(node);
      if (n.kind != bt::NodeKind::Action || n.leaf != onto_table) return;
      if (now == bt::Status::Running) drops_at_start = world->stats().drops;
      if (before != bt::Status::Running || now == bt::Status::Running) return;
      ++carries;
      carry_drops += world->stats().drops - drops_at_start;
      for (const sim::BodyPose& p : world->brick_poses())
        if (p.name == "green")
          off_home = std::max(off_home, std::hypot(p.position[0] - green.x, p.position[1] - green.y));
    };
    const sim::EpisodeResult r = sim::run_episode(plan.tree, *world, options, d.domain.cost);
    EXPECT_EQ(r.outcome, sim::Outcome::Success) << "episode " << e << ": " << r.reason;
    EXPECT_GE(carries, 1) << "episode " << e;
    EXPECT_EQ(carry_drops, 0u) << "episode " << e << ": the carry onto the table was dropped";
    EXPECT_LE(off_home, d.config.tolerances.xy) << "episode " << e << ": green is not where the place puts it";
    // Ticking until the goal, the undisturbed episode's 180 ticks are the least a drop leaves.
    EXPECT_GE(r.ticks, 180u) << "episode " << e;
    drops += world->stats().drops;
  }
  EXPECT_GT(drops, 0u);
}

}  // namespace
}  // namespace btforge::testing
