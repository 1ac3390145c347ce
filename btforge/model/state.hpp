#pragma once
// The STRIPS state of a grounded task and its operations: a bitset over ground literals, whether
// an action applies, applying it, the initial state. The planner, the worlds and the GA all work
// on it (docs/ARCHITECTURE.md, "Data flow").
#include <cstdint>
#include <vector>

#include <boost/dynamic_bitset.hpp>

#include "btforge/model/grounding.hpp"

namespace btforge::model {

using State = boost::dynamic_bitset<std::uint64_t>;

// Whether the preconditions of `action` hold in `state`.
bool applicable(const Grounded& grounded, ActionId action, const State& state);
// The state after applying `action`'s del then add effects.
void apply(const Grounded& grounded, ActionId action, State& state);
State initial_state(const Grounded& grounded);
// The plain action `action` is in `before` (docs/ARCHITECTURE.md, "Conditional effects kept
// native"): its precondition plus, per conditional effect, what decides it there (its condition
// where it fires; else the complement of one failing condition literal), its effects plus those
// that fire there. Wherever the returned precondition holds, the action has exactly these
// effects, so regression along a plan may use it. The action itself when it has none.
GroundAction as_fired(const Grounded& grounded, ActionId action, const State& before);

// Whether the task's goal formula holds in `state`: every goal literal holds (a goal beyond a
// conjunction is one derived atom, recomputed from the formula in every state: docs/ARCHITECTURE.md,
// "ADL", Goals). The one goal test of every world, episode and distance.
bool goal_holds(const Grounded& grounded, const State& state);
// What these executed actions cost by the task's metric (GroundAction::cost)
// when the domain declares action costs (Domain::action_costs); 0 for a unit-cost domain, whose
// episode cost has no action term. metric_cost is one action's share of it.
double executed_cost(const Grounded& grounded, const std::vector<ActionId>& executed);
double metric_cost(const Grounded& grounded, ActionId action);
// What keeps the goal from holding (empty when it holds): the unmet goal literals; for a
// compiled goal, the unmet body literals of its rule with fewest.
std::vector<LiteralId> unmet_goal_literals(const Grounded& grounded, const State& state);

}  // namespace btforge::model
