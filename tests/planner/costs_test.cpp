// Action costs in the complete search (btforge/planner/search/search, btforge/planner/heuristics/relaxed,
// btforge/planner/heuristics/landmarks): with GreedyOptions::costs the greedy search's heuristics count cost + 1 per
// action where the task has action costs, as LAMA's do, so its plan is the cheap one, not the short one; weighted A*
// counts costs in g and h.
#include <gtest/gtest.h>

#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/yaml_writer.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/planner/search/search.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"

namespace btforge::planner {
namespace {

// Two roads from s to t: the express one is 2 moves of cost 10, the country one 4 moves of cost
// 1. Only at(t) is a landmark, so at s the choice is FF's alone (its helpful action).
std::string roads_yaml(bool costs) {
  const std::string express = costs ? "    cost: 10\n" : "";
  const std::string country = costs ? "    cost: 1\n" : "";
  return R"(domain: roads
types:
  place: [s, e1, c1, c2, c3, t]
predicates:
  at: [place]
  express: [place, place]
  country: [place, place]
actions:
  drive:
    params: {x: place, y: place}
    pre: [at(x), express(x, y)]
    add: [at(y)]
    del: [at(x)]
)" + express +
         R"(  walk:
    params: {x: place, y: place}
    pre: [at(x), country(x, y)]
    add: [at(y)]
    del: [at(x)]
)" + country +
         R"(init: [at(s), express(s, e1), express(e1, t), country(s, c1), country(c1, c2), country(c2, c3),
  country(c3, t)]
goal: [at(t)]
)";
}

TEST(SearchCosts, GreedySearchFindsTheCheaperLongerPlan) {
  const auto l = testing::load_text(roads_yaml(true));
  ASSERT_TRUE(l.ok()) << l.errors;
  ASSERT_TRUE(has_action_costs(*l.grounded));
  GreedyOptions costed;
  costed.costs = true;
  const SearchResult r = greedy_search(l.problem(), {}, costed);
  ASSERT_EQ(r.outcome, SearchOutcome::Found) << r.reason;
  EXPECT_EQ(r.plan.size(), 4u);
  EXPECT_EQ(plan_cost(*l.grounded, r.plan), 4u);

  // Without costs in the heuristics (the default, LAMA-first's) the same search takes the
  // short, dear road: the task tells the two apart.
  const SearchResult u = greedy_search(l.problem(), {}, GreedyOptions{});
  ASSERT_EQ(u.outcome, SearchOutcome::Found) << u.reason;
  EXPECT_EQ(u.plan.size(), 2u);
  EXPECT_EQ(plan_cost(*l.grounded, u.plan), 20u);
}

TEST(SearchCosts, UnitTasksSearchAsBefore) {
  const auto l = testing::load_text(roads_yaml(false));
  ASSERT_TRUE(l.ok()) << l.errors;
  ASSERT_FALSE(has_action_costs(*l.grounded));
  GreedyOptions costed;
  costed.costs = true;
  const SearchResult r = greedy_search(l.problem(), {}, costed);
  ASSERT_EQ(r.outcome, SearchOutcome::Found) << r.reason;
  EXPECT_EQ(r.plan.size(), 2u);
}

TEST(SearchCosts, CostAwareFfCountsCostPlusOne) {
  const auto l = testing::load_text(roads_yaml(true));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const auto init = testing::packed(*p.grounded, p.init);
  RelaxedHeuristic h(*l.grounded, p.goal);
  EXPECT_EQ(h.ff(init.data()), 2);  // unit: the express road's two moves
  h.use_action_costs(true);
  EXPECT_EQ(h.ff(init.data()), 8);  // four country moves at 1 + 1
  EXPECT_EQ(h.plan_actions(), 4);
  EXPECT_EQ(h.hmax(init.data()), 2);  // the admissible bounds stay in steps
}

