// ADL end to end: invented ADL tasks (tests/model/adl/) are loaded, grounded and planned by
// btforge's planner, and the plan, printed as `plan --format plan` prints it, is replayed by the
// independent PDDL interpreter of tests/model/pddl_semantics.hpp to the goal.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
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

// Plans the task and replays the plan's shown actions in the interpreter; the plan's length.
// `max_variants` as GroundLimits::max_effect_variants (0: every conditional effect native).
std::size_t plan_and_validate(const std::string& name, std::size_t max_variants = GroundLimits{}.max_effect_variants) {
  const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/tests/model/adl/";
  const std::string domain = slurp(dir + name + "-domain.pddl"), problem = slurp(dir + name + "-problem.pddl");
  const LoadResult loaded = load_pddl_text(domain, name + "-domain.pddl", problem, name + "-problem.pddl");
  EXPECT_TRUE(loaded.domain) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics[0].str());
  if (!loaded.domain) return 0;
  GroundLimits limits;
  limits.max_effect_variants = max_variants;
  GroundResult gr = ground(*loaded.domain, limits);
  EXPECT_TRUE(gr.grounded);
  if (!gr.grounded) return 0;
  const Grounded& g = *gr.grounded;
  const planner::Problem p = planner::Problem::from_grounded(g);
  const planner::Result r = planner::solve(p);
  EXPECT_EQ(r.status, planner::Status::Solved) << r.reason;
  if (r.status != planner::Status::Solved) return 0;
  const std::vector<ActionId> plan = planner::executed_plan(p, r.tree);
  const test::PddlSemantics sem(domain, problem);
  std::size_t steps = 0;
  const auto s = replay_in_interpreter(sem, g, plan, &steps);
  if (!s) return 0;
  EXPECT_TRUE(sem.goal_holds(*s)) << name << ": the plan does not reach the goal";
  return steps;
}

TEST(AdlPlan, BriefcaseWithForallWhen) { EXPECT_GT(plan_and_validate("briefcase"), 4u); }
TEST(AdlPlan, ElevatorWithConditionalBoarding) { EXPECT_GT(plan_and_validate("elevator"), 5u); }
TEST(AdlPlan, KeysWithExistsPreconditionsAndGoal) { EXPECT_GT(plan_and_validate("keys"), 2u); }

// Conditional effects kept native (docs/ARCHITECTURE.md): the search plans with them, the tree
// regressed through the effects that fire along the plan executes to the goal in the symbolic
// world, and the interpreter agrees.
TEST(AdlPlan, BriefcaseWithNativeConditionalEffects) { EXPECT_GT(plan_and_validate("briefcase", 0), 4u); }
TEST(AdlPlan, ElevatorWithNativeConditionalEffects) { EXPECT_GT(plan_and_validate("elevator", 0), 5u); }

}  // namespace
}  // namespace btforge::model
