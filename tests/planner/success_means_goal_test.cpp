// A planned tree's Success means its goal holds: for every planner method, under both effect
// timings (model::EffectTiming: effects at the end of the completing tick, or only when the
// action returns Success, as BehaviorTree.CPP users see them), ticked from init and from states
// a random walk reaches (a disturbance's states), and for the BehaviorTree.CPP XML read back.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/xml.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/planner/search/plan_tree.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "random_strips_gen.hpp"

namespace btforge::planner {
namespace {

using model::EffectTiming;

struct Method {
  const char* name;
  SolveOptions options;
};

std::vector<Method> methods() {
  std::vector<Method> out;
  out.push_back({"solve", SolveOptions{}});
  SolveOptions search;
  search.use_pabt = false;
  out.push_back({"search", search});
  SolveOptions pabt;
  pabt.use_search = false;
  out.push_back({"pabt", pabt});
  return out;
}

// Ticks `tree` from `start` for at most `max_ticks`; every root Success must come with the goal
// holding. Returns whether the root reached Success; fills `problem` with what went wrong.
bool run_checked(const model::Grounded& g, const bt::Tree& tree, const model::State& start, EffectTiming timing,
                 std::uint64_t max_ticks, std::string& problem) {
  model::StripsWorld world(g, timing);
  world.reset();
  world.set_state(start);
  bt::Executor ex(tree);
  for (std::uint64_t t = 0; t < max_ticks; ++t) {
    const bt::Status s = ex.tick(world);
    if (s == bt::Status::Success) {
      if (!world.goal_reached()) {
        problem = "Success at tick " + std::to_string(t) + " with " + std::to_string(world.unmet_goals().size()) +
                  " goal literal(s) false, e.g. " + g.literal_name(world.unmet_goals()[0]);
        return false;
      }
      return true;
    }
    if (s == bt::Status::Failure) return false;
  }
  return false;
}

// A state `steps` random applicable actions away from init.
model::State random_walk(const model::Grounded& g, std::uint64_t seed, int steps) {
  std::mt19937_64 rng(seed);
  model::State s = model::initial_state(g);
  for (int k = 0; k < steps; ++k) {
    std::vector<model::ActionId> app;
    for (std::size_t a = 0; a < g.actions.size(); ++a)
      if (model::applicable(g, static_cast<model::ActionId>(a), s)) app.push_back(static_cast<model::ActionId>(a));
    if (app.empty()) break;
    model::apply(g, app[rng() % app.size()], s);
  }
  return s;
}

// Checks every method's tree on `g`: from init it reaches Success under both timings (when
// solved), and from random states Success never comes before the goal.
void check_task(const model::Grounded& g, const std::string& label, bool must_solve) {
  const Problem p = Problem::from_grounded(g);
  for (const Method& m : methods()) {
    const Result r = solve(p, m.options);
    if (r.status != Status::Solved) {
      if (must_solve && std::string(m.name) == "solve") ADD_FAILURE() << label << ": not solved: " << r.reason;
      continue;
    }
    const std::uint64_t budget = 200 + 40 * (r.stats.executed_actions + 1);
    std::vector<std::pair<std::string, bt::Tree>> trees = {{"tree", r.tree}};
    const bt::TreeParse back = bt::parse_btcpp_xml(bt::to_btcpp_xml(r.tree, g.vocabulary), g.vocabulary);
    ASSERT_TRUE(back.ok()) << label << " " << m.name << ": the XML does not read back: " << back.error->message << "\n"
                           << bt::to_btcpp_xml(r.tree, g.vocabulary);
    trees.push_back({"xml", back.tree});
    for (const auto& [kind, tree] : trees)
      for (EffectTiming timing : {EffectTiming::AtCompletion, EffectTiming::AtSuccess}) {
        const std::string where = label + " [" + m.name + ", " + kind + ", " +
                                  (timing == EffectTiming::AtSuccess ? "effects at Success" : "effects at completion") +
                                  "]";
        std::string problem;
        EXPECT_TRUE(run_checked(g, tree, p.init, timing, budget, problem)) << where << ": from init: " << problem;
        for (std::uint64_t seed = 1; seed <= 6; ++seed) {
          problem.clear();
          run_checked(g, tree, random_walk(g, seed, static_cast<int>(seed * 3)), timing, budget, problem);
          EXPECT_TRUE(problem.empty()) << where << ": from walk " << seed << ": " << problem;
        }
      }
  }
}

class ShippedDomain : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedDomain, SuccessOnlyWhenTheGoalHolds) {
  const auto l = testing::load_file(std::string("domains/") + GetParam() + ".yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  check_task(*l.grounded, GetParam(), true);
}

INSTANTIATE_TEST_SUITE_P(Domains, ShippedDomain,
                         ::testing::Values("tower3", "tower5", "towers2x3", "towers4x3", "reverse4", "split5",
                                           "mixed16", "croissant", "sussman", "blocking", "door", "blocksworld4"));

TEST(PddlExamples, SuccessOnlyWhenTheGoalHolds) {
  for (const char* name : {"blocksworld", "door", "logistics"}) {
    const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/domains/pddl/";
    const auto l =
        testing::from_load(model::load_pddl_files(dir + name + "-domain.pddl", dir + name + "-problem.pddl"));
    ASSERT_TRUE(l.ok()) << name << ": " << l.errors;
    check_task(*l.grounded, name, true);
  }
}

TEST(RandomTasks, SuccessOnlyWhenTheGoalHolds) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, true), "random" + std::to_string(seed));
    ASSERT_TRUE(l.ok()) << l.errors;
    check_task(*l.grounded, "random task " + std::to_string(seed), false);
  }
}

