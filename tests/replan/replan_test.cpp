// Run-time re-expansion: a disturbance puts the world in a state the tree never saw; the
// episode recovers by expanding the failing condition in place.
#include <gtest/gtest.h>

#include "btforge/bt/genome.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/solve.hpp"
#include "tests/planner/planner_fixture.hpp"
#include "tests/planner/random_strips_gen.hpp"
#include "btforge/replan/replan.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/sim_support/opaque_world.hpp"

#include <fstream>
#include <sstream>

namespace btforge::replan {
namespace {

using namespace btforge::planner;
using btforge::sim::testing::OpaqueWorld;

std::string read(const std::string& relative) {
  std::ifstream in(std::string(BTFORGE_SOURCE_DIR) + "/" + relative);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

model::LiteralId lit(const model::Grounded& g, const std::string& name) {
  const auto it = std::find(g.literal_names.begin(), g.literal_names.end(), name);
  return it == g.literal_names.end() ? -1 : static_cast<model::LiteralId>(it - g.literal_names.begin());
}

// tower3 after red is on the target: green is put on blue, blue on the table, hand empty. The
// hand-written solution only knows pick(green,table).
model::State disturbed(const model::Grounded& g) {
  model::State s(g.literal_count());
  for (const char* l : {"hand_empty", "on(red,target)", "on(blue,table)", "on(green,blue)", "clear(red)",
                        "clear(green)", "clear(table)"})
    s.set(bt::to_index(lit(g, l)));
  return s;
}

// A tree with no condition in front of an action that fails on its precondition gives
// replanning nothing to expand: the reason says so, and names the action and the precondition
// (it said "every failing condition is already expanded", with none there).
TEST(Replan, AFailingActionWithoutAConditionSaysWhyNothingWasExpanded) {
  const auto l = testing::load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const auto parse = bt::parse_genome("s( place(red,target) pick(red,table) )", l.grounded->vocabulary);
  ASSERT_TRUE(parse.ok());
  bt::Tree tree = parse.tree;
  sim::SymbolicWorld world(*l.grounded);
  ReplanOptions opt;
  opt.episode.max_ticks = 50;
  ReplanStats stats;
  const sim::EpisodeResult r = run_episode_with_replanning(l.problem(), tree, world, opt, l.domain->cost, &stats);
  EXPECT_EQ(r.outcome, sim::Outcome::Failure) << r.reason;
  EXPECT_EQ(stats.failures_recovered, 0u);
  EXPECT_NE(r.reason.find("no failing condition to expand"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("place(red,target) failed, its precondition holding(red) does not hold"), std::string::npos)
      << r.reason;
  EXPECT_EQ(r.reason.find("already expanded"), std::string::npos) << r.reason;
}

TEST(Replan, RecoversFromAStateTheTreeNeverSaw) {
  const auto l = testing::load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const auto parse = bt::parse_genome(read("tests/data/tower3.solution.genome"), l.grounded->vocabulary);
  ASSERT_TRUE(parse.ok());
  const auto disturb = [&](std::uint64_t tick, sim::EpisodeWorld& w) {
    if (tick == 4) static_cast<sim::SymbolicWorld&>(w).set_state(disturbed(*l.grounded));
  };
  // Without replanning the fixed tree fails: pick(green,table) does not apply.
  {
    sim::SymbolicWorld world(*l.grounded);
    world.reset(0);
    bt::Executor ex(parse.tree);
    bt::Status st = bt::Status::Running;
    for (std::uint64_t t = 0; t < 200 && st == bt::Status::Running; ++t) {
      disturb(t, world);
      st = ex.tick(world);
    }
    EXPECT_EQ(st, bt::Status::Failure);
  }
  // With replanning it expands holding(green) in place and finishes.
  bt::Tree tree = parse.tree;
  sim::SymbolicWorld world(*l.grounded);
  ReplanOptions opt;
  opt.episode.max_ticks = 500;
  opt.before_tick = disturb;
  ReplanStats stats;
  const sim::EpisodeResult r = run_episode_with_replanning(l.problem(), tree, world, opt, l.domain->cost, &stats);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_TRUE(r.unmet_goals.empty());
  EXPECT_GE(stats.expansions, 1u);
  EXPECT_GE(stats.failures_recovered, 1u);
  EXPECT_GT(tree.size(), parse.tree.size());
  EXPECT_EQ(tree.structure_error(), "");
  // The grown tree now covers that state by itself.
  sim::SymbolicWorld again(*l.grounded);
  again.reset(0);
  again.set_state(disturbed(*l.grounded));
  bt::Executor ex(tree);
  bt::Status st = bt::Status::Running;
  for (int t = 0; t < 200 && st == bt::Status::Running; ++t) st = ex.tick(again);
  EXPECT_EQ(st, bt::Status::Success);
}

TEST(Replan, PlannedTreeUnderRepeatedDisturbances) {
  const auto l = testing::load_file("domains/sussman.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result planned = plan(l.problem());
  ASSERT_EQ(planned.status, Status::Solved) << planned.reason;
  bt::Tree tree = planned.tree;
  const auto& g = *l.grounded;
  // Every 7 ticks the world jumps back to a scrambled tower: a on c on b.
  model::State scrambled(g.literal_count());
  for (const char* x :
       {"hand_empty", "on(b,table1)", "on(c,b)", "on(a,c)", "clear(a)", "clear(table2)", "clear(table3)"})
    scrambled.set(bt::to_index(lit(g, x)));
  ReplanOptions opt;
  opt.episode.max_ticks = 400;
  opt.before_tick = [&](std::uint64_t tick, sim::EpisodeWorld& w) {
    if (tick == 3 || tick == 10) static_cast<sim::SymbolicWorld&>(w).set_state(scrambled);
  };
  sim::SymbolicWorld world(g);
  const sim::EpisodeResult r = run_episode_with_replanning(l.problem(), tree, world, opt, l.domain->cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_GT(r.executed_actions.size(), 6u);  // it did more than the undisturbed plan
}

TEST(Replan, ReportsWhenNothingIsLeftToExpand) {
  // The goal's only achiever needs a literal no action adds: the episode fails with the reason.
  const auto l = testing::load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const auto& g = *l.grounded;
  bt::Tree tree = bt::Tree::make_leaf(bt::Node::condition(lit(g, "on(red,target)")));
  for (const sim::Until until : {sim::Until::Status, sim::Until::Goal}) {
    sim::SymbolicWorld world(g);
    ReplanOptions opt;
    opt.episode.max_ticks = 1000;
    opt.episode.until = until;
    opt.before_tick = [&](std::uint64_t tick, sim::EpisodeWorld& w) {
      if (tick == 0) {  // nothing is clear and the hand is full: stuck for good
        model::State s(g.literal_count());
        for (const char* x : {"holding(red)", "on(green,target)", "on(blue,green)", "on(blue,table)"})
          s.set(bt::to_index(lit(g, x)));
        static_cast<sim::SymbolicWorld&>(w).set_state(s);
      }
    };
    bt::Tree episode_tree = tree;
    const sim::EpisodeResult r = run_episode_with_replanning(l.problem(), episode_tree, world, opt, l.domain->cost);
    EXPECT_EQ(r.outcome, sim::Outcome::Failure) << r.reason;
    EXPECT_FALSE(r.reason.empty());
    // Until::Goal ticks again only while that could change something: here it cannot, so the
    // episode ends after a few ticks of expansions, not at the tick limit, and says so.
    EXPECT_LT(r.ticks, 50u);
    if (until == sim::Until::Goal) {
      EXPECT_NE(r.reason.find("stuck:"), std::string::npos) << r.reason;
    }
  }
}

// A task PA-BT gives up on: the search's tree, with replanning, recovers from random failures.
TEST(Replan, SearchTreeRecoversFromRandomActionFailures) {
  const auto l = testing::load_text(testing::random_strips_yaml(143, true, 20, 40));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result r = solve(l.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  int failed_actions = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    bt::Tree tree = r.tree;
    sim::SymbolicWorld world(*l.grounded);
    world.set_action_failure_probability(0.3);
    ReplanOptions opt;
    opt.episode.max_ticks = 2000;
    opt.episode.seed = seed;
    ReplanStats stats;
    const sim::EpisodeResult e = run_episode_with_replanning(l.problem(), tree, world, opt, l.domain->cost, &stats);
    EXPECT_EQ(e.outcome, sim::Outcome::Success) << "seed " << seed << ": " << e.reason;
    failed_actions += static_cast<int>(stats.failures_recovered);
  }
  EXPECT_GT(failed_actions, 0);  // the failures did happen and were recovered from
}

// A random failure of place or press leaves the tree with nothing to expand (every achiever is
// already there) while the action's preconditions still hold: replanning retries it in any
// world, under either policy, and never gives up.
TEST(Replan, ARandomFailureIsRetriedInEveryWorld) {
  const auto l = testing::load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result planned = plan(l.problem());
  ASSERT_EQ(planned.status, Status::Solved) << planned.reason;
  const planner::Analysis analysis(l.problem());
  for (const sim::Until until : {sim::Until::Status, sim::Until::Goal}) {
    std::uint64_t recovered = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", until " + sim::to_string(until));
      sim::SymbolicWorld inner(*l.grounded);
      inner.set_action_failure_probability(0.3);
      OpaqueWorld world(inner);
      ReplanOptions opt;
      opt.episode.seed = seed;
      opt.episode.until = until;
      ReplanStats stats;
      bt::Tree tree = planned.tree;
      const sim::EpisodeResult r = run_episode_with_replanning(analysis, tree, world, opt, l.domain->cost, &stats);
      EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
      recovered += stats.failures_recovered;
      // The same episode in the symbolic world itself.
      sim::SymbolicWorld direct(*l.grounded);
      direct.set_action_failure_probability(0.3);
      bt::Tree again = planned.tree;
      const sim::EpisodeResult d = run_episode_with_replanning(analysis, again, direct, opt, l.domain->cost);
      EXPECT_EQ(d.outcome, r.outcome);
      EXPECT_EQ(d.ticks, r.ticks);
      EXPECT_EQ(d.executed_actions, r.executed_actions);
    }
    EXPECT_GT(recovered, 10u);
  }
}

// A lab robot: tubes are spun with the lid closed and carried with it open. When spin fails at
// random, the tree's Fallback moves on in the same tick and opens the lid, so by the end of that
// tick spin's precondition no longer holds; the failure was still a disturbance, not the tree
// looping, and the close_lid that follows repeats an earlier state. Replanning must treat it as
// the plain tree does: wherever the plain tree reaches the goal, so does replanning.
constexpr const char* kLab = R"(domain: lab
types:
  tube: [t1, t2, t3]
  station: [rack, centrifuge, fridge]
predicates:
  at: [tube, station]
  holding: [tube]
  gripper_free: []
  lid_open: []
  spun: [tube]
  chilled: [tube]
actions:
  grab:
    params: {x: tube, s: station}
    pre: [gripper_free, at(x, s), lid_open]
    add: [holding(x)]
    del: [gripper_free, at(x, s)]
  put:
    params: {x: tube, s: station}
    pre: [holding(x), lid_open]
    add: [at(x, s), gripper_free]
    del: [holding(x)]
  close_lid:
    params: {}
    pre: [lid_open, gripper_free]
    del: [lid_open]
  open_lid:
    params: {}
    pre: [not lid_open]
    add: [lid_open]
  spin:
    params: {x: tube}
    pre: [at(x, centrifuge), not lid_open]
    add: [spun(x)]
    duration: 5
  chill:
    params: {x: tube}
    pre: [at(x, fridge), spun(x)]
    add: [chilled(x)]
    duration: 3
init: [gripper_free, lid_open, at(t1, rack), at(t2, rack), at(t3, rack)]
goal: [chilled(t1), chilled(t2), at(t3, centrifuge), spun(t3), at(t1, fridge), at(t2, fridge)]
)";

TEST(Replan, NeverWorseThanThePlainTreeUnderRandomFailures) {
  const auto l = testing::load_text(kLab);
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result planned = solve(l.problem());  // as `btforge run` plans it
  ASSERT_EQ(planned.status, Status::Solved) << planned.reason;
  const planner::Analysis analysis(l.problem());
  int plain_successes = 0, random_failures = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    sim::EpisodeOptions episode;
    episode.seed = seed;
    sim::SymbolicWorld plain_world(*l.grounded);
    plain_world.set_action_failure_probability(0.2);
    const sim::EpisodeResult plain = sim::run_episode(planned.tree, plain_world, episode, l.domain->cost);
    if (plain.outcome != sim::Outcome::Success) continue;
    ++plain_successes;
    for (const bool opaque : {false, true}) {
      SCOPED_TRACE(opaque ? "world seen from outside" : "symbolic world");
      sim::SymbolicWorld inner(*l.grounded);
      inner.set_action_failure_probability(0.2);
      OpaqueWorld wrapped(inner);
      sim::EpisodeWorld& world = opaque ? static_cast<sim::EpisodeWorld&>(wrapped) : inner;
      ReplanOptions opt;
      opt.episode = episode;
      ReplanStats stats;
      bt::Tree tree = planned.tree;
      const sim::EpisodeResult r = run_episode_with_replanning(analysis, tree, world, opt, l.domain->cost, &stats);
      EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
      if (!opaque) random_failures += static_cast<int>(stats.failures_recovered);
    }
  }
  EXPECT_GT(plain_successes, 40);
  EXPECT_GT(random_failures, 10);  // the failures did happen
}

}  // namespace
}  // namespace btforge::replan
