#include "btforge/sim/episode.hpp"

#include <gtest/gtest.h>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/sim/seed.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/sim/sim_fixture.hpp"

namespace btforge {
namespace {

using testing::tower;

TEST(Episode, HandWrittenTowerTreeSucceedsWithTheExpectedActions) {
  const bt::Tree tree =
      tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  sim::SymbolicWorld world(tower().grounded);
  const auto r = sim::run_episode(tree, world, {}, tower().domain.cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_TRUE(r.unmet_goals.empty());
  const std::vector<std::string> expected = {"pick(red,table)",   "place(red,target)", "pick(green,table)",
                                             "place(green,red)",  "press(green,red)",  "pick(blue,table)",
                                             "place(blue,green)", "press(blue,green)"};
  EXPECT_EQ(r.executed_actions, expected);
  // Each action runs until its effects hold (the grasp, release or merge), when the reactive tree
  // moves on and halts it in its lift or retreat, which the next one first finishes (the hand's
  // place times each run: physics::HandClock); then the final tick that finds every goal
  // condition true. More than the actions' timings where the plan's order leaves the hand; the
  // 103 ticks the physics world takes (`bench_conformance agree --domain domains/tower3.yaml`).
  std::uint64_t ticks = 1;
  for (const auto& a : expected) ticks += static_cast<std::uint64_t>(world.timing(tower().action(a)).effects);
  EXPECT_GT(r.ticks, ticks);
  EXPECT_EQ(r.ticks, 103u);
  EXPECT_DOUBLE_EQ(r.sim_seconds, static_cast<double>(r.ticks) * bt::kTickSeconds);
  // Thesis cost: no brick error in the symbolic world, 0.1 per node.
  EXPECT_NEAR(r.cost, 0.1 * static_cast<double>(tree.size()), 1e-9);
}

// A memoryless sequence of actions re-ticks pick once pick succeeded, whose preconditions no
// longer hold: the reactive semantics, not a bug of the world. The Sequence fails and place,
// started the tick before, is halted before its effects (it gets nothing for free), as in the
// physics world.
TEST(Episode, TreeThatFailsReportsUnmetGoalsAndPenalties) {
  const bt::Tree tree = tower().tree("s( pick(red,table) place(red,target) on(green,red) )");
  sim::SymbolicWorld world(tower().grounded);
  model::CostWeights w;
  w.failure = 50;
  sim::EpisodeOptions options;
  options.until = sim::Until::Status;
  const auto r = sim::run_episode(tree, world, options, w);
  EXPECT_EQ(r.outcome, sim::Outcome::Failure);
  EXPECT_EQ(r.ticks, static_cast<std::uint64_t>(world.timing(tower().action("pick(red,table)")).duration) + 2);
  EXPECT_EQ(r.executed_actions, (std::vector<std::string>{"pick(red,table)"}));
  EXPECT_EQ(r.unmet_goals, (std::vector<std::string>{"on(red,target)", "on(green,red)", "on(blue,green)",
                                                     "pressed(green)", "pressed(blue)"}));
  EXPECT_NEAR(r.cost, 50 + 0.1 * 4 + w.per_unmet_goal * 5, 1e-9);
}

TEST(Episode, TimeoutWhenTheTickLimitIsHit) {
  model::Grounded slow = tower().grounded;
  slow.actions[tower().action("pick(red,table)")].duration_ticks = 100;
  sim::SymbolicWorld world(slow);
  const bt::Tree tree = tower().tree("s( pick(red,table) )");
  sim::EpisodeOptions options;
  options.max_ticks = 10;
  model::CostWeights w;
  w.timeout = 7;
  const auto r = sim::run_episode(tree, world, options, w);
  EXPECT_EQ(r.outcome, sim::Outcome::Timeout);
  EXPECT_EQ(r.ticks, 10u);
  EXPECT_EQ(r.unmet_goals.size(), tower().grounded.goal.size());
  EXPECT_NEAR(r.cost, 7 + 0.1 * 2 + w.per_unmet_goal * static_cast<double>(tower().grounded.goal.size()), 1e-9);
}

TEST(Seed, EpisodeSeedsDifferAndAreStable) {
  EXPECT_NE(sim::episode_seed(1, 0), sim::episode_seed(1, 1));
  EXPECT_NE(sim::episode_seed(1, 0), sim::episode_seed(2, 0));
  static_assert(sim::episode_seed(1, 0) == sim::episode_seed(1, 0));
  EXPECT_EQ(sim::stable_hash("a"), 0xaf63dc4c8601ec8cULL);  // the published FNV-1a 64 test vector
  EXPECT_NE(sim::stable_hash("s( a )"), sim::stable_hash("s( b )"));
}

// A symbolic world that reports motion for its first `moving_ticks` advances, and counts how
// often the tree looked at it.
class SettlingWorld : public sim::SymbolicWorld {
 public:
  SettlingWorld(const model::Grounded& g, std::uint64_t moving_ticks) : SymbolicWorld(g), moving_(moving_ticks) {}
  void reset(std::uint64_t seed) override {
    SymbolicWorld::reset(seed);
    advances_ = 0;
    evaluations = 0;
  }
  bool evaluate(bt::LeafId c) override {
    ++evaluations;
    return SymbolicWorld::evaluate(c);
  }
  void advance() override {
    ++advances_;
    SymbolicWorld::advance();
  }
  bool at_rest() const override { return advances_ >= moving_; }
  std::uint64_t evaluations = 0;

 private:
  std::uint64_t moving_;
  std::uint64_t advances_ = 0;
};

TEST(Episode, TheTreeIsNotTickedWhileTheWorldSettles) {
  // A lone condition that fails: without motion the episode ends on the first tick.
  const bt::Tree tree = tower().tree("on(red,target)");
  SettlingWorld still(tower().grounded, 0);
  const auto r0 = sim::run_episode(tree, still, {}, tower().domain.cost);
  EXPECT_EQ(r0.outcome, sim::Outcome::Failure);
  EXPECT_EQ(r0.ticks, 1u);
  // Moving for 4 ticks: 4 ticks only advance the world, the 5th ticks the tree once.
  SettlingWorld moving(tower().grounded, 4);
  const auto r4 = sim::run_episode(tree, moving, {}, tower().domain.cost);
  EXPECT_EQ(r4.outcome, sim::Outcome::Failure);
  EXPECT_EQ(r4.ticks, 5u);
  EXPECT_EQ(moving.evaluations, 1u);
  EXPECT_DOUBLE_EQ(r4.sim_seconds, 5 * bt::kTickSeconds);
}

TEST(Episode, SettlingWaitsAtMostSettleTicksInARow) {
  // A world that never comes to rest: the tree is ticked again after settle_ticks.
  const bt::Tree tree = tower().tree("on(red,target)");
  SettlingWorld restless(tower().grounded, 1000000);
  sim::EpisodeOptions options;
  options.settle_ticks = 7;
  const auto r = sim::run_episode(tree, restless, options, tower().domain.cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Failure);
  EXPECT_EQ(r.ticks, 8u);
  EXPECT_EQ(restless.evaluations, 1u);
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

using testing::tower;

// `run --until goal` (the default): a tree that fails is ticked again (as a robot ticking at
// 10 Hz does) until it succeeds; `--until status` ends at the first Failure.
TEST(EpisodeUntil, GoalKeepsTickingAFailedTreeUntilItSucceeds) {
  const bt::Tree tree =
      tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  sim::SymbolicWorld world(tower().grounded);
  world.set_action_failure_probability(0.3);
  std::uint64_t failing_seed = 0;
  bool found = false;
  for (std::uint64_t seed = 0; seed < 50 && !found; ++seed) {
    sim::EpisodeOptions options;
    options.seed = seed;
    options.until = sim::Until::Status;
    if (sim::run_episode(tree, world, options, tower().domain.cost).outcome == sim::Outcome::Failure) {
      failing_seed = seed;
      found = true;
    }
  }
  ASSERT_TRUE(found) << "no seed in 0..49 makes the tree fail with action failures 0.3";
  sim::EpisodeOptions options;
  options.seed = failing_seed;
  options.until = sim::Until::Goal;
  const auto r = sim::run_episode(tree, world, options, tower().domain.cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << r.reason;
  EXPECT_GE(r.tree_failures, 1u);
  EXPECT_TRUE(r.unmet_goals.empty());
}

// A world where something might still happen on its own: the stuck end never applies.
class Restless : public sim::SymbolicWorld {
 public:
  using sim::SymbolicWorld::SymbolicWorld;
  bool quiescent() const override { return false; }
};

TEST(EpisodeUntil, GoalEndsAtTheTickLimitNamingTheFailedTicks) {
  const bt::Tree tree = tower().tree("s( on(green,red) )");  // fails every tick, never succeeds
  Restless world(tower().grounded);
  sim::EpisodeOptions options;
  options.max_ticks = 20;
  options.until = sim::Until::Goal;
  const auto r = sim::run_episode(tree, world, options, tower().domain.cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Timeout);
  EXPECT_EQ(r.ticks, 20u);
  EXPECT_EQ(r.tree_failures, 20u);
  EXPECT_NE(r.reason.find("the tree failed in 20 tick(s)"), std::string::npos) << r.reason;
  options.until = sim::Until::Status;
  const auto once = sim::run_episode(tree, world, options, tower().domain.cost);
  EXPECT_EQ(once.outcome, sim::Outcome::Failure);
  EXPECT_EQ(once.ticks, 1u);
}

TEST(EpisodeUntil, TheDefaultIsGoal) { EXPECT_EQ(sim::EpisodeOptions{}.until, sim::Until::Goal); }

// A dead tree in the symbolic world (quiescent): the root fails in a tick that began with
// nothing running, so every later tick would be the same; the episode ends there.
TEST(EpisodeUntil, GoalEndsAtOnceWhenTheTreeIsStuck) {
  sim::SymbolicWorld world(tower().grounded);
  sim::EpisodeOptions options;
  options.max_ticks = 1000;
  const auto dead = sim::run_episode(tower().tree("s( on(green,red) )"), world, options, tower().domain.cost);
  EXPECT_EQ(dead.outcome, sim::Outcome::Failure);
  EXPECT_EQ(dead.ticks, 1u);
  EXPECT_EQ(dead.reason.rfind("stuck:", 0), 0u) << dead.reason;
  // Once pick succeeded, the next tick refuses pick's start and the root fails, halting place
  // (started the tick before, so not stuck yet); the tick after that is stuck.
  const auto r = sim::run_episode(tower().tree("s( pick(red,table) place(red,target) on(green,red) )"), world, options,
                                  tower().domain.cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Failure);
  EXPECT_EQ(r.ticks, static_cast<std::uint64_t>(world.timing(tower().action("pick(red,table)")).duration) + 3);
  EXPECT_EQ(r.tree_failures, 2u);
  EXPECT_EQ(r.reason, sim::stuck_reason());
}

// A random failure ends the tick with nothing running, but the tick began with the action
// running: not stuck, and the retry succeeds.
TEST(EpisodeUntil, ARandomFailureIsNotStuck) {
  const bt::Tree tree =
      tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  sim::SymbolicWorld world(tower().grounded);
  world.set_action_failure_probability(0.3);
  int retried = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    sim::EpisodeOptions options;
    options.seed = seed;
    const auto r = sim::run_episode(tree, world, options, tower().domain.cost);
    EXPECT_EQ(r.outcome, sim::Outcome::Success) << "seed " << seed << ": " << r.reason;
    retried += r.tree_failures > 0;
  }
  EXPECT_GT(retried, 0);
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

// The symbolic world with its exact skip-ahead turned off, counting the ticks it really steps.
class SteppedWorld : public sim::SymbolicWorld {
 public:
  using sim::SymbolicWorld::SymbolicWorld;
  std::uint64_t skip_quiet_ticks(std::uint64_t) override { return 0; }
};
class CountingWorld : public sim::SymbolicWorld {
 public:
  using sim::SymbolicWorld::SymbolicWorld;
  void advance() override {
    ++advances;
    sim::SymbolicWorld::advance();
  }
  std::uint64_t advances = 0;
};

// run_episode jumps over the ticks in which the tree only resumes the running action: the same
// outcome, ticks, cost, actions, reason and node visits as ticking each of them, and fewer ticks
// actually stepped.
TEST(Episode, SkippedQuietTicksChangeNothing) {
  const std::vector<std::string> genomes = {
      testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"),
      "s( pick(red,table) place(red,target) )",
      "f( s( hand_empty pick(red,table) ) s( holding(red) place(red,target) ) )",
      "p( pick(red,table) pick(green,table) )",
      "sm( pick(red,table) place(red,target) pick(green,table) place(green,red) )",
      "f( on(red,target) s( f( holding(red) pick(red,table) ) place(red,target) ) )"};
  std::uint64_t stepped_total = 0, ticks_total = 0;
  for (const auto& genome : genomes)
    for (sim::Until until : {sim::Until::Goal, sim::Until::Status})
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const bt::Tree tree = tower().tree(genome);
        sim::EpisodeOptions o;
        o.until = until;
        o.seed = sim::episode_seed(seed, 0);
        o.max_ticks = 400;
        SteppedWorld a(tower().grounded);
        CountingWorld b(tower().grounded);
        a.set_action_failure_probability(0.2);
        b.set_action_failure_probability(0.2);
        const auto ra = sim::run_episode(tree, a, o, tower().domain.cost);
        const auto rb = sim::run_episode(tree, b, o, tower().domain.cost);
        const std::string at = genome + " seed " + std::to_string(seed);
        EXPECT_EQ(ra.outcome, rb.outcome) << at;
        EXPECT_EQ(ra.ticks, rb.ticks) << at;
        EXPECT_EQ(ra.cost, rb.cost) << at;
        EXPECT_EQ(ra.executed_actions, rb.executed_actions) << at;
        EXPECT_EQ(ra.reason, rb.reason) << at;
        EXPECT_EQ(ra.node_visits, rb.node_visits) << at;
        EXPECT_EQ(ra.tree_failures, rb.tree_failures) << at;
        stepped_total += b.advances;
        ticks_total += rb.ticks;
      }
  EXPECT_LT(stepped_total, ticks_total);  // without the skip-ahead every tick is stepped
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

// Where the task declares action costs (PDDL :action-costs, from a number or a function; YAML
// cost:), the episode cost counts the executed actions' costs: a tree reaching the goal by a
// dear action costs more than one reaching it by a cheap one, as their plans do.
struct CostedEpisode {
  double action_cost, cost;
};
CostedEpisode costed_episode(const std::string& domain, const std::string& problem, const std::string& file,
                             const std::string& genome) {
  const auto loaded = problem.empty() ? model::load_domain_text(domain, file)
                                      : model::load_pddl_text(domain, "d.pddl", problem, "p.pddl");
  if (!loaded.domain) throw std::runtime_error(loaded.diagnostics.front().str());
  const auto ground = model::ground(*loaded.domain);
  if (!ground.grounded) throw std::runtime_error("does not ground");
  const auto parsed = bt::parse_genome(genome, ground.grounded->vocabulary);
  if (!parsed.ok()) throw std::runtime_error(parsed.errors.front().message);
  sim::SymbolicWorld world(*ground.grounded);
  const auto r = sim::run_episode(parsed.tree, world, {}, loaded.domain->cost);
  EXPECT_EQ(r.outcome, sim::Outcome::Success) << genome << ": " << r.reason;
  return {r.action_cost, r.cost};
}

TEST(Episode, CostCountsTheExecutedActionsDeclaredCosts) {
  const std::string domain =
      "(define (domain roads) (:requirements :typing :action-costs) (:types city truck)\n"
      " (:predicates (road ?a - city ?b - city) (at ?t - truck ?c - city) (visited ?c - city))\n"
      " (:functions (total-cost) - number (dist ?a - city ?b - city) - number)\n"
      " (:action drive :parameters (?t - truck ?a - city ?b - city) :precondition (and (at ?t ?a) (road ?a ?b))\n"
      "  :effect (and (not (at ?t ?a)) (at ?t ?b) (visited ?b) (increase (total-cost) (dist ?a ?b))))\n"
      " (:action teleport :parameters (?t - truck ?a - city ?b - city) :precondition (at ?t ?a)\n"
      "  :effect (and (not (at ?t ?a)) (at ?t ?b) (visited ?b) (increase (total-cost) 50))))\n";
  const std::string problem =
      "(define (problem p) (:domain roads) (:objects x y - city tr - truck)\n"
      " (:init (at tr x) (road x y) (= (dist x y) 3) (= (total-cost) 0)) (:goal (visited y))\n"
      " (:metric minimize (total-cost)))\n";
  const auto drive = costed_episode(domain, problem, "", "f( visited(y) drive(tr,x,y) )");
  EXPECT_DOUBLE_EQ(drive.action_cost, 3.0);
  EXPECT_NEAR(drive.cost, 3.0 + 0.1 * 3, 1e-9);
  const auto teleport = costed_episode(domain, problem, "", "f( visited(y) teleport(tr,x,y) )");
  EXPECT_DOUBLE_EQ(teleport.action_cost, 50.0);
  EXPECT_NEAR(teleport.cost, 50.0 + 0.1 * 3, 1e-9);

  const std::string yaml =
      "domain: d\ntypes:\n  spot: [a, b]\npredicates:\n  at: [spot]\n"
      "actions:\n  go:\n    params: {from: spot, to: spot}\n    pre: [at(from)]\n    add: [at(to)]\n"
      "    del: [at(from)]\n    cost: 7\n"
      "init: [at(a)]\ngoal: [at(b)]\n";
  const auto go = costed_episode(yaml, "", "d.yaml", "f( at(b) go(a,b) )");
  EXPECT_DOUBLE_EQ(go.action_cost, 7.0);
  EXPECT_NEAR(go.cost, 7.0 + 0.1 * 3, 1e-9);
}

// A unit-cost task has no action term: its figures stay the thesis's.
TEST(Episode, UnitCostTaskHasNoActionTerm) {
  const bt::Tree tree =
      tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  sim::SymbolicWorld world(tower().grounded);
  const auto r = sim::run_episode(tree, world, {}, tower().domain.cost);
  EXPECT_EQ(r.action_cost, 0.0);
  EXPECT_NEAR(r.cost, 0.1 * static_cast<double>(tree.size()), 1e-9);
}

// Only the physics world poses bricks, so elsewhere the mm term is always 0 and naming it would
// send a reader of a symbolic or PDDL report looking for a scene.
TEST(Episode, CostTermsNameTheBrickErrorOnlyInThePhysicsWorld) {
  model::Domain d;
  d.action_costs = true;
  EXPECT_EQ(sim::cost_terms(d, false), "action costs + 0.1 per node + 100 per unmet goal literal");
  EXPECT_EQ(sim::cost_terms(d, true),
            "action costs + 0.1 per node + 100 per unmet goal literal + 1 per mm of brick error (physics)");
}

}  // namespace
}  // namespace btforge