TEST(SearchCosts, SolveReturnsTheCheaperLongerPlan) {
  const auto l = testing::load_text(roads_yaml(true));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result r = solve(l.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  const auto plan = executed_plan(l.problem(), r.tree);
  EXPECT_EQ(plan_cost(*l.grounded, plan), 4u);
}

// `convert` (btforge/model/yaml_writer) keeps constant action costs: the YAML it writes grounds to the
// same actions at the same costs, and still asks plans to minimise them.
TEST(ConvertCosts, YamlKeepsConstantActionCosts) {
  const char* domain = R"((define (domain roads)
  (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (express ?a ?b - place) (country ?a ?b - place))
  (:functions (total-cost) - number)
  (:action drive :parameters (?x ?y - place)
    :precondition (and (at ?x) (express ?x ?y))
    :effect (and (at ?y) (not (at ?x)) (increase (total-cost) 10)))
  (:action walk :parameters (?x ?y - place)
    :precondition (and (at ?x) (country ?x ?y))
    :effect (and (at ?y) (not (at ?x)) (increase (total-cost) 1))))
)";
  const char* problem = R"((define (problem p) (:domain roads)
  (:objects s e1 c1 t - place)
  (:init (at s) (express s e1) (express e1 t) (country s c1) (country c1 t))
  (:goal (at t))
  (:metric minimize (total-cost)))
)";
  const auto pddl = testing::from_load(model::load_pddl_text(domain, "d.pddl", problem, "p.pddl"));
  ASSERT_TRUE(pddl.ok()) << pddl.errors;
  ASSERT_TRUE(has_action_costs(*pddl.grounded));
  const std::string yaml = model::to_yaml(*pddl.domain, "converted");
  EXPECT_NE(yaml.find("cost: 10"), std::string::npos) << yaml;
  const auto back = testing::load_text(yaml, "converted.yaml");
  ASSERT_TRUE(back.ok()) << back.errors << yaml;
  ASSERT_TRUE(has_action_costs(*back.grounded));
  ASSERT_EQ(back.grounded->action_count(), pddl.grounded->action_count());
  for (std::size_t a = 0; a < pddl.grounded->action_count(); ++a) {
    EXPECT_EQ(back.grounded->actions[a].cost, pddl.grounded->actions[a].cost) << a;
    EXPECT_EQ(back.grounded->actions[a].pre, pddl.grounded->actions[a].pre) << a;
  }
  // The cheaper plan (walk twice, cost 2) from either file.
  const Result r = solve(back.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(plan_cost(*back.grounded, executed_plan(back.problem(), r.tree)), 2u);
}

// A goal whose only achiever was left out at grounding because :init gives its cost no value:
// the reason names that grounding and its cost, not "no action adds it" alone (which, of a
// domain whose action does add the goal, reads as false).
TEST(SolveCosts, UnreachableGoalNamesTheAchieverLeftOutForItsCost) {
  const std::string domain = R"((define (domain roads)
  (:requirements :typing :action-costs)
  (:types city)
  (:predicates (at ?c - city) (road ?a ?b - city))
  (:functions (total-cost) - number (dist ?a ?b - city) - number)
  (:action drive :parameters (?a ?b - city)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (dist ?a ?b)))))
)";
  const std::string problem = R"((define (problem roads-1) (:domain roads)
  (:objects s g - city)
  (:init (at s) (road s g) (= (total-cost) 0))
  (:goal (at g)) (:metric minimize (total-cost)))
)";
  const auto l = testing::from_load(model::load_pddl_text(domain, "d.pddl", problem, "p.pddl"));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result r = solve(l.problem());
  EXPECT_EQ(r.status, Status::Unreachable);
  EXPECT_NE(r.reason.find("at(g): no action adds it: its achiever drive(s,g) was left out because its cost "
                          "(dist s g) is undefined in the problem's init"),
            std::string::npos)
      << r.reason;
  SolveOptions only_pabt;
  only_pabt.use_search = false;
  const Result pabt = solve(l.problem(), only_pabt);
  EXPECT_NE(pabt.reason.find("drive(s,g) was left out because its cost (dist s g) is undefined"), std::string::npos)
      << pabt.reason;
}

}  // namespace
}  // namespace btforge::planner
