#pragma once
// One step from a state, computed twice and keyed alike ("move a b" -> the successor's atoms): by
// the independent interpreter (tests/model/pddl_semantics.hpp) and by btforge's ground actions.
// The ADL and the derived-predicate property tests compare the two sets.
#include <cstddef>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"
#include "tests/model/pddl_semantics.hpp"

namespace btforge::model {

using Transition = std::pair<std::string, test::PddlSemantics::State>;  // "act a b", successor

inline std::set<Transition> interpreter_successors(const test::PddlSemantics& sem,
                                                   const test::PddlSemantics::State& s) {
  std::set<Transition> out;
  for (const auto& a : sem.actions())
    sem.bindings(a, [&](const std::vector<std::string>& args) {
      test::PddlSemantics::State next;
      if (!sem.apply(a, args, s, next)) return;
      std::string key = a.name;
      for (const auto& x : args) key += " " + x;
      out.insert({key, next});
    });
  return out;
}

// btforge's successors of `st`, each named by `atoms` as the interpreter names states. An
// auxiliary action (a compiled goal's reach-goal) is no step of the task: it only sets
// `*goal_by_action` when it applies.
inline std::set<Transition> btforge_successors(const Grounded& g, const State& st,
                                               const std::function<test::PddlSemantics::State(const State&)>& atoms,
                                               bool* goal_by_action) {
  std::set<Transition> out;
  *goal_by_action = false;
  for (ActionId id = 0; id < static_cast<ActionId>(g.action_count()); ++id) {
    if (!applicable(g, id, st)) continue;
    const GroundAction& ga = g.action(id);
    const ActionTemplate& t = g.domain->actions[static_cast<std::size_t>(ga.template_index)];
    if (t.auxiliary) {
      *goal_by_action = true;
      continue;
    }
    State next = st;
    apply(g, id, next);
    std::string key = t.name;
    for (std::size_t i = 0; i < t.shown_count(); ++i)
      key += " " + g.domain->objects[static_cast<std::size_t>(ga.args[i])].name;
    out.insert({key, atoms(next)});
  }
  return out;
}

}  // namespace btforge::model
