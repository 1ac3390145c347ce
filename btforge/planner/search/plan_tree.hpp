#pragma once
// A sequential plan turned into a reactive tree by regression (the triangle-table /
// teleo-reactive construction; "Behavior Trees in Robotics and AI", section 7.1 on
// backchaining). For plan a_0..a_{n-1} and goal G, R_n = G and R_i = (R_{i+1} \ add(a_i)) ∪
// pre(a_i): R_i is what must hold so that a_i..a_{n-1} reach the goal.
//
// Each tick runs the action of the latest step whose R_i holds, so the tree resumes from
// whatever step the world is in, skips steps a disturbance did for it and redoes steps a
// disturbance undid, as long as the state satisfies some R_i. The tree returns Success only
// when the goal holds, also when effects appear at the moment an action returns Success (as
// BehaviorTree.CPP users run it, where tickWhileRunning() stops at the first Success): the
// action of step i sits right after the subtree that makes R_i hold, so its Success continues
// into step i+1 within the tick instead of ending the tree. The shape is a chain
//
//   A(i+1) = Fallback( Sequence(R_{i+1}), Sequence(A(i), a_i) ),  A(0) = Sequence(R_0)
//
// (each R_i appears once, as in a flat Fallback over the steps), and a plan too long for a chain
// within kPlanTreeMaxDepth is split: A(lo, hi) = Sequence( Fallback(R_hi, ..., R_p, A(lo, p)),
// A(p, hi) ), where the guard sends a state already in [p, hi] to the right part. The depth then
// grows with the logarithm of the plan's length; each split repeats the right part's R_j once.
// Conditions inside a Sequence are in literal-id order.
#include <cstddef>
#include <vector>

#include <functional>

#include "btforge/bt/tree.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"

namespace btforge::planner {

// Plan trees stay this deep at most, so they export as BehaviorTree.CPP XML (btforge/bt/tree_parse.hpp's
// kMaxXmlTreeDepth) with room for the PA-BT tree solve() may append as a last branch.
constexpr std::size_t kPlanTreeMaxDepth = 64;

// The regressed conditions R_0..R_n of `plan` for `goal` (sorted literal ids each).
std::vector<std::vector<model::LiteralId>> regress_plan(const model::Grounded& g,
                                                        const std::vector<model::LiteralId>& goal,
                                                        const std::vector<model::ActionId>& plan);
// regress_plan with each R_{i+1} passed through expand(i, R_{i+1}) before step i regresses it.
using RegressionExpand =
    std::function<std::vector<model::LiteralId>(std::size_t, const std::vector<model::LiteralId>&)>;
std::vector<std::vector<model::LiteralId>> regress_plan_with(const model::Grounded& g,
                                                             const std::vector<model::LiteralId>& goal,
                                                             const std::vector<model::ActionId>& plan,
                                                             const RegressionExpand& expand);
// With derived predicates (btforge/model/axioms.hpp) the regression follows the plan's states
// from `init` (derived_regression.cpp): a derived literal a step makes true is replaced by what
// derives it after the step, so each R_i holds in the plan's state before step i.
std::vector<std::vector<model::LiteralId>> regress_plan_derived(const model::Grounded& g, const model::State& init,
                                                                const std::vector<model::LiteralId>& goal,
                                                                const std::vector<model::ActionId>& plan);
// `init`: where the plan starts (null: the task's init), used on tasks with derived predicates.
bt::Tree tree_from_plan(const model::Grounded& g, const std::vector<model::LiteralId>& goal,
                        const std::vector<model::ActionId>& plan, const model::State* init = nullptr);

}  // namespace btforge::planner
