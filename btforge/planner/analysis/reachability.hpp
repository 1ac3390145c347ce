#pragma once
// Delete-relaxation reachability (Bonet and Geffner's h_max layers): which literals can ever
// hold and which actions can ever apply from a state when delete effects are ignored. An
// achiever that stays unreachable can never apply, so the planner leaves it out; a goal literal
// that stays unreachable proves the goal unreachable before any search, with the reason.
#include <cstdint>
#include <string>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"

namespace btforge::planner {

class Reachability {
 public:
  Reachability() = default;
  // `allowed`: the actions that may fire (empty: all); the goal agenda (btforge/planner/search/agenda.cpp) leaves
  // out those that would undo a goal it keeps.
  Reachability(const model::Grounded& grounded, const model::State& from, const std::vector<char>& allowed = {});

  bool reachable(model::LiteralId l) const { return level_[l] >= 0; }
  bool applicable(model::ActionId a) const { return action_level_[a] >= 0; }
  // h_max layer: 0 for literals that hold in `from`, -1 for unreachable ones.
  std::int32_t level(model::LiteralId l) const { return level_[l]; }
  std::int32_t action_level(model::ActionId a) const { return action_level_[a]; }

  // Why an unreachable literal can never hold, e.g. "no action adds it" or
  // "stack(a,b) needs holding(a), which no action adds" (follows the first missing
  // precondition a few steps down). Empty when the literal is reachable.
  // The atom a goal compiles to (model::is_compiled_goal_predicate) by what its disjuncts need,
  // never by its own or its auxiliary actions' names, which the user did not write.
  std::string explain(model::LiteralId l) const;
  // Why that atom can never hold: "none of its disjuncts can be reached from init (a disjunct
  // needs on(l1); a disjunct needs on(l2))". Empty when `l` is not that atom or is reachable.
  std::string explain_goal(model::LiteralId l) const;

 private:
  const model::Grounded* grounded_ = nullptr;
  bt::IdVector<std::int32_t, model::LiteralId> level_;
  bt::IdVector<std::int32_t, model::ActionId> action_level_;
};

}  // namespace btforge::planner
