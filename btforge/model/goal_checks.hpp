#pragma once
// Checks of a read goal both readers make (btforge/model/yaml_reader/, btforge/model/pddl_reader/).
#include <string>
#include <vector>

#include "btforge/model/domain.hpp"

namespace btforge::model {

// One error per goal literal whose negation the goal also asks for ("clean(cup)" and "not
// clean(cup)"), at the later of the two: no state satisfies such a goal, which the planner
// would otherwise only find by exhausting the reachable states.
std::vector<Diagnostic> contradictory_goal_literals(const Domain& domain);
// The same over `literals`, ground literals every state that satisfies the goal satisfies (the
// PDDL reader's conjuncts of a goal with quantifiers, before static atoms are decided by init).
std::vector<Diagnostic> contradictory_goal_literals(const Domain& domain, const std::vector<Atom>& literals);

// The message for an empty goal, the same from both readers.
std::string empty_goal_message();

}  // namespace btforge::model
