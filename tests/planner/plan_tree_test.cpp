// The plan-to-tree construction (btforge/planner/search/plan_tree.hpp) against its definition:
// ticked once in any state, the tree starts the action of the latest step whose regressed
// condition R_j holds (Success when the goal does, Failure when no R_j does), and from every
// state of the plan it ticks to the goal under both effect timings, on plans long enough to
// split many times; a plan whose conditions repeat a growing goal set stays near n log n nodes.
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/planner/search/plan_tree.hpp"
#include "planner_fixture.hpp"
#include "random_strips_gen.hpp"

namespace btforge::planner {
namespace {

// Evaluates conditions in a fixed state and records the one action a tick starts.
class FirstStart : public bt::World {
 public:
  explicit FirstStart(const model::State& s) : state_(s) {}
  bool evaluate(bt::LeafId c) override { return state_.test(bt::to_index(c)); }
  bt::Status start(bt::LeafId a) override {
    starts_.push_back(a);
    return bt::Status::Running;
  }
  bt::Status resume(bt::LeafId) override { return bt::Status::Running; }
  void halt(bt::LeafId) override {}
  void advance() override {}
  const std::vector<bt::LeafId>& starts() const { return starts_; }

 private:
  model::State state_;
  std::vector<bt::LeafId> starts_;
};

bool contains_all(const model::State& s, const std::vector<model::LiteralId>& ls) {
  for (model::LiteralId l : ls)
    if (!s.test(bt::to_index(l))) return false;
  return true;
}

struct WalkTask {
  std::vector<model::ActionId> plan;
  std::vector<model::LiteralId> goal;
  std::vector<model::State> states;  // along the plan, states[0] = init
};

// A random walk of at most `steps` applicable actions as the plan, and a random part of the
// state it ends in as the goal.
WalkTask walk_task(const model::Grounded& g, std::mt19937_64& rng, std::size_t steps) {
  WalkTask t;
  model::State s = model::initial_state(g);
  t.states.push_back(s);
  for (std::size_t k = 0; k < steps; ++k) {
    std::vector<model::ActionId> app;
    for (std::size_t a = 0; a < g.actions.size(); ++a)
      if (model::applicable(g, static_cast<model::ActionId>(a), s)) app.push_back(static_cast<model::ActionId>(a));
    if (app.empty()) break;
    const model::ActionId a = app[rng() % app.size()];
    model::apply(g, a, s);
    t.plan.push_back(a);
    t.states.push_back(s);
  }
  for (std::size_t l = 0; l < g.literal_names.size(); ++l)
    if (s.test(l) && (rng() % 3 == 0 || t.goal.empty())) t.goal.push_back(static_cast<model::LiteralId>(l));
  return t;
}

TEST(PlanTree, TicksTheLatestStepWhoseRegressedConditionHolds) {
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, true, 14, 30), "random.yaml");
    ASSERT_TRUE(l.ok()) << l.errors;
    const model::Grounded& g = *l.grounded;
    std::mt19937_64 rng(seed);
    const std::size_t steps = std::vector<std::size_t>{3, 12, 40, 150, 600, 2500}[seed % 6];
    const WalkTask t = walk_task(g, rng, steps);
    const bt::Tree tree = tree_from_plan(g, t.goal, t.plan);
    ASSERT_EQ(tree.structure_error(), "") << "seed " << seed;
    EXPECT_LE(static_cast<std::size_t>(tree.depth()), kPlanTreeMaxDepth) << "seed " << seed;
    const auto r = regress_plan(g, t.goal, t.plan);
    std::vector<model::State> probes = t.states;
    for (const model::State& s : t.states) {
      model::State flipped = s;
      for (int k = 0; k < 2; ++k) {
        const std::size_t lit = rng() % g.literal_names.size();
        flipped.set(lit, !flipped.test(lit));
      }
      probes.push_back(flipped);
    }
    for (const model::State& s : probes) {
      std::optional<std::size_t> latest;
      for (std::size_t j = r.size(); j-- > 0 && !latest;)
        if (contains_all(s, r[j])) latest = j;
      FirstStart world(s);
      bt::Executor ex(tree);
      const bt::Status st = ex.tick(world);
      if (!latest) {
        EXPECT_EQ(st, bt::Status::Failure) << "seed " << seed;
        EXPECT_TRUE(world.starts().empty()) << "seed " << seed;
      } else if (*latest == t.plan.size()) {
        EXPECT_EQ(st, bt::Status::Success) << "seed " << seed;
        EXPECT_TRUE(world.starts().empty()) << "seed " << seed;
      } else {
        EXPECT_EQ(st, bt::Status::Running) << "seed " << seed;
        ASSERT_EQ(world.starts().size(), 1u) << "seed " << seed;
        EXPECT_EQ(world.starts()[0], t.plan[*latest]) << "seed " << seed << ", step " << *latest;
      }
    }
    // From every state of the plan it ticks to the goal, never longer than the plan's rest.
    for (model::EffectTiming timing : {model::EffectTiming::AtCompletion, model::EffectTiming::AtSuccess})
      for (std::size_t k = 0; k < t.states.size(); k += 1 + t.states.size() / 25) {
        model::StripsWorld w(g, timing);
        w.reset();
        w.set_state(t.states[k]);
        bt::Executor ex(tree);
        bt::Status st = bt::Status::Running;
        for (std::size_t tick = 0; tick < 4 * t.plan.size() + 8 && st == bt::Status::Running; ++tick) st = ex.tick(w);
        ASSERT_EQ(st, bt::Status::Success) << "seed " << seed << " from step " << k;
        EXPECT_TRUE(contains_all(w.state(), t.goal)) << "seed " << seed << " from step " << k;
        EXPECT_LE(w.executed().size(), t.plan.size() - k) << "seed " << seed << " from step " << k;
      }
  }
}

