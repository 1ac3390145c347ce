// Derived predicates end to end (docs/ARCHITECTURE.md, "Derived predicates"): tasks whose goal
// and preconditions are derived atoms (tests/model/derived/) are planned by the complete search,
// the tree reaches the goal in the symbolic world, and the executed actions, replayed by the
// independent interpreter of tests/model/pddl_semantics.hpp, reach the goal too.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/planner/solve.hpp"
#include "tests/model/against_interpreter.hpp"
#include "tests/model/pddl_semantics.hpp"

namespace btforge::model {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Planned {
  std::size_t steps = 0;
  planner::Result result;
};

Planned plan_and_validate(const std::string& name) {
  const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/tests/model/derived/";
  const std::string domain = slurp(dir + name + "-domain.pddl"), problem = slurp(dir + name + "-problem.pddl");
  Planned out;
  const LoadResult loaded = load_pddl_text(domain, name + "-domain.pddl", problem, name + "-problem.pddl");
  EXPECT_TRUE(loaded.domain) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics[0].str());
  if (!loaded.domain) return out;
  GroundResult gr = ground(*loaded.domain);
  EXPECT_TRUE(gr.grounded);
  if (!gr.grounded) return out;
  const Grounded& g = *gr.grounded;
  const planner::Problem p = planner::Problem::from_grounded(g);
  out.result = planner::solve(p);
  EXPECT_EQ(out.result.status, planner::Status::Solved) << out.result.reason;
  if (out.result.status != planner::Status::Solved) return out;
  const std::vector<ActionId> plan = planner::executed_plan(p, out.result.tree);
  const test::PddlSemantics sem(domain, problem);
  const auto s = replay_in_interpreter(sem, g, plan, &out.steps);
  if (!s) return out;
  EXPECT_TRUE(sem.goal_holds(*s)) << name << ": the plan does not reach the goal";
  return out;
}

TEST(DerivedPlan, TransitiveClosureGoalWithANegatedDerivedPrecondition) {
  const Planned p = plan_and_validate("reach");
  // seal(n3) while n3 is cut off, then n1 -> n5 -> n4.
  EXPECT_EQ(p.steps, 3u);
  EXPECT_NE(p.result.method.find("search"), std::string::npos) << p.result.method;
}

TEST(DerivedPlan, AboveOverOnGoal) {
  const Planned p = plan_and_validate("tower");
  // d on b, c on d, a on c: six steps.
  EXPECT_GE(p.steps, 6u);
  EXPECT_LE(p.steps, 8u);
}

TEST(DerivedPlan, PabtAloneSaysItLeavesDerivedPredicatesToTheSearch) {
  const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/tests/model/derived/";
  const LoadResult loaded =
      load_pddl_text(slurp(dir + "reach-domain.pddl"), "d.pddl", slurp(dir + "reach-problem.pddl"), "p.pddl");
  ASSERT_TRUE(loaded.domain);
  GroundResult gr = ground(*loaded.domain);
  ASSERT_TRUE(gr.grounded);
  const planner::Problem p = planner::Problem::from_grounded(*gr.grounded);
  planner::SolveOptions o;
  o.use_search = false;
  const planner::Result r = planner::solve(p, o);
  EXPECT_EQ(r.status, planner::Status::GaveUp);
  EXPECT_NE(r.reason.find("derived predicates"), std::string::npos) << r.reason;
}

TEST(DerivedPlan, RelaxedHeuristicsUseTheRulesAtNoCost) {
  const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/tests/model/derived/";
  const LoadResult loaded =
      load_pddl_text(slurp(dir + "reach-domain.pddl"), "d.pddl", slurp(dir + "reach-problem.pddl"), "p.pddl");
  ASSERT_TRUE(loaded.domain);
  GroundResult gr = ground(*loaded.domain);
  ASSERT_TRUE(gr.grounded);
  const Grounded& g = *gr.grounded;
  const State init = initial_state(g);
  std::vector<std::uint64_t> words((g.literal_count() + 63) / 64, 0);
  for (std::size_t l = 0; l < init.size(); ++l)
    if (init.test(l)) words[l >> 6] |= std::uint64_t{1} << (l & 63);
  planner::RelaxedHeuristic h(g, g.goal);
  // Two edges to open and one seal; the rules cost nothing and reach(n4) has no achiever.
  EXPECT_EQ(h.hmax(words.data()), 2);
  EXPECT_EQ(h.ff(words.data()), 3);
  const int lmcut = h.lmcut(words.data());
  EXPECT_GE(lmcut, 2);
  EXPECT_LE(lmcut, 3);
}

}  // namespace
}  // namespace btforge::model
