// The closing pass under random failures (btforge/planner/failure_closure.hpp): the shipped
// tree, ticked with random action failures as `btforge run --action-failure` ticks it, reaches
// the goal in every episode, and where the pass reports its closure complete the exhaustive
// exploration finds no hole.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "btforge/bt/executor.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/planner/failure_closure.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "random_strips_gen.hpp"

namespace btforge::planner {
namespace {

// The symbolic world with a seeded failure draw per applicable start (sim::SymbolicWorld's
// rule, without the sim module).
class FailingWorld : public model::StripsWorld {
 public:
  FailingWorld(const model::Grounded& g, double p, std::uint64_t seed) : StripsWorld(g), p_(p), rng_(seed) {}

 protected:
  bool fails_on_start(model::ActionId) override { return std::uniform_real_distribution<double>(0, 1)(rng_) < p_; }

 private:
  double p_;
  std::mt19937_64 rng_;
};

// Episodes as `btforge run` has them: ticked until Success; a Failure with nothing running is
// stuck (the state cannot change), other Failures are ticked again.
int goal_episodes(const Problem& p, const bt::Tree& tree, double failure, int episodes) {
  int reached = 0;
  for (int e = 0; e < episodes; ++e) {
    FailingWorld world(*p.grounded, failure, 1000 + static_cast<std::uint64_t>(e));
    world.reset();
    world.set_state(p.init);
    bt::Executor ex(tree);
    for (int t = 0; t < 20'000; ++t) {
      const bt::Status st = ex.tick(world);
      if (st == bt::Status::Success) {
        reached += world.goal_reached() ? 1 : 0;
        break;
      }
      if (st == bt::Status::Failure) {
        // One more tick from the same state ends the same way: a state with no way on.
        const model::State before = world.state();
        if (ex.tick(world) == bt::Status::Failure && world.state() == before) break;
      }
    }
  }
  return reached;
}

// The tree solve ships when the pass is off: the one the pass starts from.
Result solve_without_closure(const Problem& p) {
  SolveOptions open;
  open.failure_closure.enabled = false;
  return solve(p, open);
}

// The exploration finds holes in `tree`, and episodes with random failures hit them.
void expect_holes(const Problem& p, const bt::Tree& tree, double failure) {
  EXPECT_FALSE(explore_failures(p, tree, 100'000'000).holes.empty());
  EXPECT_LT(goal_episodes(p, tree, failure, 200), 200);
}

// The paint shop of the trial with four parts and two colours (tests/planner/data/paintshop4.yaml): the search's
// plan paints in another order than PA-BT's tree, so a random failure in the plan's branch hands
// the tick to PA-BT's and the two can take turns into a state neither covers.
TEST(FailureClosure, CombinedTreeReachesTheGoalUnderRandomFailures) {
  const auto l = testing::load_file("tests/planner/data/paintshop4.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Result before = solve_without_closure(p);
  ASSERT_EQ(before.status, Status::Solved) << before.reason;
  ASSERT_NE(before.method, "pabt") << "the task no longer ships the combined tree";
  expect_holes(p, before.tree, 0.2);

  const Result r = solve(p);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_TRUE(r.stats.closure_ran);
  EXPECT_TRUE(r.stats.closure_complete);
  EXPECT_GT(r.stats.holes_closed, 0u);
  EXPECT_EQ(r.stats.holes_left, 0u);
  EXPECT_EQ(goal_episodes(p, r.tree, 0.1, 200), 200);
  EXPECT_EQ(goal_episodes(p, r.tree, 0.2, 200), 200);
  // Undisturbed, the tree executes the same plan.
  EXPECT_EQ(executed_plan(p, r.tree), executed_plan(p, before.tree));
}

// A tree PA-BT made alone has holes too (tests/planner/data/kits.yaml): a random failure of
// fit_all moves the root's first Fallback on to fit_one(k1), after which the bare conditions
// fitted(k2..k4) fail on every tick. solve closes PA-BT's tree as it closes the combined one,
// whether the search ran or not. (Those bare goals are now expanded after planning, which closes
// these holes by itself: the pass is checked on the tree without that expansion, and the
// shipped tree has no hole left either way.)
TEST(FailureClosure, PabtTreeAloneIsClosed) {
  const auto l = testing::load_file("tests/planner/data/kits.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  {
    const Result expanded = solve(p);
    ASSERT_EQ(expanded.status, Status::Solved) << expanded.reason;
    EXPECT_EQ(expanded.stats.holes_found, 0u);
    EXPECT_EQ(goal_episodes(p, expanded.tree, 0.3, 200), 200);
  }
  SolveOptions pabt_only;
  pabt_only.use_search = false;
  pabt_only.limits.expand_bare_goals = false;
  SolveOptions bare;
  bare.limits.expand_bare_goals = false;
  SolveOptions as_planned;
  as_planned.failure_closure.enabled = false;
  as_planned.limits.expand_bare_goals = false;
  const Result before = solve(p, as_planned);
  ASSERT_EQ(before.status, Status::Solved) << before.reason;
  ASSERT_EQ(before.method, "pabt") << "the task no longer ships PA-BT's tree";
  expect_holes(p, before.tree, 0.3);

  for (const SolveOptions& o : {bare, pabt_only}) {
    const Result r = solve(p, o);
    ASSERT_EQ(r.status, Status::Solved) << r.reason;
    EXPECT_EQ(r.method, "pabt");
    EXPECT_TRUE(r.stats.closure_ran);
    EXPECT_TRUE(r.stats.closure_complete);
    EXPECT_GT(r.stats.holes_closed, 0u);
    EXPECT_EQ(r.stats.holes_left, 0u);
    EXPECT_LE(r.stats.closure_work, o.failure_closure.work);
    EXPECT_EQ(goal_episodes(p, r.tree, 0.1, 200), 200);
    EXPECT_EQ(goal_episodes(p, r.tree, 0.3, 200), 200);
    EXPECT_EQ(executed_plan(p, r.tree), executed_plan(p, before.tree));
  }

  // Where the pass cannot close a hole (here: no plan allowed) the tree shipped is PA-BT's own.
  SolveOptions no_plans = bare;
  no_plans.failure_closure.max_plans = 0;
  const Result open = solve(p, no_plans);
  ASSERT_EQ(open.status, Status::Solved) << open.reason;
  EXPECT_TRUE(open.stats.closure_ran);
  EXPECT_GT(open.stats.holes_left, 0u);
  EXPECT_TRUE(open.tree == before.tree);
}

// The pass leaves a tree without a hole as it was: tower3's and door's PA-BT trees, where a
// random failure leaves the state unchanged and the root retries.
TEST(FailureClosure, TreeWithoutHoleIsUnchanged) {
  for (const char* domain : {"domains/tower3.yaml", "domains/door.yaml"}) {
    const auto l = testing::load_file(domain);
    ASSERT_TRUE(l.ok()) << l.errors;
    const Result r = solve(l.problem());
    ASSERT_EQ(r.status, Status::Solved) << domain << ": " << r.reason;
    EXPECT_TRUE(r.stats.closure_ran) << domain;
    EXPECT_TRUE(r.stats.closure_complete) << domain;
    EXPECT_EQ(r.stats.holes_found, 0u) << domain;
    EXPECT_TRUE(r.tree == solve_without_closure(l.problem()).tree) << domain;
  }
}

// The pass stops on its budget of counted work, and says the closure is not complete.
TEST(FailureClosure, StopsOnItsBudget) {
  const auto l = testing::load_file("tests/planner/data/paintshop4.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Result before = solve_without_closure(p);
  ASSERT_EQ(before.status, Status::Solved) << before.reason;
  for (const std::uint64_t work : {std::uint64_t{2'000}, std::uint64_t{200'000}}) {
    bt::Tree tree = before.tree;
    ClosureOptions o;
    o.work = work;
    const ClosureReport c = close_failure_holes(p, tree, true, o, SolveOptions{});
    EXPECT_FALSE(c.complete) << work;
    // One configuration's ticks past the budget at most.
    EXPECT_LE(c.work, work + 64 * tree.size()) << work;
  }
}

// Random tasks: the pass on PA-BT's tree, the search's, and what solve ships. Where it reports
// its closure complete, the exhaustive exploration of the closed tree finds no hole, and the
// undisturbed run executes the same actions as the tree before.
TEST(FailureClosure, CompleteClosureLeavesNoHoleOnRandomTasks) {
  int checked = 0;
  std::uint32_t closed = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, true, 10, 16));
    ASSERT_TRUE(l.ok()) << l.errors;
    const Problem p = l.problem();
    for (int method = 0; method < 2; ++method) {
      SolveOptions o;
      o.failure_closure.enabled = false;
      o.limits.expand_bare_goals = false;  // PA-BT's holes were its bare goals
      o.use_search = method == 0;
      o.use_pabt = method == 1;
      const Result r = solve(p, o);
      if (r.status != Status::Solved) continue;
      bt::Tree tree = r.tree;
      const ClosureReport c = close_failure_holes(p, tree, false, ClosureOptions{}, SolveOptions{});
      ASSERT_TRUE(c.ran) << "seed " << seed;
      EXPECT_EQ(executed_plan(p, tree), executed_plan(p, r.tree)) << "seed " << seed;
      closed += c.holes_closed;
      if (!c.complete) continue;
      ++checked;
      const Exploration ex = explore_failures(p, tree, 1'000'000'000);
      EXPECT_TRUE(ex.complete) << "seed " << seed;
      EXPECT_TRUE(ex.holes.empty()) << "seed " << seed << " method " << method << ": " << ex.holes.size()
                                    << " holes after a complete closure";
    }
    const Result shipped = solve(p);
    if (shipped.status == Status::Solved && shipped.stats.closure_complete) {
      const Exploration ex = explore_failures(p, shipped.tree, 1'000'000'000);
      EXPECT_TRUE(ex.holes.empty()) << "seed " << seed << " (shipped)";
    }
  }
  EXPECT_GT(checked, 60);
  EXPECT_GT(closed, 0u) << "no random task had a hole to close";
}

}  // namespace
}  // namespace btforge::planner