// An ADL goal (exists, forall) after a disturbance: once the tree has reached it, a sensor reading
// (StripsWorld::set_state) reopens a window, so the goal formula is false again. The root must not
// go on returning Success, nor the world report the goal; a later Success must come with it.
// The goal compiles to a derived atom (docs/ARCHITECTURE.md, "ADL", Goals); an atom added once by
// an action would stay true. Neither the tree nor its XML may hold an action that is not the task's.
TEST(AdlGoal, SuccessOnlyWhileTheFormulaHoldsAfterADisturbance) {
  const auto l = testing::from_load(model::load_pddl_text(
      "(define (domain museum) (:requirements :adl) (:types window key)\n"
      " (:predicates (open ?w - window) (armed) (left) (have ?k - key) (vip ?k - key))\n"
      " (:action close :parameters (?w - window) :precondition (open ?w) :effect (not (open ?w)))\n"
      " (:action arm :parameters () :precondition (forall (?w - window) (not (open ?w))) :effect (armed))\n"
      " (:action leave :parameters () :precondition (armed) :effect (left))\n"
      " (:action take-key :parameters (?k - key) :precondition (and (not (left)) (imply (vip ?k) (armed)))\n"
      "  :effect (have ?k)))\n",
      "museum-d.pddl",
      "(define (problem p) (:domain museum) (:objects w1 w2 - window k1 k2 - key)\n"
      " (:init (open w1) (open w2) (vip k1))\n"
      " (:goal (and (left) (exists (?k - key) (and (have ?k) (vip ?k))) (forall (?w - window) (not (open ?w))))))\n",
      "museum-p.pddl"));
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.grounded;
  for (std::size_t a = 0; a < g.actions.size(); ++a)
    EXPECT_FALSE(g.domain->action(g.actions[a].template_index).auxiliary) << g.actions[a].name;
  model::LiteralId open_w1 = -1;
  for (std::size_t i = 0; i < g.literal_count(); ++i)
    if (g.literal_name(static_cast<model::LiteralId>(i)) == "open(w1)") open_w1 = static_cast<model::LiteralId>(i);
  ASSERT_GE(open_w1, 0);
  check_task(g, "museum", true);
  const Problem p = Problem::from_grounded(g);
  for (const Method& m : methods()) {
    const Result r = solve(p, m.options);
    if (r.status != Status::Solved) {
      EXPECT_STRNE(m.name, "solve") << r.reason;
      continue;
    }
    const std::string xml = bt::to_btcpp_xml(r.tree, g.vocabulary);
    EXPECT_EQ(xml.find("ReachGoal"), std::string::npos) << m.name << ":\n" << xml;
    const bt::TreeParse back = bt::parse_btcpp_xml(xml, g.vocabulary);
    ASSERT_TRUE(back.ok()) << m.name << ": " << back.error->message;
    for (const bt::Tree* tree : {&r.tree, &back.tree})
      for (EffectTiming timing : {EffectTiming::AtCompletion, EffectTiming::AtSuccess}) {
        const std::string where = std::string(m.name) + (tree == &r.tree ? " tree" : " xml") +
                                  (timing == EffectTiming::AtSuccess ? ", effects at Success" : "");
        model::StripsWorld world(g, timing);
        world.reset();
        bt::Executor ex(*tree);
        bt::Status st = bt::Status::Running;
        for (int t = 0; t < 400 && st == bt::Status::Running; ++t) st = ex.tick(world);
        ASSERT_EQ(st, bt::Status::Success) << where;
        ASSERT_TRUE(world.goal_reached()) << where;
        model::State disturbed = world.state();
        disturbed.set(bt::to_index(open_w1));
        world.set_state(disturbed);
        EXPECT_FALSE(world.goal_reached()) << where << ": the goal test missed the reopened window";
        // Whether the tree closes the window again is not asked: PA-BT leaves a condition that
        // held on its run from init unexpanded, and a plan's tree may fail off its plan.
        for (int t = 0; t < 400; ++t) {
          st = ex.tick(world);
          if (st == bt::Status::Failure) break;
          if (st != bt::Status::Success) continue;
          EXPECT_FALSE(world.state().test(bt::to_index(open_w1))) << where << ": Success with w1 open at tick " << t;
          EXPECT_TRUE(world.goal_reached()) << where;
          break;
        }
      }
  }
}

