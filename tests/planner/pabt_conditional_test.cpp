// PA-BT with conditional effects kept native (docs/ARCHITECTURE.md, "Conditional effects kept
// native"): an action that adds l under a condition is an achiever of l under that condition.
// Its tree, ticked from init in the symbolic world (model::apply's semantics), reaches the goal,
// and its exports read back; on random ADL tasks PA-BT never claims a success it does not reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/bt/xml.hpp"
#include "btforge/model/effects.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/planner/solve.hpp"
#include "tests/model/adl_generator.hpp"
#include "tests/model/against_interpreter.hpp"
#include "tests/model/pddl_semantics.hpp"

namespace btforge::planner {
namespace {

using model::EffectTiming;

// Ticks `tree` from init; true when the root succeeds, and then the goal must hold.
bool reaches_goal(const model::Grounded& g, const bt::Tree& tree, EffectTiming timing, std::uint64_t max_ticks) {
  model::StripsWorld world(g, timing);
  world.reset();
  world.set_state(model::initial_state(g));
  bt::Executor ex(tree);
  for (std::uint64_t t = 0; t < max_ticks; ++t) {
    const bt::Status s = ex.tick(world);
    if (s == bt::Status::Success) {
      EXPECT_TRUE(world.goal_reached()) << "Success with the goal false";
      return world.goal_reached();
    }
  }
  return false;
}

struct Loaded {
  model::LoadResult loaded;
  model::GroundResult ground;
};

Loaded load_native(const std::string& domain, const std::string& problem) {
  Loaded out;
  out.loaded = model::load_pddl_text(domain, "d.pddl", problem, "p.pddl");
  EXPECT_TRUE(out.loaded.domain) << (out.loaded.diagnostics.empty() ? "" : out.loaded.diagnostics[0].message);
  if (!out.loaded.domain) return out;
  model::GroundLimits limits;
  limits.max_effect_variants = 0;  // every conditional effect stays native
  out.ground = model::ground(*out.loaded.domain, limits);
  EXPECT_TRUE(out.ground.grounded);
  return out;
}

// The lamp lights only when flipped under power: flip's conditional effect is the goal's only
// achiever, and its condition needs plug first; unplug (power's only deleter) must not run after.
const char* kLampDomain =
    "(define (domain lamp) (:requirements :adl)\n"
    " (:predicates (power) (lit) (clean))\n"
    " (:action plug :parameters () :precondition (not (power)) :effect (and (power) (not (clean))))\n"
    " (:action wipe :parameters () :precondition (not (power)) :effect (clean))\n"
    " (:action flip :parameters () :precondition (and)\n"
    "  :effect (and (when (power) (lit)) (when (not (power)) (not (lit)))))\n"
    " (:action unplug :parameters () :precondition (power) :effect (not (power))))\n";
const char* kLampProblem = "(define (problem p) (:domain lamp) (:init) (:goal (and (lit) (clean))))\n";

TEST(PabtConditional, AchieverUnderItsConditionSolvesWithPabt) {
  const Loaded l = load_native(kLampDomain, kLampProblem);
  ASSERT_TRUE(l.ground.grounded);
  const model::Grounded& g = *l.ground.grounded;
  ASSERT_TRUE(model::has_conditional(g));
  const Problem p = Problem::from_grounded(g);
  SolveOptions pabt_only;
  pabt_only.use_search = false;
  const Result r = solve(p, pabt_only);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "pabt");
  for (EffectTiming timing : {EffectTiming::AtCompletion, EffectTiming::AtSuccess})
    EXPECT_TRUE(reaches_goal(g, r.tree, timing, 400)) << bt::to_genome(r.tree, g.vocabulary);
  const bt::TreeParse xml = bt::parse_btcpp_xml(bt::to_btcpp_xml(r.tree, g.vocabulary), g.vocabulary);
  ASSERT_TRUE(xml.ok()) << xml.error->message;
  EXPECT_TRUE(reaches_goal(g, xml.tree, EffectTiming::AtSuccess, 400));
  const bt::GenomeParse genome = bt::parse_genome(bt::to_genome(r.tree, g.vocabulary), g.vocabulary);
  ASSERT_TRUE(genome.ok());
  EXPECT_TRUE(reaches_goal(g, genome.tree, EffectTiming::AtCompletion, 400));
  // The default pipeline keeps PA-BT's tree too.
  const Result all = solve(p);
  ASSERT_EQ(all.status, Status::Solved) << all.reason;
  EXPECT_TRUE(reaches_goal(g, all.tree, EffectTiming::AtCompletion, 400));
}

// Random ADL tasks (tests/model/adl_generator.hpp) with every conditional effect native: a tree
// PA-BT calls solved reaches the goal from init in the symbolic world under both timings, and
// the actions it executes are a plan the independent interpreter accepts; otherwise it gave up.
TEST(PabtConditionalProperty, RandomAdlTasksSolvedOnlyWhenTheTreeReachesTheGoal) {
  int native_tasks = 0, solved = 0, acting = 0, with_actions = 0;
  for (unsigned seed = 1; seed <= 150; ++seed) {
    test::AdlGenerator gen(seed);
    const std::string domain = gen.domain(), problem = gen.accepted_problem(domain);
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + domain + problem);
    const Loaded l = load_native(domain, problem);
    if (!l.ground.grounded) continue;
    const model::Grounded& g = *l.ground.grounded;
    const bool native = model::has_conditional(g);
    native_tasks += native;
    const Problem p = Problem::from_grounded(g);
    SolveOptions pabt_only;
    pabt_only.use_search = false;
    const Result r = solve(p, pabt_only);
    if (r.status != Status::Solved) continue;
    ASSERT_EQ(r.method, "pabt");
    ++solved;
    acting += native && std::any_of(r.tree.nodes().begin(), r.tree.nodes().end(),
                                    [](const bt::Node& n) { return n.kind == bt::NodeKind::Action; });
    with_actions += native && r.stats.executed_actions > 0;
    const std::uint64_t budget = 200 + 40 * (r.stats.executed_actions + 1);
    for (EffectTiming timing : {EffectTiming::AtCompletion, EffectTiming::AtSuccess})
      EXPECT_TRUE(reaches_goal(g, r.tree, timing, budget)) << bt::to_genome(r.tree, g.vocabulary);
    const bt::TreeParse xml = bt::parse_btcpp_xml(bt::to_btcpp_xml(r.tree, g.vocabulary), g.vocabulary);
    ASSERT_TRUE(xml.ok()) << xml.error->message;
    EXPECT_TRUE(reaches_goal(g, xml.tree, EffectTiming::AtSuccess, budget));
    const test::PddlSemantics sem(domain, problem);
    std::size_t steps = 0;
    const auto end = model::replay_in_interpreter(sem, g, executed_plan(p, r.tree), &steps);
    ASSERT_TRUE(end.has_value());
    EXPECT_TRUE(sem.goal_holds(*end)) << "the executed plan does not reach the goal";
  }
  // The generator must give native effects, and PA-BT must plan those tasks itself. Of the 63
  // native tasks 36 are solvable (PA-BT proves the other 27 unsolvable or gives up on them), and
  // the goal of 31 of those already holds in init: PA-BT alone plans the 5 that need actions. A
  // tree with an action can re-achieve its goal after a disturbance: 12 of the 36 (5 before the
  // bare goals were expanded, pabt.cpp expand_bare_goals). The other 24 have nothing to act on:
  // 11 goals no action adds, 7 goal atoms with an empty rule (always true), 6 goal atoms whose
  // chosen body no usable action adds (seed 126's other body could be had: solve.cpp plans one
  // body). The floor of 20 trees with more than one node (24 at 0f99709, 21 just before goals
  // compiled to an atom) counted reach-goal's bookkeeping step and trees that test a goal atom
  // and then its body (bench/RESULTS.md, "PA-BT on compiled goals").
  EXPECT_GT(native_tasks, 50);
  EXPECT_GE(with_actions, 5) << solved << " solved";
  EXPECT_GE(acting, 12) << solved << " solved";
}

}  // namespace
}  // namespace btforge::planner
