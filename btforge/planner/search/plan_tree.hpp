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
// into step i+1 within the tick instead of ending the tree.
//
// Achieve(x, y) (Success once R_y holds, else the latest step of [x, y) whose R holds) is
//
//   a chain, for at most 8 steps:  A(i+1) = Fallback( R_{i+1}, Sequence(A(i), a_i) ), A(x) = R_x
//   else, cut at m:                Sequence( Fallback(Holds(m..y), Achieve(x, m)), Achieve(m, y) )
//
// where the guard Holds(m..y) (some R_j, m <= j <= y, holds) sends a state already in the right
// part straight to it, and is itself halved the same way. A range is halved, except that a
// longer chain of last steps whose R_j share little (a counter's single `at(c_i)`) is cut off
// as the right part; when such cuts, each a level deeper, would pass kPlanTreeMaxDepth, every
// range is halved. The conditions common to every R_j
// of a range are tested once, in front of that range's subtree, and left out below it: they
// hold there, since a step's action never deletes a literal of a later R_j that it does not add.
// So a literal that stays in the R_j over a long run of steps (a goal reached early) is tested
// at a few places per level, not once per step: the tree has O(n log n) nodes where the R_j
// copied per step would have n |G| (visitall's 2,190 steps over 900 cells: 1.4 M nodes), and
// its depth grows with log n.
#include <cstddef>
#include <vector>

#include <functional>

#include "btforge/bt/tree.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"

namespace btforge::planner {

// Plan trees stay this deep at most, so they export as BehaviorTree.CPP XML (bt/tree_parse.hpp's
// kMaxXmlTreeDepth) with room for the PA-BT tree solve() may append as a last branch.
constexpr std::size_t kPlanTreeMaxDepth = 64;

// The regressed conditions R_0..R_n of `plan` for `goal` (sorted literal ids each).
std::vector<std::vector<model::LiteralId>> regress_plan(const model::Grounded& g,
                                                        const std::vector<model::LiteralId>& goal,
                                                        const std::vector<model::ActionId>& plan);
// regress_plan with each R_{i+1} passed through expand(i, R_{i+1}) before step i regresses it.
// Given the plan's states (states[i] before step i), a step with conditional effects kept native
// regresses as the plain action it is there (model::as_fired).
using RegressionExpand =
    std::function<std::vector<model::LiteralId>(std::size_t, const std::vector<model::LiteralId>&)>;
std::vector<std::vector<model::LiteralId>> regress_plan_with(const model::Grounded& g,
                                                             const std::vector<model::LiteralId>& goal,
                                                             const std::vector<model::ActionId>& plan,
                                                             const RegressionExpand& expand,
                                                             const std::vector<model::State>* states = nullptr);
// With derived predicates (btforge/model/axioms.hpp) the regression follows the plan's states
// from `init` (derived_regression.cpp): a derived literal a step makes true is replaced by what
// derives it after the step, so each R_i holds in the plan's state before step i.
std::vector<std::vector<model::LiteralId>> regress_plan_derived(const model::Grounded& g, const model::State& init,
                                                                const std::vector<model::LiteralId>& goal,
                                                                const std::vector<model::ActionId>& plan);
// `init`: where the plan starts (null: the task's init), used on tasks with derived predicates.
bt::Tree tree_from_plan(const model::Grounded& g, const std::vector<model::LiteralId>& goal,
                        const std::vector<model::ActionId>& plan, const model::State* init = nullptr);

// Whether `fallback` may become the last branch of a plan tree: the result must still read back
// from every format btforge writes (BehaviorTree.CPP XML is the shallowest, kMaxXmlTreeDepth).
bool fits_as_last_branch(const bt::Tree& fallback);

}  // namespace btforge::planner