// A plan too long for a chain within kPlanTreeMaxDepth is split, and the tree still succeeds
// exactly at the goal and exports within the XML depth limit.
TEST(PlanTree, LongPlansStayShallowAndReachTheGoal) {
  // A counter: step(i) needs at(i) and moves to at(i+1); the goal is at(N).
  const int n = 300;
  std::string y = "domain: counter\ntypes: {cell: [";
  for (int i = 0; i <= n; ++i) y += (i ? ", c" : "c") + std::to_string(i);
  y += "]}\npredicates: {at: [cell], next: [cell, cell]}\n";
  y += "actions:\n  step: {params: {a: cell, b: cell}, pre: [at(a), next(a,b)], add: [at(b)], del: [at(a)]}\n";
  y += "init: [at(c0)";
  for (int i = 0; i < n; ++i) y += ", next(c" + std::to_string(i) + ",c" + std::to_string(i + 1) + ")";
  y += "]\ngoal: [at(c" + std::to_string(n) + ")]\n";
  const auto l = testing::load_text(y, "counter.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.grounded;
  std::vector<model::ActionId> plan;
  for (int i = 0; i < n; ++i)
    for (std::size_t a = 0; a < g.actions.size(); ++a)
      if (g.actions[a].name == "step(c" + std::to_string(i) + ",c" + std::to_string(i + 1) + ")")
        plan.push_back(static_cast<model::ActionId>(a));
  ASSERT_EQ(plan.size(), static_cast<std::size_t>(n));
  const bt::Tree tree = tree_from_plan(g, g.goal, plan);
  EXPECT_LE(static_cast<std::size_t>(tree.depth()), kPlanTreeMaxDepth);
  EXPECT_LT(tree.size(), static_cast<std::size_t>(6 * n));  // 1,543 nodes: a flat Fallback would have some 900
  for (EffectTiming timing : {EffectTiming::AtCompletion, EffectTiming::AtSuccess}) {
    std::string problem;
    EXPECT_TRUE(run_checked(g, tree, model::initial_state(g), timing, 4 * n, problem)) << problem;
    // From the middle of the plan (a disturbance moved the counter on) it resumes there.
    for (int k : {1, 7, 150, 299}) {
      model::State s = model::initial_state(g);
      for (std::size_t i = 0; i < static_cast<std::size_t>(k); ++i) model::apply(g, plan[i], s);
      model::StripsWorld world(g, timing);
      world.set_state(s);
      bt::Executor ex(tree);
      bt::Status st = bt::Status::Running;
      for (int t = 0; t < 4 * n && st == bt::Status::Running; ++t) st = ex.tick(world);
      EXPECT_EQ(st, bt::Status::Success);
      EXPECT_EQ(world.executed().size(), static_cast<std::size_t>(n - k)) << "from step " << k;
    }
  }
}

}  // namespace
}  // namespace btforge::planner
