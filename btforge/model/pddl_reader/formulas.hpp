#pragma once
// Private to the PDDL reader (btforge/model/pddl_reader/): the ADL conditions and effects as read, before
// formulas.cpp compiles them into plain action templates (docs/ARCHITECTURE.md, "ADL").
#include <optional>
#include <string>
#include <vector>

#include "btforge/model/domain.hpp"

namespace btforge::model::pddl_reader {

// A condition as written. Variables are Terms with is_param set and index a variable id: the
// action's parameters first, then the quantified variables (Reader::var_types_).
struct Formula {
  enum class Kind { True, False, Atom, Equal, And, Or, Not, Imply, Forall, Exists };
  Kind kind = Kind::True;
  LiteralTemplate atom;     // Atom; `negated` is set by the normal form only
  TermConstraint equality;  // Equal; `equal` false (a disequality) by the normal form only
  std::vector<Formula> kids;
  std::vector<int> vars;  // Forall, Exists: the variable ids they bind
  SourceLoc loc;
};

// One disjunct of a condition in disjunctive normal form.
struct Conjunct {
  std::vector<LiteralTemplate> literals;
  std::vector<TermConstraint> constraints;
};

// Effect literals under their `forall` variables and `when` conditions.
struct EffectPart {
  std::vector<int> vars;
  std::vector<Formula> conditions;
  std::vector<LiteralTemplate> add, del;
  SourceLoc loc;
  bool when = false;  // opened by (when ...), not by (forall ...)
};

// An action (or the goal) whose condition or effect needs more than STRIPS, kept until the
// problem's objects are known.
struct PendingAction {
  std::size_t index = 0;  // into Domain::actions as read
  std::optional<Formula> pre;
  std::vector<EffectPart> parts;
  std::vector<TypeId> var_types;
  std::vector<std::string> var_names;
};

}  // namespace btforge::model::pddl_reader
