// PA-BT on compiled goals (btforge/planner/solve.cpp, pabt_for_compiled_goal) and the reactivity
// of PA-BT's trees to a disturbance of the goal (btforge/planner/pabt/pabt.cpp,
// expand_bare_goals): the disjuncts share one budget of counted work, and a goal condition that
// held from init is still re-achieved after a sensor falsifies it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/model/axioms.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "tests/support/blocksworld_gen.hpp"

namespace btforge::planner {
namespace {

// The net's clock (Limits::cpu_clock) as a witness of the work done: each plan() reads it at its
// start with 0 and then with its counted work so far, so the largest reading between two starts
// is (within a poll) what that call spent, whatever the result reports.
thread_local std::vector<std::uint64_t> readings;
double record(std::uint64_t work) {
  readings.push_back(work);
  return 0.0;
}
std::uint64_t work_read() {
  std::uint64_t total = 0, call = 0;
  for (std::uint64_t w : readings) {
    if (w == 0) {
      total += call;
      call = 0;
    }
    call = std::max(call, w);
  }
  return total + call;
}

// The goal list of a random Blocksworld instance's YAML (tests/support/blocksworld_gen.hpp).
std::string goal_list(const std::string& yaml) {
  const std::size_t at = yaml.find("\ngoal: ") + 7;
  return yaml.substr(at, yaml.find('\n', at) - at);
}

// Twelve blocks whose goal is either of two random towers' goals: a goal atom with two rules.
std::string either_tower_yaml() {
  std::string y = testing::blocksworld_yaml(12, 3);
  const std::string a = goal_list(y), b = goal_list(testing::blocksworld_yaml(12, 5));
  y.replace(y.find("\ngoal: ") + 7, a.size(), "{or: [" + a + ", " + b + "]}");
  return y;
}

// Each disjunct needs more than the budget, so each run stops at it: the old code gave each the
// whole budget and spent twice as much. Now the second runs on what the first left (nothing), and
// the result counts all of it.
TEST(PabtCompiledGoal, DisjunctsShareOneBudget) {
  const auto l = testing::load_text(either_tower_yaml(), "either.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  ASSERT_TRUE(model::has_derived(*l.grounded));
  SolveOptions pabt_only;
  pabt_only.use_search = false;
  pabt_only.quality_check = false;
  const Result free_run = solve(l.problem(), pabt_only);
  ASSERT_EQ(free_run.status, Status::Solved) << free_run.reason;
  ASSERT_GT(free_run.stats.work, 3000u);
  pabt_only.limits.max_work = 4000;  // far below what either disjunct needs
  pabt_only.limits.cpu_clock = record;
  pabt_only.limits.net_poll_work = 1;
  readings.clear();
  const Result r = solve(l.problem(), pabt_only);
  EXPECT_NE(r.status, Status::Solved);
  // A run stops at its first tick past the budget, after the expansion before it (some hundred
  // units on twelve blocks); the net's last reading is before that tick.
  const std::uint64_t overrun = pabt_only.limits.max_work / 4;
  EXPECT_LE(work_read(), pabt_only.limits.max_work + overrun);
  EXPECT_GE(r.stats.work, pabt_only.limits.max_work);
  EXPECT_LE(r.stats.work, pabt_only.limits.max_work + overrun);
  EXPECT_NE(r.reason.find("within its budget"), std::string::npos) << r.reason;
}

// A house: windows to close, a vip key to take before leaving, a floor that no action dries. A
// sensor then reopens a window that was closed from the start (airing makes open(w1) reachable,
// so close(w1) is grounded).
const char* kHouseDomain =
    "(define (domain house) (:requirements :adl :typing)\n"
    " (:types key window)\n"
    " (:predicates (left) (have ?k - key) (vip ?k - key) (open ?w - window) (dry))\n"
    " (:action spill :parameters () :precondition (and) :effect (not (dry)))\n"
    " (:action take :parameters (?k - key) :precondition (not (left)) :effect (have ?k))\n"
    " (:action leave :parameters () :precondition (and) :effect (left))\n"
    " (:action air :parameters (?w - window) :precondition (not (left)) :effect (open ?w))\n"
    " (:action close :parameters (?w - window) :precondition (open ?w) :effect (not (open ?w))))\n";

std::string house_problem(const std::string& goal) {
  return "(define (problem p) (:domain house) (:objects k1 k2 - key w1 w2 - window)\n"
         " (:init (vip k1) (vip k2) (open w2) (dry))\n (:goal " +
         goal + "))\n";
}

// Whether `tree`, ticked from init to Success, reaches the goal again after a sensor reports
// `reopened` true in the goal state ("!l": l false).
void reachieves_after_disturbance(const model::Grounded& g, const bt::Tree& tree, const std::string& reopened) {
  model::StripsWorld world(g);
  world.reset();
  world.set_state(model::initial_state(g));
  bt::Executor ex(tree);
  bt::Status st = bt::Status::Running;
  for (int t = 0; t < 200 && st != bt::Status::Success; ++t) st = ex.tick(world);
  ASSERT_EQ(st, bt::Status::Success) << bt::to_genome(tree, g.vocabulary);
  ASSERT_TRUE(world.goal_reached());
  const bool falsified = reopened[0] == '!';
  const std::string atom = falsified ? reopened.substr(1) : reopened;
  model::LiteralId sensed = -1;
  for (std::size_t i = 0; i < g.literal_count(); ++i)
    if (g.literal_name(static_cast<model::LiteralId>(i)) == atom) sensed = static_cast<model::LiteralId>(i);
  ASSERT_GE(sensed, 0) << atom;
  model::State disturbed = world.state();
  if (falsified)
    disturbed.reset(bt::to_index(sensed));
  else
    disturbed.set(bt::to_index(sensed));
  world.set_state(disturbed);
  ASSERT_FALSE(world.goal_reached());
  st = bt::Status::Running;
  for (int t = 0; t < 200 && st == bt::Status::Running; ++t) st = ex.tick(world);
  EXPECT_EQ(st, bt::Status::Success) << "not re-achieved: " << bt::to_genome(tree, g.vocabulary);
  EXPECT_TRUE(world.goal_reached());
}

struct House {
  model::LoadResult loaded;
  model::GroundResult ground;
};
House load_house(const std::string& goal) {
  House h;
  h.loaded = model::load_pddl_text(kHouseDomain, "d.pddl", house_problem(goal), "p.pddl");
  EXPECT_TRUE(h.loaded.domain) << (h.loaded.diagnostics.empty() ? "" : h.loaded.diagnostics[0].str());
  if (h.loaded.domain) h.ground = model::ground(*h.loaded.domain);
  return h;
}

// Plans the house for `goal` with PA-BT alone and with the default pipeline; a sensor then
// reports `sensed` in the goal state, and each tree must reach the goal again.
void check_house(const std::string& goal, bool compiled, const std::string& sensed = "open(w1)") {
  const House h = load_house(goal);
  ASSERT_TRUE(h.ground.grounded);
  const model::Grounded& g = *h.ground.grounded;
  ASSERT_EQ(model::has_derived(g), compiled);
  const Problem p = Problem::from_grounded(g);
  SolveOptions pabt_only;
  pabt_only.use_search = false;
  const Result r = solve(p, pabt_only);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "pabt");
  EXPECT_EQ(r.stats.nodes, r.tree.size());
  reachieves_after_disturbance(g, r.tree, sensed);
  const Result all = solve(p);
  ASSERT_EQ(all.status, Status::Solved) << all.reason;
  reachieves_after_disturbance(g, all.tree, sensed);
}

// w1 is closed from init, so PA-BT never had to expand not open(w1): it stayed a bare condition
// and the disturbed tree failed on it.
TEST(PabtReactiveGoal, ConjunctiveGoalReachievedAfterADisturbance) {
  check_house("(and (left) (have k1) (forall (?w - window) (not (open ?w))))", false);
}

// The same with an exists over two vip keys: a goal atom with one rule per key, planned for one
// body under Fallback(goal-reached, tree).
TEST(PabtReactiveGoal, CompiledGoalReachievedAfterADisturbance) {
  check_house("(and (left) (exists (?k - key) (and (have ?k) (vip ?k))) (forall (?w - window) (not (open ?w))))", true);
}

}  // namespace
}  // namespace btforge::planner
