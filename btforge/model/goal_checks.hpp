#pragma once
// Checks of a read goal, and of a read conditional effect, both readers make
// (btforge/model/yaml_reader/, btforge/model/pddl_reader/).
#include <functional>
#include <optional>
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

// The value of an (in)equality that no binding can change: both sides objects, or one term on
// both sides. nullopt when it depends on what a parameter binds. The one evaluation of a ground
// (in)equality wherever one occurs (precondition, goal, effect condition, derived rule, quantified
// body): the readers fold it into their formulas, the grounder decides an action's or an effect's.
std::optional<bool> decided_constraint(const TermConstraint& c);
// "l1 = l2" or "ra != ra", for messages; `params` names an action's parameters ("?x" in PDDL).
std::string constraint_text(const Domain& domain, const TermConstraint& c, const std::vector<std::string>& params);

// A goal that asks for nothing (a forall over a type without objects, tautologies, true
// (in)equalities) holds in every state, init's too: it becomes a fresh 0-ary atom (named as an
// `or` goal's, btforge/model/names.hpp) listed in init and in the goal, so the planner answers
// with the empty plan and a tree that succeeds at once, and `convert` writes a goal YAML reads
// back. `taken` says whether the domain has a predicate or action of that name; `loc` is where
// the goal is written. Does nothing when the goal is not empty.
void hold_empty_goal(Domain& domain, const SourceLoc& loc, const std::function<bool(const std::string&)>& taken);

// Whether `p` is the atom a goal compiles to (an `or` goal's, hold_empty_goal's: the readers'
// last predicate, 0-ary, named by fresh_goal_name, derived by the reader's rules only), which
// messages call "the goal" rather than by its name.
bool is_compiled_goal_predicate(const Domain& domain, PredicateId p);

// What a plain effect is warned about (cli/check.cpp), for one conditional effect as read (a
// YAML `when` item, a PDDL (when ...), its forall variables still variables): no add or del, so
// it does nothing; or one atom both added and deleted, so the delete does nothing (the add wins,
// as in PDDL). `vars` names the variables its terms index; `loc` is where the effect is written.
std::vector<Diagnostic> idle_effect_warnings(const Domain& domain, const std::string& action,
                                             const std::vector<std::string>& vars,
                                             const std::vector<LiteralTemplate>& add,
                                             const std::vector<LiteralTemplate>& del, const SourceLoc& loc);

// The message for an empty goal, the same from both readers.
std::string empty_goal_message();

}  // namespace btforge::model