// Visiting every cell of a line: R_j holds every cell visited so far, so the conditions of all
// steps together number n^2 / 2 (405,000 for 900 cells); the tree tests each visited cell at a
// few places per level of its halving of the plan instead.
TEST(PlanTree, RepeatedGoalsAreTestedAtLogarithmicallyManyPlaces) {
  const int n = 900;
  std::string y = "domain: line\ntypes: {cell: [";
  for (int i = 0; i < n; ++i) y += (i ? ", c" : "c") + std::to_string(i);
  y += "]}\npredicates: {at: [cell], visited: [cell], next: [cell, cell]}\n";
  y += "actions:\n  move: {params: {a: cell, b: cell}, pre: [at(a), next(a,b)], add: [at(b), visited(b)], del: "
       "[at(a)]}\n";
  y += "init: [at(c0), visited(c0)";
  for (int i = 0; i + 1 < n; ++i) y += ", next(c" + std::to_string(i) + ",c" + std::to_string(i + 1) + ")";
  y += "]\ngoal: [";
  for (int i = 0; i < n; ++i) y += (i ? ", visited(c" : "visited(c") + std::to_string(i) + ")";
  y += "]\n";
  const auto l = testing::load_text(y, "line.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.grounded;
  std::vector<model::ActionId> plan;
  for (int i = 0; i + 1 < n; ++i)
    for (std::size_t a = 0; a < g.actions.size(); ++a)
      if (g.actions[a].name == "move(c" + std::to_string(i) + ",c" + std::to_string(i + 1) + ")")
        plan.push_back(static_cast<model::ActionId>(a));
  ASSERT_EQ(plan.size(), static_cast<std::size_t>(n - 1));
  const bt::Tree tree = tree_from_plan(g, g.goal, plan);
  EXPECT_LE(static_cast<std::size_t>(tree.depth()), kPlanTreeMaxDepth);
  EXPECT_LT(tree.size(), static_cast<std::size_t>(40 * n));
  std::size_t executed = 0;
  model::State end;
  ASSERT_EQ(testing::tick_from_init(g, tree, model::initial_state(g), 4 * n, &executed, &end), bt::Status::Success);
  EXPECT_EQ(executed, plan.size());
  EXPECT_TRUE(contains_all(end, g.goal));
}

}  // namespace
}  // namespace btforge::planner
