#pragma once
// btforge's ground task held against the independent interpreter (tests/model/pddl_semantics.hpp):
// one step from a state, computed by both and keyed alike ("move a b" -> the successor's atoms),
// which the ADL and derived-predicate property tests compare; and a btforge plan replayed in the
// interpreter, which the planner's ADL and derived-predicate tests check reaches the goal.
#include <cstddef>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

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

// btforge's successors of `st`, each named by `atoms` as the interpreter names states. (A
// compiled goal is a derived atom, no action: every successor is a step of the task.)
inline std::set<Transition> btforge_successors(const Grounded& g, const State& st,
                                               const std::function<test::PddlSemantics::State(const State&)>& atoms) {
  std::set<Transition> out;
  for (ActionId id = 0; id < static_cast<ActionId>(g.action_count()); ++id) {
    if (!applicable(g, id, st)) continue;
    const GroundAction& ga = g.action(id);
    const ActionTemplate& t = g.domain->action(ga.template_index);
    State next = st;
    apply(g, id, next);
    std::string key = t.name;
    for (std::size_t i = 0; i < t.shown_count(); ++i) key += " " + g.domain->object(ga.args[i]).name;
    out.insert({key, atoms(next)});
  }
  return out;
}

// Replays the plan's actions in the interpreter, each by its name and
// shown arguments, and expects every one to apply. The state reached, counting the steps into
// `*steps`; nothing when the interpreter has no action of a step's name.
inline std::optional<test::PddlSemantics::State> replay_in_interpreter(const test::PddlSemantics& sem,
                                                                       const Grounded& g,
                                                                       const std::vector<ActionId>& plan,
                                                                       std::size_t* steps) {
  test::PddlSemantics::State s = sem.init();
  *steps = 0;
  for (ActionId id : plan) {
    const GroundAction& ga = g.action(id);
    const ActionTemplate& t = g.domain->action(ga.template_index);
    std::vector<std::string> args;
    for (std::size_t i = 0; i < t.shown_count(); ++i) args.push_back(g.domain->object(ga.args[i]).name);
    const auto* a = sem.find(t.name);
    EXPECT_NE(a, nullptr) << t.name;
    if (!a) return std::nullopt;
    test::PddlSemantics::State next;
    EXPECT_TRUE(sem.apply(*a, args, s, next)) << "step " << *steps << ": " << ga.name << " does not apply";
    s = next;
    ++*steps;
  }
  return s;
}

}  // namespace btforge::model
